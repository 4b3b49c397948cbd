#include "motionembedding.h"

#include "intern/embedsupport.h"

#include <motion/forwardkinematics.h>

#include <cmath>

namespace kinema {

using namespace intern;

namespace intern {

std::string addEmbeddedNode(SpatialPoseTree& tree, int clip, int first, int dims, const std::string& suffix,
                            PoseTreeNodeId parent, std::vector<PoseTarget> targets, CursorTrack cursor,
                            PoseTreeNodeId* id)
{
    const std::string base = clipStem(tree.clips()[clip].path) + "-" + suffix;
    std::string name = base;
    for (int n = 2; tree.findNode(name); ++n)
        name = base + "-" + std::to_string(n);
    PoseTreeNodeId node = kNoPoseTreeNode;
    if (std::string error = tree.addNode(name, dims, parent, &node); !error.empty())
        return error;
    auto undo = [&](std::string error) {
        tree.removeNode(node);
        return error;
    };
    if (std::string error = tree.addTargets(node, std::move(targets)); !error.empty())
        return undo(error);
    if (std::string error = tree.setCursor(node, std::move(cursor)); !error.empty())
        return undo(error);
    if (std::string error = tree.setEmbedding(node, clip, first); !error.empty())
        return undo(error);
    // The root's horizontal path comes from the clip. Playing the main path is
    // exact either way (the cursor sits on the targets); it matters off the
    // path, on branches and between spatial keys, where blending the root
    // positions of nearby poses from different cycles would make the
    // character slide or jump back.
    if (std::string error = tree.setRootPathFromClip(node, true); !error.empty())
        return undo(error);
    if (id)
        *id = node;
    return {};
}

std::string checkClip(const SpatialPoseTree& tree, int clip)
{
    if (clip < 0 || clip >= static_cast<int>(tree.clips().size()) || !tree.clips()[clip].motion)
        return "no clip " + std::to_string(clip) + " in the tree (it has " + std::to_string(tree.clips().size()) + ")";
    const Motion& motion = *tree.clips()[clip].motion;
    if (motion.frameCount() == 0)
        return "clip '" + tree.clips()[clip].path + "' has no frames";
    // Playing keys frame f at f * frameTime of the tree: a tree that already
    // plays at another rate would resample the clip, which embedding does not do.
    if (!tree.nodeIds().empty() && std::abs(tree.frameTime() - motion.frameTime()) > 1e-12 * motion.frameTime())
        return "clip '" + tree.clips()[clip].path + "' runs at " + std::to_string(motion.frameTime()) +
               " s per frame, the tree at " + std::to_string(tree.frameTime());
    return {};
}

}  // namespace intern

std::string embedMotion(SpatialPoseTree& tree, int clip, const EmbeddingOptions& options, PoseTreeNodeId parent,
                        PoseTreeNodeId* id)
{
    if (std::string error = checkClip(tree, clip); !error.empty())
        return error;
    const Motion& motion = *tree.clips()[clip].motion;
    const int last = options.last < 0 ? motion.frameCount() - 1 : options.last;
    if (options.first < 0 || last >= motion.frameCount() || last < options.first)
        return "frames " + std::to_string(options.first) + ".." + std::to_string(last) + " are not a range of '" +
               tree.clips()[clip].path + "' (frames 0.." + std::to_string(motion.frameCount() - 1) + ")";
    const int first = options.first;
    const int count = last - first + 1;
    auto progress = [&](double fraction) { return !options.progress || options.progress(fraction); };

    Eigen::MatrixXd layout;
    std::string suffix;
    switch (options.layout) {
    case EmbeddingOptions::Layout::Pca2:
    case EmbeddingOptions::Layout::Pca3: {
        const int dims = options.layout == EmbeddingOptions::Layout::Pca2 ? 2 : 3;
        // The positional distance (eq. 1) is root-aligned and scale-free: the
        // layout shows the pose, and the root's horizontal path, which the
        // node takes from the clip, does not spread the cycles apart.
        layout = pcaProject(poseFeatureMatrix(motion, PoseMetric::Positional, first, count), dims);
        suffix = dims == 2 ? "pca2" : "pca3";
        break;
    }
    case EmbeddingOptions::Layout::JointPath: {
        if (options.joint < 0 || options.joint >= motion.jointCount())
            return "no joint " + std::to_string(options.joint) + " in the skeleton (it has " +
                   std::to_string(motion.jointCount()) + ")";
        const std::vector<Eigen::Vector3d> world = forwardKinematicsRange(motion, first, count);
        const size_t points = static_cast<size_t>(motion.skeleton().pointCount());
        layout.resize(3, count);
        for (int i = 0; i < count; ++i)
            layout.col(i) = world[static_cast<size_t>(i) * points + static_cast<size_t>(options.joint)];
        suffix = motion.skeleton().joint(options.joint).name;
        break;
    }
    }
    if (layout.cols() != count || !layout.allFinite())
        return "the layout of '" + tree.clips()[clip].path + "' is not finite";
    if (!progress(0.1))
        return "cancelled";

    std::vector<Pose> poses(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i)
        poses[static_cast<size_t>(i)] = motion.pose(first + i);
    const Placement placement = separateTargets(layout, poses);

    std::vector<PoseTarget> targets;
    targets.reserve(placement.targetFrames.size());
    for (int column : placement.targetFrames) {
        PoseTarget target;
        target.at = toVector3(placement.positions.col(column));
        target.pose = poses[static_cast<size_t>(column)];
        target.sourceClip = clip;
        target.sourceFrame = first + column;
        targets.push_back(std::move(target));
    }
    if (tree.nodeIds().empty())
        tree.setFrameTime(motion.frameTime());
    std::vector<double> times(static_cast<size_t>(count));
    std::vector<Eigen::Vector3d> keys(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        times[static_cast<size_t>(i)] = CursorTrack::frameTime(i, tree.frameTime());
        keys[static_cast<size_t>(i)] = toVector3(placement.positions.col(i));
    }
    PoseTreeNodeId node = kNoPoseTreeNode;
    if (std::string error = addEmbeddedNode(tree, clip, first, static_cast<int>(layout.rows()), suffix, parent,
                                            std::move(targets), CursorTrack(std::move(times), std::move(keys)), &node);
        !error.empty())
        return error;
    // The solve is the bulk of the work; doing it here, behind the caller's
    // progress, keeps the first play from stalling.
    if (std::string error = tree.solveAll([&](double f) { return progress(0.1 + 0.9 * f); }); !error.empty()) {
        tree.removeNode(node);
        return error;
    }
    if (id)
        *id = node;
    return {};
}

}  // namespace kinema
