// Motion editing by branches (Spatial pose trees, §4.2) and pose location
// suggestion (§3.1).

#include "../motionembedding.h"

#include "embedsupport.h"

#include <motion/spline.h>
#include <synthesis/particleswarm.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kinema {

using namespace intern;

namespace {

// The frames a node plays along its main path: play time startTime + i * frameTime.
struct NodeFrames {
    double start = 0.0;
    double step = 1.0 / 30.0;
    int count = 0;
    double time(int i) const { return start + CursorTrack::frameTime(i, step); }
};

NodeFrames nodeFrames(const SpatialPoseTree& tree, const PoseTreeNode& node)
{
    NodeFrames frames;
    frames.step = tree.frameTime();
    if (node.cursor.empty() || !(frames.step > 0.0))
        return frames;
    frames.start = node.cursor.startTime();
    const double span = node.cursor.endTime() - frames.start;
    frames.count = std::isfinite(span) && span >= 0.0 ? static_cast<int>(std::floor(span / frames.step + 1e-6)) + 1 : 0;
    return frames;
}

Eigen::Vector3d rotationLog(const Eigen::Quaterniond& q)
{
    const Eigen::Quaterniond h = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
    const double s = h.vec().norm();
    if (s < 1e-300)
        return 2.0 * h.vec();
    return 2.0 * std::atan2(s, h.w()) / s * h.vec();
}

Eigen::Quaterniond rotationExp(const Eigen::Vector3d& v)
{
    const double angle = v.norm();
    if (angle < 1e-300)
        return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

// The displacement from `base` to `edited` as one vector: per joint the log
// of the local rotation change, then the translation changes.
Eigen::VectorXd poseDifference(const Pose& base, const Pose& edited)
{
    Eigen::VectorXd d(3 * static_cast<Eigen::Index>(base.rotations.size() + base.translations.size()));
    Eigen::Index k = 0;
    for (size_t j = 0; j < base.rotations.size(); ++j, k += 3)
        d.segment<3>(k) = rotationLog(base.rotations[j].conjugate() * edited.rotations[j]);
    for (size_t j = 0; j < base.translations.size(); ++j, k += 3)
        d.segment<3>(k) = edited.translations[j] - base.translations[j];
    return d;
}

Pose displaced(const Pose& base, const Eigen::VectorXd& d)
{
    Pose out = base;
    Eigen::Index k = 0;
    for (size_t j = 0; j < out.rotations.size(); ++j, k += 3)
        out.rotations[j] = (base.rotations[j] * rotationExp(d.segment<3>(k))).normalized();
    for (size_t j = 0; j < out.translations.size(); ++j, k += 3)
        out.translations[j] += d.segment<3>(k);
    return out;
}

// Knots from..frame..to with zero at both ends and `peak` at the edited
// frame, flat where it meets the unedited motion (C1 joins); an end that is
// the edited frame itself carries the peak instead.
template <typename Value>
CubicSpline<Value> bump(const NodeFrames& frames, int from, int frame, int to, const Value& peak)
{
    std::vector<double> knots;
    std::vector<Value> values;
    const Value zero = peak * 0.0;
    if (from < frame) {
        knots.push_back(frames.time(from));
        values.push_back(zero);
    }
    knots.push_back(frames.time(frame));
    values.push_back(peak);
    if (to > frame) {
        knots.push_back(frames.time(to));
        values.push_back(zero);
    }
    return CubicSpline<Value>(std::move(knots), std::move(values),
                              from < frame ? SplineEnd<Value>::clamped(zero) : SplineEnd<Value>::natural(),
                              to > frame ? SplineEnd<Value>::clamped(zero) : SplineEnd<Value>::natural());
}

std::string checkPose(const Skeleton& skeleton, const Pose& pose, const char* what)
{
    if (static_cast<int>(pose.rotations.size()) != skeleton.jointCount() ||
        static_cast<int>(pose.translations.size()) != skeleton.translatedJointCount())
        return std::string(what) + " has " + std::to_string(pose.rotations.size()) + " rotations and " +
               std::to_string(pose.translations.size()) + " translations; the tree's skeleton has " +
               std::to_string(skeleton.jointCount()) + " and " + std::to_string(skeleton.translatedJointCount());
    for (const auto& q : pose.rotations)
        if (!q.coeffs().allFinite() || q.norm() < 1e-9)
            return std::string(what) + " has a rotation that is not finite or not a rotation";
    for (const auto& t : pose.translations)
        if (!t.allFinite())
            return std::string(what) + " has a translation that is not finite";
    return {};
}

}  // namespace

LocationSuggestion suggestLocation(const SpatialPoseTree& tree, PoseTreeNodeId id, const Pose& pose, double time,
                                   uint64_t seed)
{
    LocationSuggestion result;
    const PoseTreeNode* node = tree.node(id);
    if (!node || node->targets.empty())
        return result;
    const Skeleton& skeleton = tree.skeleton();
    const std::vector<Eigen::Vector3d> wanted = rootRelativePositions(skeleton, pose);
    const int dims = node->dims == 2 ? 2 : 3;
    auto errorOf = [&](const Pose& p) {
        const double e = meanPointDistance(skeleton, rootRelativePositions(skeleton, p), wanted);
        return std::isfinite(e) ? e : std::numeric_limits<double>::max();
    };
    auto errorAt = [&](const Eigen::Vector3d& at) { return errorOf(tree.poseAt(id, at, time)); };
    // The paper starts a particle at every target. Each iteration blends every
    // target for every particle, so that holds while particles x targets
    // stays within kBlendBudget (200 targets, as the paper's figures); a node
    // that embeds a clip has thousands, and the swarm starts from the
    // targets whose own poses come nearest instead. The best target is among
    // the starts either way.
    constexpr size_t kMinStarts = 24, kBlendBudget = 200 * 200;
    std::vector<std::pair<double, int>> ranked;
    for (size_t t = 0; t < node->targets.size(); ++t) {
        const PoseTarget& target = node->targets[t];
        ranked.emplace_back(target.pose && node->mask.empty() ? errorOf(*target.pose) : errorAt(target.at),
                            static_cast<int>(t));
    }
    const size_t starts = std::min(ranked.size(), std::max(kMinStarts, kBlendBudget / ranked.size()));
    std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(starts), ranked.end());
    Eigen::MatrixXd startPositions(dims, static_cast<Eigen::Index>(starts));
    for (size_t s = 0; s < starts; ++s)
        startPositions.col(static_cast<Eigen::Index>(s)) =
            node->targets[static_cast<size_t>(ranked[s].second)].at.head(dims);
    // A whole iteration's particles in one batch, blended in single precision:
    // the swarm only compares errors, and its answer is measured again in
    // double below.
    auto errorsAt = [&](const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out) {
        Eigen::Matrix3Xd cursors = Eigen::Matrix3Xd::Zero(3, points.cols());
        cursors.topRows(dims) = points;
        const std::vector<Pose> poses = tree.posesAtApproximately(id, cursors, time);
        for (Eigen::Index c = 0; c < points.cols(); ++c)
            out[c] = errorOf(poses[static_cast<size_t>(c)]);
    };
    ParticleSwarmOptions options;
    options.seed = seed;
    const ParticleSwarmResult swarm = particleSwarmBatch(startPositions, errorsAt, options);
    result.at = toVector3(swarm.best);
    result.error = errorAt(result.at);
    // Single precision may rank a place a hair past the best target; the
    // suggestion is never worse than that target.
    if (!(result.error <= ranked.front().first)) {
        result.at = node->targets[static_cast<size_t>(ranked.front().second)].at;
        result.error = errorAt(result.at);
    }
    if (dims == 2)
        result.at.z() = 0.0;
    return result;
}

std::string editMotion(SpatialPoseTree& tree, PoseTreeNodeId id, const MotionEdit& edit)
{
    const PoseTreeNode* node = tree.node(id);
    if (!node)
        return "no node " + std::to_string(id) + " in the tree";
    const NodeFrames frames = nodeFrames(tree, *node);
    if (frames.count < 2)
        return "node '" + node->name + "' has no motion to edit (its cursor track is empty)";
    const int last = frames.count - 1;
    if (edit.from < 0 || edit.to > last || edit.from >= edit.to)
        return "frames " + std::to_string(edit.from) + ".." + std::to_string(edit.to) + " are not a range of node '" +
               node->name + "' (frames 0.." + std::to_string(last) + ")";
    if (edit.frame < edit.from || edit.frame > edit.to)
        return "the edited frame " + std::to_string(edit.frame) + " lies outside " + std::to_string(edit.from) + ".." +
               std::to_string(edit.to);
    if (edit.branch.empty())
        return "a branch needs a name";
    // A branch of that name already there is edited further: the edit starts
    // from what it plays, not from the main path.
    const PoseTreeBranch* base = nullptr;
    for (const PoseTreeBranch& b : node->branches)
        if (b.name == edit.branch)
            base = &b;
    if (base && !base->sources.empty())
        return "branch '" + edit.branch + "' of node '" + node->name +
               "' is a blend of other branches, with no targets of its own to edit";
    if (base)
        for (const PoseTreeBranch& b : node->branches)
            if (std::find(b.sources.begin(), b.sources.end(), edit.branch) != b.sources.end())
                return "branch '" + b.name + "' blends the targets of '" + edit.branch + "'; delete it first";
    const std::string_view played = base ? std::string_view(edit.branch) : std::string_view();
    const Skeleton& skeleton = tree.skeleton();
    if (std::string error = checkPose(skeleton, edit.pose, "the edited pose"); !error.empty())
        return error;
    const int dims = node->dims == 2 ? 2 : 3;
    if (edit.at && !edit.at->head(dims).allFinite())
        return "the edited pose's control position is not finite";

    // The pose the node gives at the edited frame, and the edit keeping its
    // horizontal root: a pose from another clip must not make the character jump.
    const Pose original = tree.evaluate(id, frames.time(edit.frame), played);
    Pose edited = edit.pose;
    const int up =
        node->clip >= 0 && node->clip < static_cast<int>(tree.clips().size()) && tree.clips()[node->clip].motion
            ? upAxis(*tree.clips()[node->clip].motion)
            : 1;
    keepHorizontalRoot(skeleton, up, original, edited);

    std::vector<Eigen::Vector3d> path(static_cast<size_t>(frames.count));
    for (int i = 0; i < frames.count; ++i)
        path[static_cast<size_t>(i)] = (base ? base->track : node->cursor).at(frames.time(i));

    Eigen::Vector3d at = edit.at ? *edit.at : suggestLocation(tree, id, edited, frames.time(edit.frame)).at;
    if (dims == 2)
        at.z() = 0.0;

    // Candidates for new targets: the start and end poses where the branch
    // leaves and rejoins the main path, then the edited pose (interpolation)
    // or every displaced pose inside the range (displacement). The branch's
    // targets act only over from..to: pinning its ends to the main path's
    // poses there joins it to the main path without a jump, where those are
    // blends (spatial keyframes); an embedded clip has targets there already.
    const Vector3Spline offset =
        bump<Eigen::Vector3d>(frames, edit.from, edit.frame, edit.to, at - path[static_cast<size_t>(edit.frame)]);
    std::vector<int> candidateFrames;
    std::vector<Pose> candidatePoses;
    std::vector<Eigen::Vector3d> candidatePositions;
    for (int end : {edit.from, edit.to})
        if (end != edit.frame) {
            candidateFrames.push_back(end);
            candidatePoses.push_back(tree.evaluate(id, frames.time(end), played));
            candidatePositions.push_back(path[static_cast<size_t>(end)]);
        }
    const size_t pins = candidateFrames.size();
    if (edit.mode == PoseTreeBranch::Mode::Interpolate) {
        candidateFrames.push_back(edit.frame);
        candidatePoses.push_back(edited);
        candidatePositions.push_back(at);
    } else {
        const VectorSpline difference =
            bump<Eigen::VectorXd>(frames, edit.from, edit.frame, edit.to, poseDifference(original, edited));
        for (int i = edit.from; i <= edit.to; ++i) {
            if ((i == edit.from && edit.from < edit.frame) || (i == edit.to && edit.to > edit.frame))
                continue;  // the pinned ends
            const double t = frames.time(i);
            candidateFrames.push_back(i);
            candidatePoses.push_back(i == edit.frame ? edited
                                                     : displaced(tree.evaluate(id, t, played), difference.value(t)));
            candidatePositions.push_back(
                i == edit.frame ? at : Eigen::Vector3d(path[static_cast<size_t>(i)] + offset.value(t)));
        }
    }
    // Step the candidates off the existing targets (and each other); a
    // candidate equal to the pose of an own target it would sit on shares
    // it (or one of the edited branch's). Another branch's target is never
    // shared (the new branch does not play against it): its empty pose
    // equals no candidate's.
    const size_t existing = node->targets.size();
    std::vector<Pose> poses;
    Eigen::MatrixXd positions(dims, static_cast<Eigen::Index>(existing + candidateFrames.size()));
    for (size_t t = 0; t < existing; ++t) {
        const PoseTarget& target = node->targets[t];
        const bool shared = target.branch.empty() || (base && target.branch == edit.branch);
        poses.push_back(shared ? target.pose.value_or(Pose{}) : Pose{});
        positions.col(static_cast<Eigen::Index>(t)) = target.at.head(dims);
    }
    for (size_t c = 0; c < candidateFrames.size(); ++c) {
        poses.push_back(candidatePoses[c]);
        positions.col(static_cast<Eigen::Index>(existing + c)) = candidatePositions[c].head(dims);
    }
    const Placement placement = separateTargets(positions, poses);
    std::vector<PoseTarget> newTargets;
    for (int column : placement.targetFrames) {
        if (column < static_cast<int>(existing))
            continue;
        const size_t c = static_cast<size_t>(column) - existing;
        PoseTarget target;
        target.at = toVector3(placement.positions.col(column));
        target.pose = candidatePoses[c];
        target.branch = edit.branch;
        newTargets.push_back(std::move(target));
    }
    for (size_t c = 0; c < candidateFrames.size(); ++c)
        candidatePositions[c] = toVector3(placement.positions.col(static_cast<Eigen::Index>(existing + c)));

    // The branch's path: the main path (or the edited branch's) outside
    // from..to key for key (so those frames play bit for bit as before),
    // displaced through `at` inside.
    PoseTreeBranch branch;
    branch.name = edit.branch;
    branch.mode = base ? base->mode : edit.mode;
    branch.firstFrame = node->firstFrame + edit.from;
    branch.lastFrame = node->firstFrame + edit.to;
    if (base) {
        branch.firstFrame = std::min(branch.firstFrame, base->firstFrame);
        branch.lastFrame = std::max(branch.lastFrame, base->lastFrame);
    }
    std::vector<double> times(static_cast<size_t>(frames.count));
    std::vector<Eigen::Vector3d> keys = path;
    for (int i = 0; i < frames.count; ++i) {
        times[static_cast<size_t>(i)] = frames.time(i);
        if (i > edit.from && i < edit.to)
            keys[static_cast<size_t>(i)] = path[static_cast<size_t>(i)] + offset.value(frames.time(i));
    }
    for (size_t c = pins; c < candidateFrames.size(); ++c)  // the ends stay on the main path
        keys[static_cast<size_t>(candidateFrames[c])] = candidatePositions[c];
    branch.track = CursorTrack(std::move(times), std::move(keys));
    if (!base)
        return tree.addBranch(id, std::move(branch), std::move(newTargets));
    // The edited branch gives way to the new one, which keeps its targets;
    // a refusal puts the node back as it was (a refused edit changes nothing).
    std::vector<PoseTarget> targets;
    for (const PoseTarget& target : node->targets)
        if (target.branch == edit.branch)
            targets.push_back(target);
    targets.insert(targets.end(), std::make_move_iterator(newTargets.begin()),
                   std::make_move_iterator(newTargets.end()));
    const PoseTreeSnapshot before = tree.snapshot({id});
    std::string error = tree.removeBranch(id, edit.branch);
    if (error.empty())
        error = tree.addBranch(id, std::move(branch), std::move(targets));
    if (!error.empty())
        tree.restore(before);
    return error;
}

std::string blendBranches(SpatialPoseTree& tree, PoseTreeNodeId id, std::string_view a, std::string_view b,
                          double weight, const std::string& name)
{
    const PoseTreeNode* node = tree.node(id);
    if (!node)
        return "no node " + std::to_string(id) + " in the tree";
    if (!std::isfinite(weight))
        return "the blend weight is not finite";
    if (name.empty())
        return "a branch needs a name";
    auto find = [&](std::string_view branch) -> const PoseTreeBranch* {
        for (const PoseTreeBranch& candidate : node->branches)
            if (candidate.name == branch)
                return &candidate;
        return nullptr;
    };
    // The main path takes part under the empty name.
    const PoseTreeBranch* first = a.empty() ? nullptr : find(a);
    const PoseTreeBranch* second = b.empty() ? nullptr : find(b);
    if ((!a.empty() && !first) || (!b.empty() && !second))
        return "node '" + node->name + "' has no branch '" + std::string(!a.empty() && !first ? a : b) + "'";
    const CursorTrack& ta = first ? first->track : node->cursor;
    const CursorTrack& tb = second ? second->track : node->cursor;
    const NodeFrames frames = nodeFrames(tree, *node);
    PoseTreeBranch blend;
    blend.name = name;
    blend.mode = PoseTreeBranch::Mode::Interpolate;
    blend.firstFrame =
        std::min(first ? first->firstFrame : node->firstFrame, second ? second->firstFrame : node->firstFrame);
    blend.lastFrame = std::max(first ? first->lastFrame : node->firstFrame + frames.count - 1,
                               second ? second->lastFrame : node->firstFrame + frames.count - 1);
    std::vector<double> times;
    std::vector<Eigen::Vector3d> keys;
    for (int i = 0; i < frames.count; ++i) {
        const double t = frames.time(i);
        const Eigen::Vector3d pa = ta.at(t), pb = tb.at(t);
        times.push_back(t);
        // Where both agree (outside the edits) the key is theirs bit for bit.
        keys.push_back(pa == pb ? pa : Eigen::Vector3d((1.0 - weight) * pa + weight * pb));
    }
    blend.track = CursorTrack(std::move(times), std::move(keys));
    // The blend plays against what both play against, each over its own
    // frames (the main path contributes the own targets only).
    for (const PoseTreeBranch* source : {first, second})
        if (source) {
            if (source->sources.empty())
                blend.sources.push_back(source->name);
            else
                blend.sources.insert(blend.sources.end(), source->sources.begin(), source->sources.end());
        }
    std::sort(blend.sources.begin(), blend.sources.end());
    blend.sources.erase(std::unique(blend.sources.begin(), blend.sources.end()), blend.sources.end());
    return tree.addBranch(id, std::move(blend), {});
}

}  // namespace kinema
