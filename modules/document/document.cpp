#include "document.h"

#include "documentcommand.h"

#include <motion/forwardkinematics.h>

#include <algorithm>
#include <optional>

namespace kinema {

// Per-clip features. Built on the first frameFeatures() call; an edit only
// marks its frames dirty, and the next call recomputes those frames, so a
// drag over a few hundred frames of a long clip costs a few hundred FK passes.
struct Document::FeatureCache {
    std::vector<PoseFeatureVector> features;
    std::vector<char> dirty;  // one per frame
    bool anyDirty = false;
    std::optional<PoseSimilarity> similarity;
};

namespace {

// Key frames added, removed or with another moved bar between two sets: a
// merge of the two sorted frame lists.
std::vector<int> changedKeyFrames(const KeyPoseSet& before, const KeyPoseSet& after)
{
    auto barOf = [](const KeyPoseSet& set, int frame) {
        const auto it = set.bars.find(frame);
        return it == set.bars.end() ? IntervalBar() : it->second;
    };
    std::vector<int> out;
    size_t i = 0, j = 0;
    while (i < before.frames.size() || j < after.frames.size()) {
        if (j == after.frames.size() || (i < before.frames.size() && before.frames[i] < after.frames[j])) {
            out.push_back(before.frames[i++]);
        } else if (i == before.frames.size() || after.frames[j] < before.frames[i]) {
            out.push_back(after.frames[j++]);
        } else {
            if (!(barOf(before, before.frames[i]) == barOf(after, after.frames[j])))
                out.push_back(after.frames[j]);
            ++i;
            ++j;
        }
    }
    return out;
}

}  // namespace

Document::Document(QObject* parent) : QObject(parent), m_selection(std::make_unique<SelectionModel>(*this))
{
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    // Undo and redo bring the selection back to where the command crossed
    // last was made (a jump in the history crosses several: the last one
    // counts, as it is the state now shown).
    connect(&m_undoStack, &QUndoStack::indexChanged, this, [this](int index) {
        const int previous = std::clamp(m_stackIndex, 0, m_undoStack.count());
        m_stackIndex = index;
        if (index == previous)
            return;
        const int crossed = index > previous ? index - 1 : index;
        const auto* command = dynamic_cast<const DocumentCommand*>(m_undoStack.command(crossed));
        if (command && command->focus() && clip(command->focus()->clip)) {
            const EditFocus& f = *command->focus();
            m_selection->restore(f.clip, f.keyFrame, f.keyFrames, f.joint);
        }
    });
}

Document::~Document()
{
    // Commands may own detached clips and refer to this document; drop them
    // while every member is still alive, and without telling anyone.
    m_undoStack.blockSignals(true);
    m_undoStack.clear();
}

std::vector<ClipId> Document::clipIds() const
{
    return m_order;
}

const Clip* Document::clip(ClipId id) const
{
    const auto it = m_clips.find(id);
    return it == m_clips.end() ? nullptr : it->second.get();
}

ClipId Document::firstClip() const
{
    return m_order.empty() ? kNoClip : m_order.front();
}

const std::vector<PoseFeatureVector>& Document::frameFeatures(ClipId id) const
{
    static const std::vector<PoseFeatureVector> kNone;
    const Clip* c = clip(id);
    if (!c)
        return kNone;
    const Motion& motion = c->motion;
    const Skeleton& skeleton = motion.skeleton();
    auto& slot = m_features[id];
    if (!slot) {
        slot = std::make_unique<FeatureCache>();
        const std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(motion);
        slot->features = PoseFeatures::compute(motion, positions, c->ground);
        slot->dirty.assign(motion.frameCount(), 0);
        m_computedFeatureFrames += static_cast<quint64>(motion.frameCount());
        return slot->features;
    }
    FeatureCache& cache = *slot;
    if (!cache.anyDirty)
        return cache.features;
    const int frames = static_cast<int>(cache.features.size());
    const int points = skeleton.pointCount();
    const double scale = skeleton.height();
    std::vector<Eigen::Vector3d> positions;
    for (int f = 0; f < frames;) {
        if (!cache.dirty[f]) {
            ++f;
            continue;
        }
        int end = f;
        while (end < frames && cache.dirty[end])
            ++end;
        // One FK call per dirty run: the range version spreads over threads.
        positions.resize(static_cast<std::size_t>(end - f) * points);
        forwardKinematicsRange(motion, f, end - f, positions);
        for (int g = f; g < end; ++g) {
            const std::span<const Eigen::Vector3d> pose(positions.data() + static_cast<std::size_t>(g - f) * points,
                                                        points);
            cache.features[g] = PoseFeatures::computeFrame(skeleton, pose, c->ground, scale);
            cache.dirty[g] = 0;
        }
        m_computedFeatureFrames += static_cast<quint64>(end - f);
        f = end;
    }
    cache.anyDirty = false;
    return cache.features;
}

const PoseSimilarity& Document::similarity(ClipId id) const
{
    static const PoseSimilarity kNoSimilarity;
    const std::vector<PoseFeatureVector>& features = frameFeatures(id);
    const auto it = m_features.find(id);
    if (it == m_features.end() || !it->second)
        return kNoSimilarity;
    FeatureCache& cache = *it->second;
    if (!cache.similarity)
        cache.similarity.emplace(features, PoseSimilarity::Normalization::Standardize);
    return *cache.similarity;
}

void Document::setFileName(const QString& fileName)
{
    if (fileName == m_fileName)
        return;
    m_fileName = fileName;
    emit fileNameChanged(m_fileName);
}

void Document::clear()
{
    reset({}, {}, {});
}

void Document::reset(std::vector<Clip> clips, const QCborMap& viewState, const QString& fileName)
{
    reset(std::move(clips), {}, viewState, fileName);
}

void Document::reset(std::vector<Clip> clips, std::vector<DocumentTree> trees, const QCborMap& viewState,
                     const QString& fileName)
{
    // History first: its commands may hold clips that are about to go.
    m_undoStack.clear();
    m_selection->clear();
    m_features.clear();
    m_clips.clear();
    m_order.clear();
    m_trees.clear();
    m_treeOrder.clear();
    for (Clip& c : clips) {
        const ClipId id = m_nextClipId++;
        m_clips.emplace(id, std::make_unique<Clip>(std::move(c)));
        m_order.push_back(id);
    }
    for (DocumentTree& t : trees) {
        const PoseTreeId id = m_nextTreeId++;
        m_trees.emplace(id, std::make_unique<DocumentTree>(std::move(t)));
        m_treeOrder.push_back(id);
    }
    m_viewState = viewState;
    m_undoStack.setClean();
    setFileName(fileName);
    DocumentChange change;
    change.kinds = DocumentChange::Reset;
    emit changed(change);
    if (!m_order.empty())
        m_selection->setClip(m_order.front());
}

void Document::insertClip(const EditKey&, ClipId id, std::unique_ptr<Clip> clip)
{
    if (!clip || id == kNoClip || m_clips.count(id))
        return;
    m_clips.emplace(id, std::move(clip));
    m_features.erase(id);
    // Ids grow in the order clips were first added, so sorting by id puts a
    // clip whose removal is undone back where it was.
    m_order.insert(std::lower_bound(m_order.begin(), m_order.end(), id), id);
    m_nextClipId = std::max(m_nextClipId, id + 1);
    DocumentChange change;
    change.kinds = DocumentChange::ClipAdded;
    change.clip = id;
    emit changed(change);
}

std::unique_ptr<Clip> Document::takeClip(const EditKey&, ClipId id)
{
    const auto it = m_clips.find(id);
    if (it == m_clips.end())
        return nullptr;
    DocumentChange change;
    change.kinds = DocumentChange::ClipAboutToBeRemoved;
    change.clip = id;
    emit changed(change);
    std::unique_ptr<Clip> taken = std::move(it->second);
    m_clips.erase(it);
    m_features.erase(id);
    m_order.erase(std::remove(m_order.begin(), m_order.end(), id), m_order.end());
    change.kinds = DocumentChange::ClipRemoved;
    emit changed(change);
    return taken;
}

void Document::applyDelta(const EditKey&, ClipId id, const MotionDelta& delta, bool redo)
{
    const auto it = m_clips.find(id);
    if (it == m_clips.end() || delta.empty())
        return;
    Motion& motion = it->second->motion;
    if (redo)
        delta.applyAfter(motion);
    else
        delta.applyBefore(motion);
    if (const auto cache = m_features.find(id); cache != m_features.end() && cache->second) {
        FeatureCache& c = *cache->second;
        for (const FrameSpan& s : delta.spans())
            for (int f = s.first; f < s.end() && f < static_cast<int>(c.dirty.size()); ++f)
                c.dirty[f] = 1;
        c.anyDirty = true;
        c.similarity.reset();
    }
    DocumentChange change;
    change.kinds = DocumentChange::Frames;
    change.clip = id;
    change.spans = delta.spans();
    change.joints = delta.joints();
    emit changed(change);
}

void Document::setKeyPoses(const EditKey&, ClipId id, KeyPoseSet keyPoses)
{
    const auto it = m_clips.find(id);
    if (it == m_clips.end())
        return;
    DocumentChange change;
    change.kinds = DocumentChange::KeyPoses;
    change.clip = id;
    change.keyFrames = changedKeyFrames(it->second->keyPoses, keyPoses);
    it->second->keyPoses = std::move(keyPoses);
    emit changed(change);
}

void Document::setJointLimits(const EditKey&, ClipId id, JointLimits limits)
{
    const auto it = m_clips.find(id);
    if (it == m_clips.end())
        return;
    it->second->limits = std::move(limits);
    DocumentChange change;
    change.kinds = DocumentChange::JointLimits;
    change.clip = id;
    emit changed(change);
}

std::vector<PoseTreeId> Document::treeIds() const
{
    return m_treeOrder;
}

const DocumentTree* Document::tree(PoseTreeId id) const
{
    const auto it = m_trees.find(id);
    return it == m_trees.end() ? nullptr : it->second.get();
}

void Document::setTreeFilePath(PoseTreeId id, const QString& path)
{
    if (const auto it = m_trees.find(id); it != m_trees.end())
        it->second->filePath = path;
}

void Document::insertTree(const EditKey&, PoseTreeId id, std::unique_ptr<DocumentTree> tree)
{
    if (!tree || id == kNoPoseTree || m_trees.count(id))
        return;
    // A listener left on the engine's tree would hear edits no command made.
    tree->tree.setListener({});
    m_trees.emplace(id, std::move(tree));
    m_treeOrder.insert(std::lower_bound(m_treeOrder.begin(), m_treeOrder.end(), id), id);
    m_nextTreeId = std::max(m_nextTreeId, id + 1);
    DocumentChange change;
    change.kinds = DocumentChange::TreeAdded;
    change.tree = id;
    emit changed(change);
}

std::unique_ptr<DocumentTree> Document::takeTree(const EditKey&, PoseTreeId id)
{
    const auto it = m_trees.find(id);
    if (it == m_trees.end())
        return nullptr;
    DocumentChange change;
    change.kinds = DocumentChange::TreeAboutToBeRemoved;
    change.tree = id;
    emit changed(change);
    std::unique_ptr<DocumentTree> taken = std::move(it->second);
    m_trees.erase(it);
    m_treeOrder.erase(std::remove(m_treeOrder.begin(), m_treeOrder.end(), id), m_treeOrder.end());
    change.kinds = DocumentChange::TreeRemoved;
    emit changed(change);
    return taken;
}

std::string Document::editTree(const EditKey&, PoseTreeId id, const std::function<std::string(SpatialPoseTree&)>& edit,
                               std::vector<PoseTreeChange>* reported)
{
    const auto it = m_trees.find(id);
    if (it == m_trees.end())
        return "there is no pose tree " + std::to_string(id) + " in the document";
    SpatialPoseTree& tree = it->second->tree;
    DocumentChange change;
    change.kinds = DocumentChange::Tree;
    change.tree = id;
    tree.setListener([&change](const PoseTreeChange& c) { change.treeChanges.push_back(c); });
    std::string problem;
    try {
        problem = edit(tree);
    } catch (...) {
        tree.setListener({});
        throw;
    }
    tree.setListener({});
    if (reported)
        *reported = change.treeChanges;
    if (!change.treeChanges.empty())
        emit changed(change);
    return problem;
}

}  // namespace kinema
