// The structural edits of SpatialPoseTree that commands need beyond the
// engine's own: re-parenting, the dimension of a space, and snapshots that
// put touched nodes back bit for bit on undo.

#include "../spatialposetree.h"
#include "treechecks.h"
#include "treesolved.h"

#include <algorithm>
#include <map>

namespace kinema {

std::string SpatialPoseTree::reparentNode(PoseTreeNodeId id, PoseTreeNodeId parent)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    const int parentIndex = indexOf(parent);
    if (parentIndex < 0)
        return "there is no node " + std::to_string(parent) + " to move node " + std::to_string(id) + " under";
    if (id == m_root)
        return "node " + std::to_string(id) + " is the root, which has no parent to leave";
    for (PoseTreeNodeId up = parent; up != kNoPoseTreeNode; up = node(up)->parent)
        if (up == id)
            return "node " + std::to_string(parent) + " lies in the subtree of node " + std::to_string(id) +
                   ", which cannot go under itself";
    const PoseTreeNodeId oldParent = m_nodes[static_cast<size_t>(index)].parent;
    if (oldParent == parent)
        return "node " + std::to_string(id) + " is already a child of node " + std::to_string(parent);
    const int oldIndex = indexOf(oldParent);
    PoseTreeNode& old = m_nodes[static_cast<size_t>(oldIndex)];
    std::vector<int> fed;
    for (size_t t = 0; t < old.targets.size(); ++t)
        if (old.targets[t].child == id)
            fed.push_back(static_cast<int>(t));
    removeTargetsAt(oldIndex, fed);
    std::erase(m_nodes[static_cast<size_t>(oldIndex)].children, id);
    m_nodes[static_cast<size_t>(parentIndex)].children.push_back(id);
    m_nodes[static_cast<size_t>(index)].parent = parent;
    if (!fed.empty())
        notify(PoseTreeChange::Kind::TargetsChanged, oldParent);
    notify(PoseTreeChange::Kind::NodeChanged, oldParent);
    notify(PoseTreeChange::Kind::NodeChanged, parent);
    notify(PoseTreeChange::Kind::NodeChanged, id);
    return {};
}

std::string SpatialPoseTree::setDims(PoseTreeNodeId id, int dims)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    if (dims != 2 && dims != 3)
        return "a control space has 2 or 3 dimensions, not " + std::to_string(dims);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (n.dims == dims)
        return "node " + std::to_string(id) + " is already " + std::to_string(dims) + "D";
    if (dims == 2) {
        std::vector<Eigen::Vector3d> flat;
        flat.reserve(n.targets.size());
        for (const PoseTarget& t : n.targets)
            flat.emplace_back(t.at.x(), t.at.y(), 0.0);
        const auto pair = intern::coincidentPair(flat, 0, intern::coincidenceTolerance(flat));
        if (pair[0] >= 0)
            return "node " + std::to_string(id) + ": in 2D target " + std::to_string(pair[1]) +
                   " would coincide with target " + std::to_string(pair[0]);
        auto flatten = [](CursorTrack& track) {
            std::vector<Eigen::Vector3d> positions = track.positions();
            for (Eigen::Vector3d& p : positions)
                p.z() = 0.0;
            track.setKeys(track.times(), std::move(positions));
        };
        for (PoseTarget& t : n.targets)
            t.at.z() = 0.0;
        flatten(n.cursor);
        for (PoseTreeBranch& b : n.branches)
            flatten(b.track);
    }
    n.dims = dims;
    invalidate(index);
    notify(PoseTreeChange::Kind::NodeChanged, id);
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    notify(PoseTreeChange::Kind::CursorChanged, id);
    if (!n.branches.empty())
        notify(PoseTreeChange::Kind::BranchesChanged, id);
    return {};
}

std::string SpatialPoseTree::moveTargets(PoseTreeNodeId id, const std::vector<int>& targets,
                                         const std::vector<Eigen::Vector3d>& at)
{
    const int index = indexOf(id);
    if (index < 0)
        return "there is no node " + std::to_string(id);
    PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (targets.size() != at.size())
        return "node " + std::to_string(id) + ": " + std::to_string(targets.size()) + " targets to move but " +
               std::to_string(at.size()) + " positions";
    std::vector<Eigen::Vector3d> positions;
    positions.reserve(n.targets.size());
    for (const PoseTarget& t : n.targets)
        positions.push_back(t.at);
    bool branchOnly = true;
    for (size_t i = 0; i < targets.size(); ++i) {
        const int t = targets[i];
        if (t < 0 || t >= static_cast<int>(n.targets.size()))
            return "node " + std::to_string(id) + " has no target " + std::to_string(t);
        if (!at[i].allFinite())
            return "node " + std::to_string(id) + ": target " + std::to_string(t) +
                   " cannot move to a position that is not finite";
        positions[static_cast<size_t>(t)] = at[i];
        if (n.dims == 2)
            positions[static_cast<size_t>(t)].z() = 0.0;
        branchOnly = branchOnly && !n.targets[static_cast<size_t>(t)].branch.empty();
    }
    const auto pair = intern::coincidentPair(positions, 0, intern::coincidenceTolerance(positions));
    if (pair[0] >= 0)
        return "node " + std::to_string(id) + ": target " + std::to_string(pair[1]) + " would coincide with target " +
               std::to_string(pair[0]);
    for (size_t t = 0; t < positions.size(); ++t)
        n.targets[t].at = positions[t];
    Solved* s = m_solved[static_cast<size_t>(index)].get();
    if (s && branchOnly)
        s->withBranches.clear();
    else
        refreshOwn(index);
    notify(PoseTreeChange::Kind::TargetsChanged, id);
    return {};
}

std::string SpatialPoseTree::replaceSubtree(PoseTreeNodeId id, const SpatialPoseTree& source)
{
    if (indexOf(id) < 0)
        return "there is no node " + std::to_string(id);
    if (source.root() == kNoPoseTreeNode)
        return "the new subtree has no nodes";
    if (const std::string difference = intern::layoutDifference(m_skeleton, source.skeleton()); !difference.empty())
        return "the new subtree has another skeleton: " + difference;
    // Its clips as indices of ours.
    std::vector<int> clipOf;
    std::vector<PoseTreeClip> clips = m_clips;
    for (const PoseTreeClip& c : source.clips()) {
        const auto same =
            std::find_if(clips.begin(), clips.end(), [&](const PoseTreeClip& o) { return o.path == c.path; });
        if (same != clips.end()) {
            clipOf.push_back(static_cast<int>(same - clips.begin()));
        } else {
            clipOf.push_back(static_cast<int>(clips.size()));
            clips.push_back(c);
        }
    }
    // The old descendants go; the node stays in place.
    std::vector<PoseTreeNodeId> removed;
    std::vector<PoseTreeNodeId> stack = node(id)->children;
    while (!stack.empty()) {
        const PoseTreeNodeId current = stack.back();
        stack.pop_back();
        removed.push_back(current);
        const PoseTreeNode* n = node(current);
        stack.insert(stack.end(), n->children.begin(), n->children.end());
    }
    // Fresh ids for the source's nodes, its root mapped to `id`.
    std::map<PoseTreeNodeId, PoseTreeNodeId> idOf;
    PoseTreeNodeId next = m_nextId;
    const std::vector<PoseTreeNodeId> sourceIds = source.nodeIds();
    for (PoseTreeNodeId s : sourceIds)
        idOf[s] = s == source.root() ? id : next++;
    auto remap = [&](PoseTreeNode n) {
        n.id = idOf.at(n.id);
        for (PoseTreeNodeId& c : n.children)
            c = idOf.at(c);
        for (PoseTarget& t : n.targets) {
            if (t.child != kNoPoseTreeNode)
                t.child = idOf.at(t.child);
            if (t.sourceClip >= 0)
                t.sourceClip = clipOf[static_cast<size_t>(t.sourceClip)];
        }
        if (n.clip >= 0)
            n.clip = clipOf[static_cast<size_t>(n.clip)];
        return n;
    };
    PoseTreeSnapshot after;
    after.root = m_root;
    after.nextId = next;
    after.clips = std::move(clips);
    after.absent = removed;
    for (PoseTreeNodeId s : sourceIds) {
        PoseTreeNode n = remap(*source.node(s));
        if (n.id == id) {
            const PoseTreeNode& old = *node(id);
            n.parent = old.parent;
            n.subtreeFile = old.subtreeFile;
        } else {
            n.parent = idOf.at(source.node(s)->parent);
        }
        after.nodes.push_back(std::move(n));
    }
    std::sort(after.nodes.begin(), after.nodes.end(),
              [](const PoseTreeNode& a, const PoseTreeNode& b) { return a.id < b.id; });
    std::sort(after.absent.begin(), after.absent.end());
    restore(after);
    return {};
}

PoseTreeSnapshot SpatialPoseTree::snapshot(const std::vector<PoseTreeNodeId>& ids) const
{
    PoseTreeSnapshot s;
    std::vector<PoseTreeNodeId> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (PoseTreeNodeId id : sorted) {
        if (const PoseTreeNode* n = node(id))
            s.nodes.push_back(*n);
        else
            s.absent.push_back(id);
    }
    s.root = m_root;
    s.nextId = m_nextId;
    s.clips = m_clips;
    return s;
}

void SpatialPoseTree::restore(const PoseTreeSnapshot& s)
{
    std::vector<PoseTreeNodeId> removed;
    for (PoseTreeNodeId id : s.absent) {
        const int index = indexOf(id);
        if (index < 0)
            continue;
        m_nodes.erase(m_nodes.begin() + index);
        m_solved.erase(m_solved.begin() + index);
        removed.push_back(id);
    }
    std::vector<PoseTreeNodeId> added, replaced;
    for (const PoseTreeNode& n : s.nodes) {
        const auto it = std::lower_bound(m_nodes.begin(), m_nodes.end(), n.id,
                                         [](const PoseTreeNode& a, PoseTreeNodeId wanted) { return a.id < wanted; });
        const auto position = it - m_nodes.begin();
        if (it != m_nodes.end() && it->id == n.id) {
            *it = n;
            replaced.push_back(n.id);
        } else {
            m_nodes.insert(it, n);
            m_solved.insert(m_solved.begin() + position, nullptr);
            added.push_back(n.id);
        }
    }
    m_root = s.root;
    m_nextId = s.nextId;
    m_clips = s.clips;
    // Only now is the tree whole again, so references are followed after
    // every node is in place.
    for (PoseTreeNodeId id : replaced)
        invalidateReference(indexOf(id));
    for (PoseTreeNodeId id : added)
        invalidateReference(indexOf(id));
    for (PoseTreeNodeId id : removed)
        notify(PoseTreeChange::Kind::NodeRemoved, id);
    for (PoseTreeNodeId id : added)
        notify(PoseTreeChange::Kind::NodeAdded, id);
    for (PoseTreeNodeId id : replaced)
        for (auto kind : {PoseTreeChange::Kind::NodeChanged, PoseTreeChange::Kind::TargetsChanged,
                          PoseTreeChange::Kind::CursorChanged, PoseTreeChange::Kind::BranchesChanged})
            notify(kind, id);
}

}  // namespace kinema
