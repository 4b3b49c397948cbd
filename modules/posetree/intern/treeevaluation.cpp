// Evaluation of the spatial pose tree: solving nodes lazily, blending, the
// root path of an embedded clip, and play. The edits are in
// spatialposetree.cpp.

#include "treesolved.h"

#include <algorithm>
#include <cmath>

namespace kinema {

Pose SpatialPoseTree::restPose() const
{
    Pose pose;
    pose.rotations.assign(static_cast<size_t>(m_skeleton.jointCount()), Eigen::Quaterniond::Identity());
    pose.translations.assign(static_cast<size_t>(m_skeleton.translatedJointCount()), Eigen::Vector3d::Zero());
    for (const Joint& j : m_skeleton.joints())
        if (j.translationSlot >= 0)
            pose.translations[static_cast<size_t>(j.translationSlot)] = j.offset;
    return pose;
}

Pose SpatialPoseTree::referencePose(int index) const
{
    // Iterative: a chain of first targets fed by children ends at an
    // explicit pose or at a node without targets.
    while (index >= 0) {
        const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
        if (n.targets.empty())
            break;
        const PoseTarget& first = n.targets.front();
        if (first.pose)
            return *first.pose;
        index = indexOf(first.child);
    }
    return restPose();
}

SpatialPoseTree::Solved& SpatialPoseTree::solved(int index, const std::function<bool(double)>& progress) const
{
    std::unique_ptr<Solved>& slot = m_solved[static_cast<size_t>(index)];
    if (slot)
        return *slot;
    auto s = std::make_unique<Solved>();
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    s->reference = referencePose(index);
    s->encoding = PoseEncoding(m_skeleton, s->reference, n.mask);
    const auto m = static_cast<Eigen::Index>(s->encoding.size());
    s->placeholder.resize(m);
    s->encoding.encode(s->reference, s->placeholder);
    const auto count = static_cast<Eigen::Index>(n.targets.size());
    if (count > 0) {
        for (Eigen::Index i = 0; i < count; ++i) {
            const PoseTarget& t = n.targets[static_cast<size_t>(i)];
            if (!t.pose) {
                s->childTargets.push_back(static_cast<int>(i));
                s->childIds.push_back(t.child);
            }
        }
        const auto k = static_cast<Eigen::Index>(s->childTargets.size());
        Eigen::MatrixXd positions(n.dims, count);
        Eigen::MatrixXd values = Eigen::MatrixXd::Zero(count, m + k);
        Eigen::VectorXd encoded(m);
        for (Eigen::Index i = 0, child = 0; i < count; ++i) {
            const PoseTarget& t = n.targets[static_cast<size_t>(i)];
            positions.col(i) = t.at.head(n.dims);
            if (t.pose) {
                s->encoding.encode(*t.pose, encoded);
                values.row(i).head(m) = encoded.transpose();
            } else {
                values.row(i).head(m) = s->placeholder.transpose();
                values(i, m + child++) = 1.0;
            }
            s->exact[intern::positionKey(t.at, n.dims)] = static_cast<int>(i);
        }
        s->error = s->rbf.solve(positions, values, progress);
        if (!s->error.empty())
            s->error = "node " + std::to_string(n.id) + " (\"" + n.name + "\"): " + s->error;
    }
    slot = std::move(s);
    return *slot;
}

void SpatialPoseTree::applyRootPath(int index, double time, Pose& pose) const
{
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (!n.rootPathFromClip || n.clip < 0 || n.clip >= static_cast<int>(m_clips.size()) || !std::isfinite(time))
        return;
    const Motion& motion = *m_clips[static_cast<size_t>(n.clip)].motion;
    const int slot = m_skeleton.jointCount() > 0 ? m_skeleton.joint(0).translationSlot : -1;
    if (slot < 0 || motion.frameCount() == 0 || static_cast<size_t>(slot) >= pose.translations.size())
        return;
    Solved& s = solved(index);
    if (!s.ground)
        s.ground = estimateGround(motion);
    // Frame times are multiples of frameTime(); snapping the quotient keeps
    // a frame's own root position exact where t / frameTime rounds a hair off.
    double frame = n.firstFrame + time / m_frameTime;
    if (std::abs(frame - std::round(frame)) < 1e-9)
        frame = std::round(frame);
    frame = std::clamp(frame, 0.0, static_cast<double>(motion.frameCount() - 1));
    const int f0 = static_cast<int>(std::floor(frame));
    const int f1 = std::min(f0 + 1, motion.frameCount() - 1);
    const double u = frame - f0;
    const Eigen::Vector3d root =
        u == 0.0 ? motion.rootTranslation(f0)
                 : Eigen::Vector3d((1.0 - u) * motion.rootTranslation(f0) + u * motion.rootTranslation(f1));
    Eigen::Vector3d& target = pose.translations[static_cast<size_t>(slot)];
    for (int axis = 0; axis < 3; ++axis)
        if (axis != s.ground->upAxis)
            target[axis] = root[axis];
}

Pose SpatialPoseTree::output(int index, const Eigen::Vector3d& at, double time) const
{
    Solved& s = solved(index);
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    Pose out = s.reference;
    if (s.error.empty() && !n.targets.empty() && at.allFinite()) {
        const auto exact = s.exact.find(intern::positionKey(at, n.dims));
        if (exact != s.exact.end()) {
            const PoseTarget& t = n.targets[static_cast<size_t>(exact->second)];
            if (t.pose)
                intern::copyMasked(m_skeleton, n.mask, *t.pose, out);
            else
                intern::copyMasked(m_skeleton, n.mask, evaluate(t.child, time), out);
        } else {
            const Eigen::VectorXd c = at.head(n.dims);
            const Eigen::Index m = s.placeholder.size();
            Eigen::VectorXd blended(s.rbf.valueSize());
            s.rbf.evaluate(c, blended);
            if (!s.childTargets.empty()) {
                Eigen::VectorXd encoded(m);
                for (size_t k = 0; k < s.childIds.size(); ++k) {
                    s.encoding.encode(evaluate(s.childIds[k], time), encoded);
                    blended.head(m) += blended[m + static_cast<Eigen::Index>(k)] * (encoded - s.placeholder);
                }
            }
            s.encoding.decode(blended.head(m), out);
        }
    }
    applyRootPath(index, time, out);
    return out;
}

Pose SpatialPoseTree::poseAt(PoseTreeNodeId id, const Eigen::Vector3d& at, double time) const
{
    const int index = indexOf(id);
    return index < 0 ? restPose() : output(index, at, time);
}

Pose SpatialPoseTree::evaluate(PoseTreeNodeId id, double time, std::string_view branch) const
{
    const int index = indexOf(id);
    if (index < 0)
        return restPose();
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    const CursorTrack* track = &n.cursor;
    if (!branch.empty())
        for (const PoseTreeBranch& b : n.branches)
            if (b.name == branch)
                track = &b.track;
    return output(index, track->at(time), time);
}

Pose SpatialPoseTree::evaluate(double time) const
{
    return evaluate(m_root, time);
}

Motion SpatialPoseTree::play(PoseTreeNodeId id, std::string_view branch,
                             const std::function<bool(double)>& progress) const
{
    const PoseTreeNode* n = node(id);
    if (!n)
        return Motion(m_skeleton, 0, m_frameTime);
    const CursorTrack* track = branch.empty() ? &n->cursor : nullptr;
    for (const PoseTreeBranch& b : n->branches)
        if (!branch.empty() && b.name == branch)
            track = &b.track;
    if (!track || track->empty())
        return Motion(m_skeleton, 0, m_frameTime);
    const double first = std::ceil(track->startTime() / m_frameTime - 1e-9);
    const double last = std::floor(track->endTime() / m_frameTime + 1e-9);
    if (!std::isfinite(first) || !std::isfinite(last) || last < first || last - first + 1 > kMaxPlayFrames ||
        std::abs(first) > 2e9 || std::abs(last) > 2e9)
        return Motion(m_skeleton, 0, m_frameTime);
    const int count = static_cast<int>(last - first) + 1;
    const auto firstFrame = static_cast<long long>(first);
    Motion motion(m_skeleton, count, m_frameTime);
    for (int i = 0; i < count; ++i) {
        if (progress && !progress(static_cast<double>(i) / count))
            return Motion(m_skeleton, 0, m_frameTime);
        const double t = CursorTrack::frameTime(static_cast<int>(firstFrame + i), m_frameTime);
        motion.setPose(i, evaluate(id, t, branch));
    }
    if (progress)
        progress(1.0);
    return motion;
}

std::string SpatialPoseTree::solveAll(const std::function<bool(double)>& progress) const
{
    const std::vector<PoseTreeNodeId> ids = nodeIds();
    std::string first;
    for (size_t i = 0; i < ids.size(); ++i) {
        const double begin = static_cast<double>(i) / ids.size(), span = 1.0 / ids.size();
        bool cancelled = false;
        auto scaled = [&](double f) {
            if (progress && !progress(begin + span * f))
                cancelled = true;
            return !cancelled;
        };
        const Solved& s = solved(indexOf(ids[i]), scaled);
        if (cancelled) {
            // A cancelled solve is not a property of the node: drop it.
            invalidate(indexOf(ids[i]));
            return "cancelled";
        }
        if (first.empty() && !s.error.empty())
            first = s.error;
    }
    if (progress)
        progress(1.0);
    return first;
}

}  // namespace kinema
