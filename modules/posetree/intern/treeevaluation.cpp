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

namespace {

// The positions (dims x rows) and values (rows x (m + child targets)) that
// a solve over the node's targets `rows` interpolates. The explicit poses'
// signs agree between neighbouring targets (a root turning past 180 degrees
// from the reference would otherwise blend the long way between two targets
// a few degrees apart); a child-fed target has the placeholder and a 1 in
// its indicator column.
void targetSystem(const PoseTreeNode& n, const PoseEncoding& encoding, const Eigen::VectorXd& placeholder,
                  const std::vector<int>& rows, Eigen::MatrixXd& positions, Eigen::MatrixXd& values)
{
    const auto count = static_cast<Eigen::Index>(rows.size());
    const auto m = static_cast<Eigen::Index>(encoding.size());
    Eigen::Index children = 0;
    for (int row : rows)
        children += n.targets[static_cast<size_t>(row)].pose ? 0 : 1;
    positions.resize(n.dims, count);
    values = Eigen::MatrixXd::Zero(count, m + children);
    std::vector<Pose> poses;
    std::vector<Eigen::Index> poseRows;
    for (Eigen::Index i = 0, child = 0; i < count; ++i) {
        const PoseTarget& t = n.targets[static_cast<size_t>(rows[static_cast<size_t>(i)])];
        positions.col(i) = t.at.head(n.dims);
        if (t.pose) {
            poses.push_back(*t.pose);
            poseRows.push_back(i);
        } else {
            values.row(i).head(m) = placeholder.transpose();
            values(i, m + child++) = 1.0;
        }
    }
    if (poses.empty())
        return;
    Eigen::MatrixXd posePositions(n.dims, static_cast<Eigen::Index>(poseRows.size()));
    for (size_t p = 0; p < poseRows.size(); ++p)
        posePositions.col(static_cast<Eigen::Index>(p)) = positions.col(poseRows[p]);
    const Eigen::MatrixXd encoded = encoding.encodeTargets(poses, posePositions);
    for (size_t p = 0; p < poseRows.size(); ++p)
        values.row(poseRows[p]).head(m) = encoded.row(static_cast<Eigen::Index>(p));
}

Eigen::Vector3d atOf(const Eigen::VectorXd& column)
{
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    at.head(column.size()) = column;
    return at;
}

}  // namespace

intern::TargetSolve intern::solveTargets(const PoseTreeNode& n, const PoseEncoding& encoding,
                                         const Eigen::VectorXd& placeholder, std::vector<int> rows,
                                         const std::function<bool(double)>& progress)
{
    TargetSolve set;
    set.rows = std::move(rows);
    if (set.rows.empty())
        return set;
    for (int row : set.rows) {
        const PoseTarget& t = n.targets[static_cast<size_t>(row)];
        if (!t.pose)
            set.childIds.push_back(t.child);
        set.exact[positionKey(t.at, n.dims)] = row;
    }
    Eigen::MatrixXd positions, values;
    targetSystem(n, encoding, placeholder, set.rows, positions, values);
    set.error = set.rbf.solve(positions, values, progress);
    if (!set.error.empty())
        set.error = "node " + std::to_string(n.id) + " (\"" + n.name + "\"): " + set.error;
    return set;
}

std::string intern::refreshTargets(TargetSolve& set, const PoseTreeNode& n, const PoseEncoding& encoding,
                                   const Eigen::VectorXd& placeholder)
{
    Eigen::MatrixXd positions, values;
    targetSystem(n, encoding, placeholder, set.rows, positions, values);
    const Eigen::MatrixXd& before = set.rbf.positions();
    if (values.cols() != set.rbf.valueSize() || positions.cols() != before.cols())
        return "node " + std::to_string(n.id) + ": its child targets changed";
    // Where a target moved the spanning tree of the alignment may change
    // too, and with it the signs of a few other targets: those rows change
    // with it, as a fresh solve would have them.
    std::vector<int> changed;
    for (Eigen::Index i = 0; i < positions.cols(); ++i)
        if (positions.col(i) != before.col(i) || values.row(i) != set.rbf.values().row(i))
            changed.push_back(static_cast<int>(i));
    if (changed.empty())
        return {};
    std::vector<Eigen::Vector3d> moved;
    for (int i : changed)
        moved.push_back(atOf(before.col(i)));
    const std::string problem =
        set.rbf.updateTargets(changed, positions(Eigen::all, changed), values(changed, Eigen::all));
    if (!problem.empty())
        return "node " + std::to_string(n.id) + ": " + problem;
    set.single.reset();
    for (size_t k = 0; k < changed.size(); ++k) {
        const int target = set.rows[static_cast<size_t>(changed[k])];
        const auto old = set.exact.find(positionKey(moved[k], n.dims));
        if (old != set.exact.end() && old->second == target)
            set.exact.erase(old);
        set.exact[positionKey(n.targets[static_cast<size_t>(target)].at, n.dims)] = target;
    }
    return {};
}

std::string intern::extendTargets(TargetSolve& set, const PoseTreeNode& n, const PoseEncoding& encoding,
                                  const std::vector<int>& rows)
{
    const auto m = static_cast<Eigen::Index>(encoding.size());
    const auto count = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd positions(n.dims, count);
    // Zero in the indicator columns: a new target is none of the child targets.
    Eigen::MatrixXd values = Eigen::MatrixXd::Zero(count, set.rbf.valueSize());
    Eigen::VectorXd encoded(m);
    for (Eigen::Index i = 0; i < count; ++i) {
        const PoseTarget& t = n.targets[static_cast<size_t>(rows[static_cast<size_t>(i)])];
        positions.col(i) = t.at.head(n.dims);
        // Signs as the nearest target already there has them (see solveTargets).
        Eigen::Index nearest = 0;
        (set.rbf.positions().colwise() - positions.col(i)).colwise().squaredNorm().minCoeff(&nearest);
        encoding.encode(*t.pose, encoded, set.rbf.values().row(nearest).head(m).transpose());
        values.row(i).head(m) = encoded.transpose();
    }
    const std::string problem = set.rbf.addTargets(positions, values);
    if (!problem.empty())
        return "node " + std::to_string(n.id) + ": " + problem;
    set.single.reset();
    for (int row : rows) {
        set.rows.push_back(row);
        set.exact[positionKey(n.targets[static_cast<size_t>(row)].at, n.dims)] = row;
    }
    return {};
}

void intern::renumberTargets(TargetSolve& set, const std::vector<int>& removed)
{
    auto renumbered = [&](int index) {
        return index - static_cast<int>(std::lower_bound(removed.begin(), removed.end(), index) - removed.begin());
    };
    for (int& row : set.rows)
        row = renumbered(row);
    for (auto& entry : set.exact)
        entry.second = renumbered(entry.second);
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
    s->placeholder.resize(static_cast<Eigen::Index>(s->encoding.size()));
    s->encoding.encode(s->reference, s->placeholder);
    std::vector<int> own;
    for (size_t i = 0; i < n.targets.size(); ++i)
        if (n.targets[i].branch.empty())
            own.push_back(static_cast<int>(i));
    s->own = intern::solveTargets(n, s->encoding, s->placeholder, std::move(own), progress);
    slot = std::move(s);
    return *slot;
}

const intern::TargetSolve& SpatialPoseTree::solvedWith(int index, const std::vector<std::string>& branches) const
{
    Solved& s = solved(index);
    if (branches.empty() || !s.own.error.empty())
        return s.own;
    const auto known = s.withBranches.find(branches);
    if (known != s.withBranches.end())
        return known->second ? *known->second : s.own;
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    std::vector<int> extra;
    bool children = false;
    for (size_t i = 0; i < n.targets.size(); ++i) {
        const PoseTarget& t = n.targets[i];
        if (!t.branch.empty() && std::binary_search(branches.begin(), branches.end(), t.branch)) {
            extra.push_back(static_cast<int>(i));
            children = children || !t.pose;
        }
    }
    std::unique_ptr<intern::TargetSolve>& slot = s.withBranches[branches];
    if (extra.empty())
        return s.own;
    if (!children && s.own.rbf.isSolved()) {
        // The own solve stays as it is, so what the main path plays does
        // not depend on which branches were played before.
        slot = std::make_unique<intern::TargetSolve>(s.own);
        slot->error = intern::extendTargets(*slot, n, s.encoding, extra);
    } else {
        // A child-fed target adds an indicator column: solve again.
        std::vector<int> rows = s.own.rows;
        rows.insert(rows.end(), extra.begin(), extra.end());
        std::sort(rows.begin(), rows.end());
        slot = std::make_unique<intern::TargetSolve>(intern::solveTargets(n, s.encoding, s.placeholder, rows));
    }
    return *slot;
}

std::vector<std::string> SpatialPoseTree::activeSources(const PoseTreeNode& n, const PoseTreeBranch& branch,
                                                        double time) const
{
    std::vector<std::string> active;
    const std::vector<std::string> own{branch.name};
    for (const std::string& name : branch.sources.empty() ? own : branch.sources) {
        const auto source =
            std::find_if(n.branches.begin(), n.branches.end(), [&](const auto& b) { return b.name == name; });
        if (source == n.branches.end())
            continue;
        // The source's frames on its own track's play grid, as editMotion keys them.
        const double start = source->track.empty() ? 0.0 : source->track.startTime();
        const double slack = 1e-6 * m_frameTime;
        const double from = start + CursorTrack::frameTime(source->firstFrame - n.firstFrame, m_frameTime);
        const double to = start + CursorTrack::frameTime(source->lastFrame - n.firstFrame, m_frameTime);
        if (time >= from - slack && time <= to + slack)
            active.push_back(name);
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    return active;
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

Pose SpatialPoseTree::output(int index, const Eigen::Vector3d& at, double time,
                             const std::vector<std::string>& branches) const
{
    const Solved& s = solved(index);
    const intern::TargetSolve& set = solvedWith(index, branches);
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    Pose out = s.reference;
    if (set.error.empty() && set.rbf.isSolved() && at.allFinite()) {
        if (!targetAt(n, set, at, time, out)) {
            Eigen::VectorXd blended(set.rbf.valueSize());
            set.rbf.evaluate(at.head(n.dims), blended);
            decodeBlend(s, blended, childOffsets(s, set, time), out);
        }
    }
    applyRootPath(index, time, out);
    return out;
}

bool SpatialPoseTree::targetAt(const PoseTreeNode& n, const intern::TargetSolve& set, const Eigen::Vector3d& at,
                               double time, Pose& out) const
{
    const auto exact = set.exact.find(intern::positionKey(at, n.dims));
    if (exact == set.exact.end())
        return false;
    const PoseTarget& t = n.targets[static_cast<size_t>(exact->second)];
    intern::copyMasked(m_skeleton, n.mask, t.pose ? *t.pose : evaluate(t.child, time), out);
    return true;
}

std::vector<Eigen::VectorXd> SpatialPoseTree::childOffsets(const Solved& s, const intern::TargetSolve& set,
                                                           double time) const
{
    std::vector<Eigen::VectorXd> offsets;
    for (const PoseTreeNodeId child : set.childIds)
        offsets.push_back(s.encoding.encode(evaluate(child, time)) - s.placeholder);
    return offsets;
}

void SpatialPoseTree::decodeBlend(const Solved& s, Eigen::VectorXd& blended,
                                  const std::vector<Eigen::VectorXd>& childOffsets, Pose& out) const
{
    // A child-fed target was solved with the placeholder value; its indicator
    // column's interpolant (its cardinal function) re-blends its current output.
    const Eigen::Index m = s.placeholder.size();
    for (size_t k = 0; k < childOffsets.size(); ++k)
        blended.head(m) += blended[m + static_cast<Eigen::Index>(k)] * childOffsets[k];
    s.encoding.decode(blended.head(m), out);
}

std::vector<std::string> SpatialPoseTree::allBranches(int index) const
{
    std::vector<std::string> all;
    for (const PoseTreeBranch& b : m_nodes[static_cast<size_t>(index)].branches)
        all.push_back(b.name);
    std::sort(all.begin(), all.end());
    return all;
}

Pose SpatialPoseTree::poseAt(PoseTreeNodeId id, const Eigen::Vector3d& at, double time) const
{
    const int index = indexOf(id);
    if (index < 0)
        return restPose();
    return output(index, at, time, allBranches(index));
}

std::vector<Pose> SpatialPoseTree::posesAtApproximately(PoseTreeNodeId id, const Eigen::Matrix3Xd& at,
                                                        double time) const
{
    const int index = indexOf(id);
    if (index < 0)
        return std::vector<Pose>(static_cast<size_t>(at.cols()), restPose());
    const Solved& s = solved(index);
    const intern::TargetSolve& set = solvedWith(index, allBranches(index));
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    std::vector<Pose> poses(static_cast<size_t>(at.cols()), s.reference);
    if (set.error.empty() && set.rbf.isSolved()) {
        // Cursors on a target give its pose exactly, as poseAt does; the rest
        // are blended together.
        std::vector<Eigen::Index> blendedColumns;
        for (Eigen::Index c = 0; c < at.cols(); ++c)
            if (at.col(c).allFinite() && !targetAt(n, set, at.col(c), time, poses[static_cast<size_t>(c)]))
                blendedColumns.push_back(c);
        if (!blendedColumns.empty()) {
            if (!set.single)
                set.single = set.rbf.singlePrecision();
            Eigen::MatrixXd cursors(n.dims, static_cast<Eigen::Index>(blendedColumns.size()));
            for (size_t b = 0; b < blendedColumns.size(); ++b)
                cursors.col(static_cast<Eigen::Index>(b)) = at.col(blendedColumns[b]).head(n.dims);
            Eigen::MatrixXf blended;
            set.single->evaluate(cursors, blended);
            const std::vector<Eigen::VectorXd> offsets = childOffsets(s, set, time);
            Eigen::VectorXd value(blended.rows());
            for (size_t b = 0; b < blendedColumns.size(); ++b) {
                value = blended.col(static_cast<Eigen::Index>(b)).cast<double>();
                decodeBlend(s, value, offsets, poses[static_cast<size_t>(blendedColumns[b])]);
            }
        }
    }
    for (Pose& pose : poses)
        applyRootPath(index, time, pose);
    return poses;
}

Pose SpatialPoseTree::evaluate(PoseTreeNodeId id, double time, std::string_view branch) const
{
    const int index = indexOf(id);
    if (index < 0)
        return restPose();
    const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
    if (!branch.empty())
        for (const PoseTreeBranch& b : n.branches)
            if (b.name == branch)
                return output(index, b.track.at(time), time, activeSources(n, b, time));
    return output(index, n.cursor.at(time), time, {});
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
        const int index = indexOf(ids[i]);
        const Solved& s = solved(index, scaled);
        if (cancelled) {
            // A cancelled solve is not a property of the node: drop it.
            invalidate(index);
            return "cancelled";
        }
        if (first.empty() && !s.own.error.empty())
            first = s.own.error;
        // Each branch with all its sources: what it plays inside its edits.
        const PoseTreeNode& n = m_nodes[static_cast<size_t>(index)];
        for (const PoseTreeBranch& b : n.branches) {
            std::vector<std::string> names = b.sources.empty() ? std::vector<std::string>{b.name} : b.sources;
            std::sort(names.begin(), names.end());
            names.erase(std::unique(names.begin(), names.end()), names.end());
            const std::string& error = solvedWith(index, names).error;
            if (first.empty() && !error.empty())
                first = error + " (branch \"" + b.name + "\")";
        }
    }
    if (progress)
        progress(1.0);
    return first;
}

}  // namespace kinema
