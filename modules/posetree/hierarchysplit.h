#pragma once

#include "spatialposetree.h"

#include <motion/forwardkinematics.h>
#include <posetree/posetreeexport.h>

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kinema {

// Automatic hierarchy construction (Spatial pose trees, §3.2): a node's poses
// are partitioned by k-means into k new child nodes of similar poses.
//
// What moves: the node's explicit targets that belong to no branch. Targets
// fed by children and the targets of branches stay (a branch's targets go
// with its path). Each moved target lands in exactly one child, at the same
// control position, with its pose and provenance; children get the node's
// dimensions and mask, in cluster order (clusters ordered by their first
// target's index, so the result does not depend on how k-means numbers them).
//
// Where the parent places its children: each child feeds one new parent
// target at the centroid of the child's target positions, and the child's
// cursor sits still at that centroid, so the parent there gives the child's
// "middle" pose and the layout of the parent keeps its shape. The parent's
// own cursor track is left as it was.
//
// Clustering distance: the joint-position distance of Kovar et al., the
// Spatial keyframes with mocap's eq. 1 (PoseDistance, hierarchy weights) on
// positions relative to the root: pelvis on the floor origin, heading
// removed (PoseSpace rootAligned), divided by the skeleton height.
struct HierarchySplitOptions {
    uint64_t seed = 1;  // k-means++ start
    // Unset: estimateGround of the tree's first clip, or Y up without clips.
    std::optional<Ground> ground;
};

// Empty string on success, else the reason (nothing changed then). `children`
// receives the new nodes' ids in order.
KINEMA_POSETREE_EXPORT std::string splitNode(SpatialPoseTree& tree, PoseTreeNodeId node, int k,
                                             const HierarchySplitOptions& options = {},
                                             std::vector<PoseTreeNodeId>* children = nullptr);

// The clustering features of one pose: weighted root-relative joint and end
// site positions stacked, so the squared Euclidean distance of two feature
// vectors is the distance above.
KINEMA_POSETREE_EXPORT Eigen::VectorXd poseClusterFeatures(const Skeleton& skeleton, const Pose& pose,
                                                           const Ground& ground);

}  // namespace kinema
