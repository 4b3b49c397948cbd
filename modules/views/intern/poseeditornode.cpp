// PoseEditorView showing a pose tree node's output (Spatial pose trees, §3):
// which of clip and node is shown, the node's pose at the cursor the Control
// Space shares, and the document changes that alter it. Apart from
// poseeditorview.cpp, which is about a clip's key poses and their editing.

#include "poseeditorstate.h"

#include "../jointlimitseditor.h"
#include "../jointtree.h"
#include "../poseeditorscene.h"
#include "../workbench.h"

#include <document/document.h>
#include <motion/forwardkinematics.h>
#include <motion/rotation.h>

#include <QLabel>

#include <algorithm>

namespace kinema {

namespace {

const DocumentTree* selectedNodeTree(const Document& document)
{
    const SelectionModel& selection = document.selection();
    const DocumentTree* entry = document.tree(selection.tree());
    if (!entry || !entry->tree.node(selection.node()) || entry->tree.skeleton().jointCount() == 0)
        return nullptr;
    return entry;
}

}  // namespace

void PoseEditorView::connectSelection()
{
    SelectionModel& selection = m_workbench.document().selection();
    // Whichever was selected last is shown, a clip (its key pose, its joint)
    // or a node: the curve editor follows the same rule.
    auto followClip = [this] {
        m_followNode = false;
        showSelection();
    };
    connect(&selection, &SelectionModel::clipChanged, this, followClip);
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, followClip);
    connect(&selection, &SelectionModel::jointChanged, this, followClip);
    connect(&selection, &SelectionModel::nodeSelectionChanged, this, [this] {
        m_followNode = true;
        showSelection();
    });
    connect(&selection, &SelectionModel::nodeCursorChanged, this, [this] {
        const SelectionModel& now = m_workbench.document().selection();
        if (!showsNode())
            return;
        if (m_node->tree == now.tree() && m_node->node == now.node())
            evaluateNode();  // a cursor drag: one pose, no new state
        else
            showSelection();
    });
    connect(&selection, &SelectionModel::currentFrameChanged, this, [this] {
        // A Control Space showing the node publishes its cursor at the new
        // frame; without one the node plays at the frame's time.
        if (showsNode()) {
            if (!m_workbench.document().selection().nodeCursor())
                evaluateNode();
        } else if (!m_isKeyPose) {
            showSelection();
        }
    });
}

bool PoseEditorView::showsNode() const
{
    return m_node->node != kNoPoseTreeNode;
}

PoseTreeId PoseEditorView::shownTree() const
{
    return m_node->tree;
}

PoseTreeNodeId PoseEditorView::shownNode() const
{
    return m_node->node;
}

const Pose* PoseEditorView::shownNodePose() const
{
    return showsNode() ? &m_node->pose : nullptr;
}

quint64 PoseEditorView::nodeEvaluations() const
{
    return m_node->evaluations;
}

const Motion* PoseEditorView::shownMotion() const
{
    if (showsNode())
        return &m_node->motion;
    const Clip* shown = clip();
    return shown ? &shown->motion : nullptr;
}

bool PoseEditorView::showNodeSelection()
{
    const Document& document = m_workbench.document();
    const SelectionModel& selection = document.selection();
    const DocumentTree* entry = m_followNode ? selectedNodeTree(document) : nullptr;
    if (!entry) {
        leaveNode();
        return false;
    }
    const SpatialPoseTree& tree = entry->tree;
    const bool fresh = m_node->tree != selection.tree() || m_node->node != selection.node();
    if (fresh) {
        m_drag.reset();
        if (m_gesture == Gesture::Ring)
            m_gesture = Gesture::None;
        // The picked joint stays picked where the new skeleton has one of its name.
        const Motion* was = shownMotion();
        const std::string picked =
            was && m_ringJoint >= 0 && m_ringJoint < was->jointCount() ? was->skeleton().joint(m_ringJoint).name : "";
        const bool newSkeleton = m_node->tree != selection.tree() || m_node->motion.jointCount() == 0;
        m_node->tree = selection.tree();
        m_node->node = selection.node();
        if (newSkeleton) {
            m_node->motion = Motion(tree.skeleton(), 1, tree.frameTime());
            m_tree->setSkeleton(&m_node->motion.skeleton());
        }
        m_node->joint = picked.empty() ? -1 : tree.skeleton().findJoint(picked);
        // The clip's state is read afresh when the clip is shown again.
        m_clip = kNoClip;
        m_frame = 0;
        m_isKeyPose = false;
        m_treeClip = kNoClip;
        m_treeJointCount = -1;
        m_fieldJoint = -1;
        m_limits->setJoint(kNoClip, -1);
        m_limits->parentWidget()->hide();  // a tree's poses have no joint limits
        if (m_hoverJoint >= m_node->motion.jointCount())
            setHover(-1);
    }
    const Motion* first = tree.clips().empty() ? nullptr : tree.clips().front().motion.get();
    if (m_node->groundTree != m_node->tree || m_node->groundFrom.get() != first) {
        m_node->groundTree = m_node->tree;
        m_node->groundFrom = first ? tree.clips().front().motion : nullptr;
        m_node->ground = first ? estimateGround(*first) : Ground{};
    }
    m_ringJoint = m_node->joint;
    m_tree->setJoint(m_ringJoint);
    if (fresh)
        updateNodeTitle();
    evaluateNode();
    if (fresh) {
        if (!m_userMovedCamera)
            resetView();  // the node's figure from its front
        updateEnabled();
        keepPanelWidth();
    }
    return true;
}

void PoseEditorView::leaveNode()
{
    if (!showsNode())
        return;
    m_drag.reset();
    m_node->tree = kNoPoseTree;
    m_node->node = kNoPoseTreeNode;
    m_clip = kNoClip;  // the clip is shown afresh
    m_fieldJoint = -1;
    m_treeClip = kNoClip;
    m_treeJointCount = -1;
    m_tree->setSkeleton(nullptr);  // the skeleton was the node's copy
    m_limits->parentWidget()->show();
}

void PoseEditorView::evaluateNode()
{
    const DocumentTree* entry = selectedNodeTree(m_workbench.document());
    if (!entry || !showsNode())
        return;
    const SpatialPoseTree& tree = entry->tree;
    const SelectionModel& selection = m_workbench.document().selection();
    const PoseTreeNodeId id = m_node->node;
    if (const std::optional<NodeCursor>& cursor = selection.nodeCursor()) {
        // What the Control Space draws at its cursor, evaluated alike.
        m_node->pose =
            cursor->free ? tree.poseAt(id, cursor->at, cursor->time) : tree.evaluate(id, cursor->time, cursor->branch);
    } else {
        // No Control Space shows the node: where one would start, on the
        // node's main path at the current frame, else at its first target.
        const PoseTreeNode& node = *tree.node(id);
        const double time = selection.currentFrame() * tree.frameTime();
        m_node->pose = !node.cursor.empty()   ? tree.evaluate(id, time)
                       : node.targets.empty() ? tree.poseAt(id, Eigen::Vector3d::Zero(), time)
                                              : tree.poseAt(id, node.targets.front().at, time);
    }
    ++m_node->evaluations;
    const int joints = m_node->motion.jointCount();
    if (int(m_node->pose.rotations.size()) != joints) {
        m_scene->clearPose();
        updateRings();
        return;
    }
    m_node->motion.setPose(0, m_node->pose);
    m_scene->setPose(m_node->motion, m_node->ground, 0, m_ringJoint);
    updateFields();
    if (!m_userMovedCamera) {
        fitCamera();  // and the rings and the hover circle with it
        return;
    }
    updateRings();
    if (m_hoverJoint >= 0)
        setHover(m_hoverJoint);  // the circle moves with its joint
}

void PoseEditorView::updateNodeTitle()
{
    const DocumentTree* entry = selectedNodeTree(m_workbench.document());
    const PoseTreeNode* node = entry && showsNode() ? entry->tree.node(m_node->node) : nullptr;
    if (!node)
        return;
    m_title->setText(tr("Pose of node \u201c%1\u201d (read-only): the pose tree blends it; edit its targets in "
                        "the Control Space")
                         .arg(QString::fromStdString(node->name)));
    if (m_ringJoint >= 0) {
        const Joint& j = m_node->motion.skeleton().joint(m_ringJoint);
        m_jointName->setText(tr("Joint: %1 (%2 order)")
                                 .arg(QString::fromStdString(j.name),
                                      QString::fromLatin1(rotationOrderName(j.rotationOrder).data(), 3)));
    } else {
        m_jointName->setText(tr("No joint picked"));
    }
}

bool PoseEditorView::nodeDocumentChanged(const DocumentChange& change)
{
    if (!showsNode())
        return false;
    // The selection has already followed the change (it hears the document
    // first), so a removed node or tree shows the clip again from here.
    if (change.has(DocumentChange::Reset) || change.has(DocumentChange::TreeRemoved) ||
        change.has(DocumentChange::TreeAdded)) {
        showSelection();
        return true;
    }
    if (!change.has(DocumentChange::Tree) || change.tree != m_node->tree)
        return true;  // clips and other trees: the node's output is the same
    const DocumentTree* entry = m_workbench.document().tree(m_node->tree);
    if (!entry || !entry->tree.node(m_node->node)) {
        showSelection();
        return true;
    }
    if (touchesShownSubtree(change)) {
        updateNodeTitle();
        evaluateNode();
    }
    return true;
}

bool PoseEditorView::touchesShownSubtree(const DocumentChange& change) const
{
    const SpatialPoseTree& tree = m_workbench.document().tree(m_node->tree)->tree;
    // A node's output blends its targets, some of them its children's
    // outputs: a change of the node, or of a node whose output reaches it
    // through child-fed targets, may move it; other nodes do not (a child
    // feeding no target, siblings, ancestors). A target that starts or stops
    // being fed is a change of the node that has it; a removed node is
    // reported with its parent's.
    const size_t depthBound = tree.nodeIds().size();
    auto feedsParent = [&tree](const PoseTreeNode& n) {
        const PoseTreeNode* parent = tree.node(n.parent);
        return parent && std::any_of(parent->targets.begin(), parent->targets.end(),
                                     [&n](const PoseTarget& t) { return t.child == n.id; });
    };
    for (const PoseTreeChange& c : change.treeChanges) {
        const PoseTreeNode* n = tree.node(c.node);
        for (size_t steps = 0; n && steps <= depthBound; ++steps) {
            if (n->id == m_node->node)
                return true;
            n = feedsParent(*n) ? tree.node(n->parent) : nullptr;
        }
    }
    return false;
}

void PoseEditorView::pickJoint(int joint)
{
    if (showsNode()) {
        const int count = m_node->motion.jointCount();
        m_node->joint = joint >= 0 && joint < count ? joint : -1;
        m_ringJoint = m_node->joint;
        m_tree->setJoint(m_ringJoint);
        updateNodeTitle();
        if (m_scene->hasPose())
            m_scene->setPose(m_node->motion, m_node->ground, 0, m_ringJoint);  // the highlight
        updateRings();
        updateFields();
        updateEnabled();
        return;
    }
    SelectionModel& selection = m_workbench.document().selection();
    if (!clip())
        return;
    if (selection.clip() != m_clip)
        selection.setClip(m_clip);
    selection.setJoint(joint);
}

}  // namespace kinema
