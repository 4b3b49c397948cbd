#pragma once

// Pieces the embedding, the spatial keyframes and the edits share.

#include "../spatialposetree.h"

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace kinema::intern {

// Two targets closer than this fraction of the layout's extent count as
// coincident. The RBF solve stays accurate to ~1e-12 at the targets when the
// closest pair is that far apart (its |r| system is then conditioned like a
// grid of the same spacing); much closer pairs with different poses ask the
// weights to grow as the pose difference over the gap.
inline constexpr double kSeparation = 1e-3;

// A layout turned into targets: frames with equal poses at one place share a
// target, frames that would coincide with another's target are nudged off it.
struct Placement {
    Eigen::MatrixXd positions;      // dims x frames, as the cursor passes them
    std::vector<int> targetFrames;  // the frame (column) each target takes its pose from
};
// `positions` dims x n (dims 2 or 3); `poses` the n poses, in order.
Placement separateTargets(const Eigen::MatrixXd& positions, std::span<const Pose> poses);

// The largest extent of a set of columns along any axis (1 when all coincide).
double layoutExtent(const Eigen::MatrixXd& positions);

Eigen::Vector3d toVector3(const Eigen::Ref<const Eigen::VectorXd>& v);

// Root-relative world positions of a pose (joints then end sites): the
// Kovar-style comparison space the suggestion and the edits use.
std::vector<Eigen::Vector3d> rootRelativePositions(const Skeleton& skeleton, const Pose& pose);
// Mean distance of corresponding points, in percent of the skeleton height
// (skeleton units when the height is zero).
double meanPointDistance(const Skeleton& skeleton, std::span<const Eigen::Vector3d> a,
                         std::span<const Eigen::Vector3d> b);

// The file name of a clip without folders and extension, for node names.
std::string clipStem(const std::string& path);

// The clip's up axis, from its ground estimate.
int upAxis(const Motion& motion);

// Copies the horizontal part (every axis but `up`) of the root translation of
// `from` into `to` (translation slot of joint 0; nothing when it has none).
void keepHorizontalRoot(const Skeleton& skeleton, int up, const Pose& from, Pose& to);

// Defined in motionembedding.cpp, used by the spatial keyframes too:
// adds a node for `clip` under `parent`, named after the clip and a suffix
// (numbered when the name is taken), with the given targets and cursor.
std::string addEmbeddedNode(SpatialPoseTree& tree, int clip, int first, int dims, const std::string& suffix,
                            PoseTreeNodeId parent, std::vector<PoseTarget> targets, CursorTrack cursor,
                            PoseTreeNodeId* id);
// An error when `clip` is not in the tree, has no frames or plays at
// another rate than the tree's nodes; empty when it can be embedded.
std::string checkClip(const SpatialPoseTree& tree, int clip);

}  // namespace kinema::intern
