#include "selectionmodel.h"

#include "document.h"

#include <algorithm>
#include <cmath>

namespace kinema {

SelectionModel::SelectionModel(Document& document) : QObject(nullptr), m_document(document)
{
    connect(&document, &Document::changed, this, [this](const DocumentChange& change) {
        if (change.has(DocumentChange::KeyPoses) && change.clip == m_clip)
            dropInvalid();
        if (change.has(DocumentChange::ClipRemoved) && change.clip == m_clip)
            setClip(m_document.firstClip());
        // A session that had nothing open shows the first clip that arrives.
        if (change.has(DocumentChange::ClipAdded) && m_clip == kNoClip)
            setClip(change.clip);
        if (change.has(DocumentChange::TreeAdded) && m_tree == kNoPoseTree)
            setTree(change.tree);
        if (change.has(DocumentChange::TreeRemoved) && change.tree == m_tree) {
            const std::vector<PoseTreeId> trees = m_document.treeIds();
            setTree(trees.empty() ? kNoPoseTree : trees.front());
        }
        if (change.has(DocumentChange::Tree) && change.tree == m_tree)
            dropInvalidNodes();
        if (change.has(DocumentChange::Reset)) {
            const std::vector<PoseTreeId> trees = m_document.treeIds();
            setTree(trees.empty() ? kNoPoseTree : trees.front());
        }
    });
}

bool SelectionModel::isSelected(int keyFrame) const
{
    return std::binary_search(m_keyFrames.begin(), m_keyFrames.end(), keyFrame);
}

void SelectionModel::setClip(ClipId clip)
{
    if (clip != kNoClip && !m_document.clip(clip))
        clip = kNoClip;
    if (clip == m_clip)
        return;
    const bool hadKeyPoses = m_chosen >= 0 || !m_keyFrames.empty();
    const bool hadJoint = m_joint >= 0;
    const int oldFrame = m_currentFrame;
    m_clip = clip;
    m_chosen = -1;
    m_keyFrames.clear();
    m_joint = -1;
    m_currentFrame = 0;
    emit clipChanged(m_clip);
    if (hadKeyPoses)
        emit keyPoseSelectionChanged();
    if (hadJoint)
        emit jointChanged(m_joint);
    if (oldFrame != m_currentFrame)
        emit currentFrameChanged(m_currentFrame);
}

void SelectionModel::chooseKeyPose(int keyFrame)
{
    const Clip* c = m_document.clip(m_clip);
    if (!c || c->keyPoses.indexOf(keyFrame) < 0) {
        if (keyFrame < 0 && (m_chosen >= 0 || !m_keyFrames.empty())) {
            m_chosen = -1;
            m_keyFrames.clear();
            emit keyPoseSelectionChanged();
        }
        return;
    }
    m_chosen = keyFrame;
    reselectSimilar();
    emit keyPoseSelectionChanged();
    // The pose being edited is the one on screen: the playhead (and every
    // frame counter) goes to the chosen key pose.
    setCurrentFrame(keyFrame);
}

void SelectionModel::toggleKeyPose(int keyFrame)
{
    const Clip* c = m_document.clip(m_clip);
    if (!c || c->keyPoses.indexOf(keyFrame) < 0)
        return;
    const auto it = std::lower_bound(m_keyFrames.begin(), m_keyFrames.end(), keyFrame);
    if (it != m_keyFrames.end() && *it == keyFrame) {
        m_keyFrames.erase(it);
        if (m_chosen == keyFrame)
            m_chosen = m_keyFrames.empty() ? -1 : m_keyFrames.front();
    } else {
        m_keyFrames.insert(it, keyFrame);
        if (m_chosen < 0)
            m_chosen = keyFrame;
    }
    emit keyPoseSelectionChanged();
}

void SelectionModel::setKeyFrames(std::vector<int> keyFrames)
{
    const Clip* c = m_document.clip(m_clip);
    std::sort(keyFrames.begin(), keyFrames.end());
    keyFrames.erase(std::unique(keyFrames.begin(), keyFrames.end()), keyFrames.end());
    std::erase_if(keyFrames, [c](int f) { return !c || c->keyPoses.indexOf(f) < 0; });
    int chosen = m_chosen;
    if (!std::binary_search(keyFrames.begin(), keyFrames.end(), chosen))
        chosen = keyFrames.empty() ? -1 : keyFrames.front();
    if (keyFrames == m_keyFrames && chosen == m_chosen)
        return;
    m_keyFrames = std::move(keyFrames);
    m_chosen = chosen;
    emit keyPoseSelectionChanged();
}

void SelectionModel::setThreshold(double threshold)
{
    if (!std::isfinite(threshold))
        return;
    threshold = std::clamp(threshold, -1.0, 1.0);
    if (threshold == m_threshold)
        return;
    m_threshold = threshold;
    emit thresholdChanged(m_threshold);
    if (m_chosen >= 0) {
        const std::vector<int> before = m_keyFrames;
        reselectSimilar();
        if (before != m_keyFrames)
            emit keyPoseSelectionChanged();
    }
}

void SelectionModel::restore(ClipId clip, int chosenKeyFrame, std::vector<int> keyFrames, int joint)
{
    setClip(clip);
    if (m_clip != clip)
        return;
    const Clip* c = m_document.clip(m_clip);
    std::sort(keyFrames.begin(), keyFrames.end());
    keyFrames.erase(std::unique(keyFrames.begin(), keyFrames.end()), keyFrames.end());
    std::erase_if(keyFrames, [c](int f) { return !c || c->keyPoses.indexOf(f) < 0; });
    if (!std::binary_search(keyFrames.begin(), keyFrames.end(), chosenKeyFrame))
        chosenKeyFrame = keyFrames.empty() ? -1 : keyFrames.front();
    if (keyFrames != m_keyFrames || chosenKeyFrame != m_chosen) {
        m_keyFrames = std::move(keyFrames);
        m_chosen = chosenKeyFrame;
        emit keyPoseSelectionChanged();
    }
    setJoint(joint);
}

void SelectionModel::setJoint(int joint)
{
    const Clip* c = m_document.clip(m_clip);
    if (!c || joint < 0 || joint >= c->motion.jointCount())
        joint = -1;
    if (joint == m_joint)
        return;
    m_joint = joint;
    emit jointChanged(m_joint);
}

void SelectionModel::setCurrentFrame(int frame)
{
    const Clip* c = m_document.clip(m_clip);
    const int last = c ? std::max(c->motion.frameCount() - 1, 0) : 0;
    frame = std::clamp(frame, 0, last);
    if (frame == m_currentFrame)
        return;
    m_currentFrame = frame;
    emit currentFrameChanged(m_currentFrame);
}

void SelectionModel::clear()
{
    const bool hadClip = m_clip != kNoClip;
    const bool hadKeyPoses = m_chosen >= 0 || !m_keyFrames.empty();
    const bool hadJoint = m_joint >= 0;
    const bool hadFrame = m_currentFrame != 0;
    m_clip = kNoClip;
    m_chosen = -1;
    m_keyFrames.clear();
    m_joint = -1;
    m_currentFrame = 0;
    if (hadClip)
        emit clipChanged(m_clip);
    if (hadKeyPoses)
        emit keyPoseSelectionChanged();
    if (hadJoint)
        emit jointChanged(m_joint);
    if (hadFrame)
        emit currentFrameChanged(m_currentFrame);
    setTree(kNoPoseTree);
}

void SelectionModel::setTree(PoseTreeId tree)
{
    if (tree != kNoPoseTree && !m_document.tree(tree))
        return;
    const bool changed = tree != m_tree;
    m_tree = tree;
    setNodes({}, kNoPoseTreeNode);
    if (changed)
        emit treeChanged(m_tree);
}

void SelectionModel::setNode(PoseTreeNodeId node)
{
    setNodes(node == kNoPoseTreeNode ? std::vector<PoseTreeNodeId>{} : std::vector<PoseTreeNodeId>{node}, node);
}

void SelectionModel::setNodes(std::vector<PoseTreeNodeId> nodes, PoseTreeNodeId current)
{
    const DocumentTree* tree = m_document.tree(m_tree);
    std::erase_if(nodes, [tree](PoseTreeNodeId n) { return !tree || !tree->tree.node(n); });
    if (current != kNoPoseTreeNode && (!tree || !tree->tree.node(current)))
        current = kNoPoseTreeNode;
    if (current != kNoPoseTreeNode)
        nodes.push_back(current);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    if (current == kNoPoseTreeNode && !nodes.empty())
        current = nodes.front();
    const bool nodeChanged = current != m_node;
    if (nodes == m_nodes && !nodeChanged)
        return;
    m_nodes = std::move(nodes);
    m_node = current;
    if (nodeChanged)
        m_nodeCursor.reset();
    if (nodeChanged && m_target >= 0) {
        m_target = -1;
        emit targetChanged(m_target);
    }
    emit nodeSelectionChanged();
}

void SelectionModel::setTarget(int target)
{
    const DocumentTree* tree = m_document.tree(m_tree);
    const PoseTreeNode* node = tree ? tree->tree.node(m_node) : nullptr;
    if (!node || target < 0 || target >= static_cast<int>(node->targets.size()))
        target = -1;
    if (target == m_target)
        return;
    m_target = target;
    emit targetChanged(m_target);
}

void SelectionModel::setNodeCursor(const NodeCursor& cursor)
{
    if (cursor.tree != m_tree || cursor.node != m_node || m_node == kNoPoseTreeNode || !cursor.at.allFinite() ||
        !std::isfinite(cursor.time))
        return;
    if (m_nodeCursor == cursor)
        return;
    m_nodeCursor = cursor;
    emit nodeCursorChanged();
}

void SelectionModel::dropInvalidNodes()
{
    setNodes(m_nodes, m_node);
    setTarget(m_target);
}

void SelectionModel::reselectSimilar()
{
    m_keyFrames.clear();
    const Clip* c = m_document.clip(m_clip);
    if (!c || m_chosen < 0)
        return;
    const std::vector<int>& frames = c->keyPoses.frames;
    const int chosen = c->keyPoses.indexOf(m_chosen);
    if (chosen < 0)
        return;
    const PoseSimilarity& similarity = m_document.similarity(m_clip);
    for (int index : similarity.similarKeyPoses(frames, chosen, m_threshold, true))
        m_keyFrames.push_back(frames[index]);
    // The chosen pose is always part of its own set, even at a threshold
    // above what it scores against itself.
    if (!std::binary_search(m_keyFrames.begin(), m_keyFrames.end(), m_chosen))
        m_keyFrames.insert(std::lower_bound(m_keyFrames.begin(), m_keyFrames.end(), m_chosen), m_chosen);
}

void SelectionModel::dropInvalid()
{
    const Clip* c = m_document.clip(m_clip);
    std::vector<int> kept = m_keyFrames;
    std::erase_if(kept, [c](int f) { return !c || c->keyPoses.indexOf(f) < 0; });
    int chosen = m_chosen;
    if (!c || c->keyPoses.indexOf(chosen) < 0)
        chosen = kept.empty() ? -1 : kept.front();
    if (kept == m_keyFrames && chosen == m_chosen)
        return;
    m_keyFrames = std::move(kept);
    m_chosen = chosen;
    emit keyPoseSelectionChanged();
}

}  // namespace kinema
