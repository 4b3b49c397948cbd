#include "spatialposetree.h"

#include "intern/treechecks.h"
#include "intern/treesolved.h"

#include <motion/forwardkinematics.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace kinema {

SpatialPoseTree::SpatialPoseTree(Skeleton skeleton) : m_skeleton(std::move(skeleton)) {}
SpatialPoseTree::~SpatialPoseTree() = default;

SpatialPoseTree::SpatialPoseTree(const SpatialPoseTree& other)
    : m_skeleton(other.m_skeleton), m_frameTime(other.m_frameTime), m_clips(other.m_clips), m_nodes(other.m_nodes),
      m_root(other.m_root), m_nextId(other.m_nextId)
{
    m_solved.resize(other.m_solved.size());
    for (size_t i = 0; i < other.m_solved.size(); ++i)
        if (other.m_solved[i])
            m_solved[i] = other.m_solved[i]->clone();
}

SpatialPoseTree& SpatialPoseTree::operator=(const SpatialPoseTree& other)
{
    if (this != &other) {
        SpatialPoseTree copy(other);
        *this = std::move(copy);
    }
    return *this;
}

SpatialPoseTree::SpatialPoseTree(SpatialPoseTree&& other) noexcept
    : m_skeleton(std::move(other.m_skeleton)), m_frameTime(other.m_frameTime), m_clips(std::move(other.m_clips)),
      m_nodes(std::move(other.m_nodes)), m_root(other.m_root), m_nextId(other.m_nextId),
      m_solved(std::move(other.m_solved))
{
}

SpatialPoseTree& SpatialPoseTree::operator=(SpatialPoseTree&& other) noexcept
{
    m_skeleton = std::move(other.m_skeleton);
    m_frameTime = other.m_frameTime;
    m_clips = std::move(other.m_clips);
    m_nodes = std::move(other.m_nodes);
    m_root = other.m_root;
    m_nextId = other.m_nextId;
    m_solved = std::move(other.m_solved);
    return *this;
}

void SpatialPoseTree::setFrameTime(double seconds)
{
    if (std::isfinite(seconds) && seconds > 0.0)
        m_frameTime = seconds;
}

std::string SpatialPoseTree::addClip(PoseTreeClip clip, int* index)
{
    if (!clip.motion)
        return "clip \"" + clip.path + "\" has no motion";
    if (m_skeleton.jointCount() == 0 && m_clips.empty() && m_nodes.empty())
        m_skeleton = clip.motion->skeleton();
    const std::string difference = intern::layoutDifference(m_skeleton, clip.motion->skeleton());
    if (!difference.empty())
        return "clip \"" + clip.path + "\" has another skeleton: " + difference;
    m_clips.push_back(std::move(clip));
    if (index)
        *index = static_cast<int>(m_clips.size()) - 1;
    return {};
}

std::string SpatialPoseTree::setClipPath(int index, std::string path)
{
    if (index < 0 || index >= static_cast<int>(m_clips.size()))
        return "the tree has no clip " + std::to_string(index);
    m_clips[static_cast<size_t>(index)].path = std::move(path);
    return {};
}

int SpatialPoseTree::indexOf(PoseTreeNodeId id) const
{
    // Nodes are appended with growing ids and removed in place, so they stay
    // sorted by id: a search, not a scan (readers and edits ask per node,
    // which made reading a large tree quadratic).
    const auto it = std::lower_bound(m_nodes.begin(), m_nodes.end(), id,
                                     [](const PoseTreeNode& node, PoseTreeNodeId wanted) { return node.id < wanted; });
    return it != m_nodes.end() && it->id == id ? static_cast<int>(it - m_nodes.begin()) : -1;
}

std::vector<PoseTreeNodeId> SpatialPoseTree::nodeIds() const
{
    std::vector<PoseTreeNodeId> out;
    if (m_root == kNoPoseTreeNode)
        return out;
    std::vector<PoseTreeNodeId> stack{m_root};
    while (!stack.empty()) {
        const PoseTreeNodeId id = stack.back();
        stack.pop_back();
        out.push_back(id);
        const PoseTreeNode* n = node(id);
        if (n)
            stack.insert(stack.end(), n->children.rbegin(), n->children.rend());
    }
    return out;
}

const PoseTreeNode* SpatialPoseTree::node(PoseTreeNodeId id) const
{
    const int index = indexOf(id);
    return index < 0 ? nullptr : &m_nodes[static_cast<size_t>(index)];
}

const PoseTreeNode* SpatialPoseTree::findNode(std::string_view name) const
{
    for (PoseTreeNodeId id : nodeIds())
        if (node(id)->name == name)
            return node(id);
    return nullptr;
}

void SpatialPoseTree::notify(PoseTreeChange::Kind kind, PoseTreeNodeId id) const
{
    if (m_listener)
        m_listener(PoseTreeChange{kind, id});
}

void SpatialPoseTree::setListener(std::function<void(const PoseTreeChange&)> listener)
{
    m_listener = std::move(listener);
}

void SpatialPoseTree::invalidate(int index) const
{
    if (index >= 0 && static_cast<size_t>(index) < m_solved.size())
        m_solved[static_cast<size_t>(index)].reset();
}

void SpatialPoseTree::invalidateReference(int index) const
{
    // A parent whose first target is this node's output takes this node's
    // reference as its own, so its encoding changes with it.
    while (index >= 0) {
        invalidate(index);
        const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
        const int parent = indexOf(n.parent);
        if (parent < 0)
            break;
        const auto& parentTargets = m_nodes[static_cast<size_t>(parent)].targets;
        if (parentTargets.empty() || parentTargets.front().child != n.id)
            break;
        index = parent;
    }
}

std::string SpatialPoseTree::addNode(std::string name, int dims, PoseTreeNodeId parent, PoseTreeNodeId* id)
{
    if (dims != 2 && dims != 3)
        return "a control space has 2 or 3 dimensions, not " + std::to_string(dims);
    int parentIndex = -1;
    if (parent == kNoPoseTreeNode) {
        if (m_root != kNoPoseTreeNode)
            return "the tree already has a root (node " + std::to_string(m_root) + ")";
    } else {
        parentIndex = indexOf(parent);
        if (parentIndex < 0)
            return "there is no node " + std::to_string(parent) + " to add a child to";
    }
    PoseTreeNode n;
    n.id = m_nextId++;
    n.name = std::move(name);
    n.parent = parent;
    n.dims = dims;
    m_nodes.push_back(std::move(n));
    m_solved.resize(m_nodes.size());
    const PoseTreeNodeId newId = m_nodes.back().id;
    if (parentIndex >= 0)
        m_nodes[static_cast<size_t>(parentIndex)].children.push_back(newId);
    else
        m_root = newId;
    if (id)
        *id = newId;
    notify(PoseTreeChange::Kind::NodeAdded, newId);
    // The parent's children changed too (an undo puts both back).
    if (parent != kNoPoseTreeNode)
        notify(PoseTreeChange::Kind::NodeChanged, parent);
    return {};
}

void SpatialPoseTree::removeTargetsAt(int index, const std::vector<int>& sortedTargets)
{
    if (sortedTargets.empty())
        return;
    auto& targets = m_nodes[static_cast<size_t>(index)].targets;
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    const bool branchesOnly = std::all_of(sortedTargets.begin(), sortedTargets.end(),
                                          [&](int t) { return !targets[static_cast<size_t>(t)].branch.empty(); });
    if (sortedTargets.front() == 0) {
        invalidateReference(index);
    } else if (s && branchesOnly) {
        // The own solve never saw them: kept bit for bit, so deleting a
        // branch gives back exactly what the node played before it.
        intern::renumberTargets(s->own, sortedTargets);
        s->withBranches.clear();
    } else {
        invalidate(index);
    }
    for (auto it = sortedTargets.rbegin(); it != sortedTargets.rend(); ++it)
        targets.erase(targets.begin() + *it);
}

std::string SpatialPoseTree::removeNode(PoseTreeNodeId id)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    std::vector<PoseTreeNodeId> removed;
    std::vector<PoseTreeNodeId> stack{id};
    while (!stack.empty()) {
        const PoseTreeNodeId current = stack.back();
        stack.pop_back();
        removed.push_back(current);
        const PoseTreeNode* n = node(current);
        stack.insert(stack.end(), n->children.begin(), n->children.end());
    }
    const PoseTreeNodeId parent = m_nodes[static_cast<size_t>(index)].parent;
    const int parentIndex = indexOf(parent);
    bool parentTargetsChanged = false;
    if (parentIndex >= 0) {
        PoseTreeNode& p = m_nodes[static_cast<size_t>(parentIndex)];
        std::vector<int> fed;
        for (size_t t = 0; t < p.targets.size(); ++t)
            if (p.targets[t].child == id)
                fed.push_back(static_cast<int>(t));
        removeTargetsAt(parentIndex, fed);
        parentTargetsChanged = !fed.empty();
        std::erase(p.children, id);
    } else {
        m_root = kNoPoseTreeNode;
    }
    for (PoseTreeNodeId r : removed) {
        const int i = indexOf(r);
        m_nodes.erase(m_nodes.begin() + i);
        m_solved.erase(m_solved.begin() + i);
    }
    for (PoseTreeNodeId r : removed)
        notify(PoseTreeChange::Kind::NodeRemoved, r);
    if (parentTargetsChanged)
        notify(PoseTreeChange::Kind::TargetsChanged, parent);
    if (parentIndex >= 0)
        notify(PoseTreeChange::Kind::NodeChanged, parent);
    return {};
}

std::string SpatialPoseTree::renameNode(PoseTreeNodeId id, std::string name)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    m_nodes[static_cast<size_t>(index)].name = std::move(name);
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::setMask(PoseTreeNodeId id, JointMask mask)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    if (mask.size() != 0 && mask.size() != m_skeleton.jointCount())
        return "the mask covers " + std::to_string(mask.size()) + " joints where the skeleton has " +
               std::to_string(m_skeleton.jointCount());
    m_nodes[static_cast<size_t>(index)].mask = std::move(mask);
    invalidate(index);
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::setSubtreeFile(PoseTreeNodeId id, std::string relativePath)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    if (relativePath.find('\0') != std::string::npos)
        return "a subtree file name cannot hold a NUL character";
    if (!relativePath.empty() && (relativePath.front() == '/' || relativePath.front() == '\\' ||
                                  (relativePath.size() > 1 && relativePath[1] == ':')))
        return "subtree file \"" + relativePath + "\" must be relative to the file that refers to it";
    m_nodes[static_cast<size_t>(index)].subtreeFile = std::move(relativePath);
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::setEmbedding(PoseTreeNodeId id, int clip, int firstFrame)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    if (clip < -1 || clip >= static_cast<int>(m_clips.size()))
        return "there is no clip " + std::to_string(clip) + " (the tree has " + std::to_string(m_clips.size()) + ")";
    if (clip >= 0 && (firstFrame < 0 || firstFrame >= m_clips[static_cast<size_t>(clip)].motion->frameCount()))
        return "frame " + std::to_string(firstFrame) + " is outside clip \"" + m_clips[static_cast<size_t>(clip)].path +
               "\" (" + std::to_string(m_clips[static_cast<size_t>(clip)].motion->frameCount()) + " frames)";
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    n.clip = clip;
    n.firstFrame = clip >= 0 ? firstFrame : 0;
    if (clip < 0)
        n.rootPathFromClip = false;
    if (m_solved[static_cast<size_t>(index)])
        m_solved[static_cast<size_t>(index)]->ground.reset();
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::setRootPathFromClip(PoseTreeNodeId id, bool on)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (on && n.clip < 0)
        return "node " + std::to_string(id) + " has no embedded clip to take the root path from";
    n.rootPathFromClip = on;
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::checkTargets(const PoseTreeNode& n, std::vector<PoseTarget>& targets) const
{
    const std::string where = "node " + std::to_string(n.id) + ": ";
    std::vector<PoseTreeNodeId> fed;
    for (const PoseTarget& t : n.targets)
        if (t.child != kNoPoseTreeNode)
            fed.push_back(t.child);
    for (size_t i = 0; i < targets.size(); ++i) {
        PoseTarget& t = targets[i];
        const std::string what = where + (n.targets.empty() ? "target " : "new target ") + std::to_string(i) + ": ";
        if (!t.at.allFinite())
            return what + "its position is not finite";
        if (n.dims == 2)
            t.at.z() = 0.0;
        if (t.pose.has_value() == (t.child != kNoPoseTreeNode))
            return what + "a target has either a pose or a child, exactly one";
        if (t.pose) {
            const std::string problem = intern::poseProblem(m_skeleton, *t.pose);
            if (!problem.empty())
                return what + problem;
        } else {
            if (std::find(n.children.begin(), n.children.end(), t.child) == n.children.end())
                return what + "node " + std::to_string(t.child) + " is not a child of this node";
            if (std::find(fed.begin(), fed.end(), t.child) != fed.end())
                return what + "child " + std::to_string(t.child) + " already feeds a target of this node";
            fed.push_back(t.child);
        }
        if (t.sourceClip >= static_cast<int>(m_clips.size()) || t.sourceClip < -1)
            return what + "there is no clip " + std::to_string(t.sourceClip);
        if (!t.branch.empty() &&
            std::none_of(n.branches.begin(), n.branches.end(), [&](const auto& b) { return b.name == t.branch; }))
            return what + "there is no branch \"" + t.branch + "\"";
    }
    std::vector<Eigen::Vector3d> positions;
    positions.reserve(n.targets.size() + targets.size());
    for (const PoseTarget& t : n.targets)
        positions.push_back(t.at);
    for (const PoseTarget& t : targets)
        positions.push_back(t.at);
    const auto pair =
        intern::coincidentPair(positions, static_cast<int>(n.targets.size()), intern::coincidenceTolerance(positions));
    if (pair[0] >= 0) {
        const int old = static_cast<int>(n.targets.size());
        // "new" only where old and new targets could be confused.
        auto name = [&](int i) {
            return i < old ? "target " + std::to_string(i)
                           : (old > 0 ? "new target " : "target ") + std::to_string(i - old);
        };
        return where + name(pair[1]) + " coincides with " + name(pair[0]);
    }
    return {};
}

std::string SpatialPoseTree::appendTargets(int index, std::vector<PoseTarget> targets)
{
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    std::string problem = checkTargets(n, targets);
    if (!problem.empty())
        return problem;
    if (targets.empty())
        return {};
    const size_t first = n.targets.size();
    std::vector<int> ownRows;
    bool newChildren = false;
    for (size_t i = 0; i < targets.size(); ++i)
        if (targets[i].branch.empty()) {
            ownRows.push_back(static_cast<int>(first + i));
            newChildren = newChildren || !targets[i].pose;
        }
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    const bool wasEmpty = n.targets.empty();
    for (PoseTarget& t : targets)
        n.targets.push_back(std::move(t));
    if (wasEmpty) {
        invalidateReference(index);
    } else if (s && !ownRows.empty()) {
        if (s->own.error.empty() && s->own.rbf.isSolved() && !newChildren) {
            // The bordered update keeps a large solved space interactive. (A
            // new child target adds an indicator column, so it solves again.)
            problem = intern::extendTargets(s->own, n, s->encoding, ownRows);
            if (!problem.empty()) {
                n.targets.resize(first);
                return problem;
            }
            s->withBranches.clear();
        } else {
            invalidate(index);
        }
    } else if (s) {
        // Targets of branches only: the main path's solve stays.
        s->withBranches.clear();
    }
    return {};
}

std::string SpatialPoseTree::addTarget(PoseTreeNodeId id, PoseTarget target)
{
    std::vector<PoseTarget> targets;
    targets.push_back(std::move(target));
    return addTargets(id, std::move(targets));
}

std::string SpatialPoseTree::addTargets(PoseTreeNodeId id, std::vector<PoseTarget> targets)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    const std::string problem = appendTargets(index, std::move(targets));
    if (problem.empty())
        notify(PoseTreeChange::Kind::TargetsChanged, id);
    return problem;
}

std::string SpatialPoseTree::moveTarget(PoseTreeNodeId id, int target, const Eigen::Vector3d& at)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (target < 0 || target >= static_cast<int>(n.targets.size()))
        return "node " + std::to_string(id) + " has no target " + std::to_string(target);
    if (!at.allFinite())
        return "node " + std::to_string(id) + ": target " + std::to_string(target) + " cannot move to a position " +
               "that is not finite";
    Eigen::Vector3d moved = at;
    if (n.dims == 2)
        moved.z() = 0.0;
    std::vector<Eigen::Vector3d> positions;
    for (size_t i = 0; i < n.targets.size(); ++i)
        if (static_cast<int>(i) != target)
            positions.push_back(n.targets[i].at);
    positions.push_back(moved);
    const auto pair = intern::coincidentPair(positions, static_cast<int>(positions.size()) - 1,
                                             intern::coincidenceTolerance(positions));
    if (pair[0] >= 0)
        return "node " + std::to_string(id) + ": target " + std::to_string(target) + " would coincide with target " +
               std::to_string(pair[0] < target ? pair[0] : pair[0] + 1);
    n.targets[static_cast<size_t>(target)].at = moved;
    // The reference is target 0's pose, not its place: it stays.
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    if (s && !n.targets[static_cast<size_t>(target)].branch.empty())
        s->withBranches.clear();  // not in the own solve
    else
        refreshOwn(index);
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

std::string SpatialPoseTree::setTargetPose(PoseTreeNodeId id, int target, Pose pose, int sourceClip, int sourceFrame)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    const std::string where = "node " + std::to_string(id) + ": target " + std::to_string(target) + ": ";
    if (target < 0 || target >= static_cast<int>(n.targets.size()))
        return "node " + std::to_string(id) + " has no target " + std::to_string(target);
    PoseTarget& t = n.targets[static_cast<size_t>(target)];
    if (!t.pose)
        return where + "it is fed by child " + std::to_string(t.child) + ", not an explicit pose";
    const std::string problem = intern::poseProblem(m_skeleton, pose);
    if (!problem.empty())
        return where + problem;
    if (sourceClip < -1 || sourceClip >= static_cast<int>(m_clips.size()))
        return where + "there is no clip " + std::to_string(sourceClip);
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    t.pose = std::move(pose);
    t.sourceClip = sourceClip;
    t.sourceFrame = sourceClip >= 0 ? sourceFrame : -1;
    if (target == 0)
        invalidateReference(index);
    else if (s && !t.branch.empty())
        s->withBranches.clear();  // not in the own solve
    else
        refreshOwn(index);
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

void SpatialPoseTree::refreshOwn(int index)
{
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    if (!s)
        return;
    // The own targets' solve follows the edit by a low-rank update (a move
    // changes one row and column of the system); the branches' solves,
    // copies of it with more targets, are made again when next played.
    if (s->own.error.empty() && s->own.rbf.isSolved() &&
        intern::refreshTargets(s->own, m_nodes[static_cast<size_t>(index)], s->encoding, s->placeholder).empty())
        s->withBranches.clear();
    else
        invalidate(index);
}

std::string SpatialPoseTree::removeTarget(PoseTreeNodeId id, int target)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    if (target < 0 || target >= static_cast<int>(m_nodes[static_cast<size_t>(index)].targets.size()))
        return "node " + std::to_string(id) + " has no target " + std::to_string(target);
    removeTargetsAt(index, {target});
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

std::string SpatialPoseTree::setCursor(PoseTreeNodeId id, CursorTrack track)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    m_nodes[static_cast<size_t>(index)].cursor = std::move(track);
    notify(PoseTreeChange::Kind::CursorChanged, id);
    return {};
}

std::string SpatialPoseTree::addBranch(PoseTreeNodeId id, PoseTreeBranch branch, std::vector<PoseTarget> newTargets)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    const std::string where = "node " + std::to_string(id) + ": ";
    if (branch.name.empty())
        return where + "a branch needs a name";
    for (const PoseTreeBranch& b : n.branches)
        if (b.name == branch.name)
            return where + "there is already a branch \"" + branch.name + "\"";
    if (branch.firstFrame < 0 || branch.lastFrame < branch.firstFrame)
        return where + "branch \"" + branch.name + "\" covers frames " + std::to_string(branch.firstFrame) + ".." +
               std::to_string(branch.lastFrame) + ", which is no range of frames";
    for (const std::string& source : branch.sources)
        if (std::none_of(n.branches.begin(), n.branches.end(), [&](const auto& b) { return b.name == source; }))
            return where + "branch \"" + branch.name + "\" draws on \"" + source +
                   "\", which is no other branch of the node";
    for (PoseTarget& t : newTargets)
        t.branch = branch.name;
    // Checked with the branch in place (targets name it), undone on refusal.
    const std::string name = branch.name;
    n.branches.push_back(std::move(branch));
    const std::string problem = appendTargets(index, std::move(newTargets));
    PoseTreeNode& after = m_nodes[static_cast<size_t>(index)];
    if (!problem.empty()) {
        after.branches.pop_back();
        return problem;
    }
    notify(PoseTreeChange::Kind::BranchesChanged, id);
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

std::string SpatialPoseTree::removeBranch(PoseTreeNodeId id, std::string_view branch)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    const auto it = std::find_if(n.branches.begin(), n.branches.end(), [&](const auto& b) { return b.name == branch; });
    if (it == n.branches.end())
        return "node " + std::to_string(id) + " has no branch \"" + std::string(branch) + "\"";
    for (const PoseTreeBranch& b : n.branches)
        if (&b != &*it && std::find(b.sources.begin(), b.sources.end(), branch) != b.sources.end())
            return "node " + std::to_string(id) + ": branch \"" + b.name + "\" blends the targets of \"" +
                   std::string(branch) + "\"; delete it first";
    n.branches.erase(it);
    std::vector<int> owned;
    for (size_t t = 0; t < n.targets.size(); ++t)
        if (n.targets[t].branch == branch)
            owned.push_back(static_cast<int>(t));
    removeTargetsAt(index, owned);
    notify(PoseTreeChange::Kind::BranchesChanged, id);
    if (!owned.empty())
        notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

}  // namespace kinema
