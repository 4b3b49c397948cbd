#pragma once

#include "spatialposetree.h"

#include <analysis/keyposeextractor.h>
#include <analysis/reconstruction.h>
#include <posetree/posetreeexport.h>
#include <synthesis/projection.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kinema {

// Motion embedding (Spatial pose trees, §4.1): a clip, or frames first..last of
// it, becomes a node whose targets are its frames, placed by PCA of the poses
// (2D or 3D) or along a joint's world path, with a cursor track that passes
// each frame's target at that frame's time, so playing the node reproduces
// the clip.
struct EmbeddingOptions {
    enum class Layout : unsigned char { Pca2, Pca3, JointPath };
    Layout layout = Layout::Pca2;
    int joint = -1;  // JointPath: the joint whose path the targets follow
    int first = 0;   // frames, 0-based, inclusive
    int last = -1;   // -1: the clip's last frame
    std::function<bool(double)> progress;
};
KINEMA_POSETREE_EXPORT std::string embedMotion(SpatialPoseTree& tree, int clip, const EmbeddingOptions& options,
                                               PoseTreeNodeId parent, PoseTreeNodeId* id = nullptr);

// Spatial keyframes with mocap (§III): key poses chosen by the analysis
// module, placed on a plane, every other frame mapped into the plane between
// its keys; the cursor follows the mapped frames with the capture's timing
// (the timing curve of the node's cursor track, editable apart from the
// path). The keys are the node's targets: a user drags them in the plane
// like any spatial keyframe (with LAMP moving the others, §III.B).
//
// Where the keys go. The node blends its targets by eq. 1 of the pose trees
// paper, an |r| kernel over all of them. On a line that is the piecewise
// linear blend of the two keys around the cursor, so keys on a line by time
// rebuild the capture as slerp does. In the plane every key sways every
// point, and a projection of the key poses (the paper's layouts) puts keys
// of like poses from other cycles, phases or headings beside and across the
// path between two time neighbours: they pull the blend off the capture
// wherever the path runs past them, and no place in the plane gives the
// frame back (on the shipped clips up to 5x slerp's mean error, single
// points off by 15-27% of the height, however the in-betweens are placed).
//
// Spiral (the default) keeps what makes the line work, neighbours in time
// next to each other and a path that never runs over itself, and still
// uses the plane: the keys in capture order along an Archimedean spiral,
// each the pose distance (eq. 1 or 2 features) from its predecessor further
// along it, so a stretch of fast change takes room and a pause little;
// across the spiral, each key is offset by its first principal coordinate
// (the clip's main way of varying its pose), so like poses sit on the same
// side of their turn. Turns lie that band plus the key set's diameter
// apart, so keys of one turn stay farther from the next turn's than any two
// poses are apart, and a later cycle never crosses an earlier one. It
// rebuilds the capture about as slerp does (on the shipped clips 0.6-0.95x
// its mean error, 0.9-1.05x its worst point).
// Projection: the `projection` of the key poses as it is (§III.B).
// TimeLine: the keys on a line by frame number (the paper's first
// experiment, §IV, a time slider).
//
// Where the in-between frames go. A 2D RBF over the key poses rebuilds a
// frame well only where the blend at its point resembles the frame. Segment
// puts each frame on the straight segment between its neighbouring keys at
// the fraction of the time elapsed (in 1D that is exactly the piecewise
// linear blend, close to slerp). LAMP puts each frame near whichever keys it
// resembles in feature space, wherever they are. Fitted (the default)
// places each frame where the node's blend rebuilds it best (world point
// distance, the root's horizontal path from the capture as the node plays
// it): the best of the segment's samples, its time fraction, LAMP's point
// and the previous frame's place, refined by a compass search in the plane;
// so it is never worse, frame by frame, than Segment or Lamp. The path stays
// ordered by the capture.
struct SpatialKeyframeOptions {
    enum class Layout : unsigned char { Spiral, Projection, TimeLine };
    enum class InBetween : unsigned char { Fitted, Segment, Lamp };
    KeyPoseMethod keys = KeyPoseMethod::Simplify;
    double ratio = 0.1;
    Layout layout = Layout::Spiral;
    ProjectionMethod projection = ProjectionMethod::Force;  // Layout::Projection's
    PoseMetric metric = PoseMetric::Positional;
    InBetween inBetween = InBetween::Fitted;
    std::function<bool(double)> progress;
};
KINEMA_POSETREE_EXPORT std::string_view
keyLayoutName(SpatialKeyframeOptions::Layout layout);  // "spiral", "projection", "line"
KINEMA_POSETREE_EXPORT std::string_view
inBetweenName(SpatialKeyframeOptions::InBetween mode);  // "fitted", "segment", "lamp"
KINEMA_POSETREE_EXPORT std::string buildSpatialKeyframes(SpatialPoseTree& tree, int clip,
                                                         const SpatialKeyframeOptions& options, PoseTreeNodeId parent,
                                                         PoseTreeNodeId* id = nullptr);

// Motion editing (§4.2): frame `frame` of the node's motion takes `pose`, and
// frames from..to blend into it, on a new branch beside the original path.
// Interpolate: the edited pose becomes a new target at `at`, and the branch's
// path is an interpolating spline from the start pose's target through `at`
// to the end pose's target, with the frame count kept. Displace: a spline
// through the pose differences at the edited frames, sampled per frame, gives
// the branch's poses (new targets along the branch path).
// A pose from another clip brings its rotations and root height; the root's
// horizontal position stays the clip's own.
struct MotionEdit {
    PoseTreeBranch::Mode mode = PoseTreeBranch::Mode::Interpolate;
    int from = 0, to = 0, frame = 0;
    Pose pose;
    std::optional<Eigen::Vector3d> at;  // unset: suggestLocation's answer
    std::string branch;
};
//
// The branch's path equals the main path key for key outside from..to, and
// its targets act over from..to only (PoseTreeBranch), so those frames play
// bit for bit as before on any node; the main path plays as before too. The
// start and end poses become targets of the branch where the node has none
// there (in-betweens of spatial keyframes), so the branch leaves and rejoins
// the main path without a jump. Inside, the path is the main path displaced by a
// spline through zero at from and to (flat there) and `at` at the edited
// frame. That spline interpolates the start target, `at` and the end target
// while keeping the path's own detail (a bare spline through the three
// would smooth away every step of a walk between them). A range that starts
// or ends at the edited frame starts or ends with the edit.
//
// A `branch` the node has already is edited further: the edit starts from
// what that branch plays (its path, its poses) instead of the main path, and
// the branch, its targets kept, covers both ranges afterwards; its path
// outside from..to stays key for key. Refused for a blend (no targets of its
// own) and for a branch a blend draws on.
KINEMA_POSETREE_EXPORT std::string editMotion(SpatialPoseTree& tree, PoseTreeNodeId node, const MotionEdit& edit);

// Blending branches: a new branch `name` whose path is (1 - weight) a + weight b
// frame by frame (an empty name stands for the main path), with no targets of
// its own; it plays against both branches' targets (its sources), each over
// its own frames, and outside them it is the main path.
KINEMA_POSETREE_EXPORT std::string blendBranches(SpatialPoseTree& tree, PoseTreeNodeId node, std::string_view a,
                                                 std::string_view b, double weight, const std::string& name);

// Pose location suggestion (§3.1): particle swarm from the node's targets for
// the control position whose pose is nearest `pose` under the joint-position
// distance of Kovar et al. relative to the root.
struct LocationSuggestion {
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double error = 0.0;  // that distance, in percent of the skeleton height
};
// Rebuild error of a played motion against frames first.. of the original:
// Reconstruction's measure (world distance per joint and end site, mean over
// every point of every frame and the worst one, percent of the height).
KINEMA_POSETREE_EXPORT ReconstructionError compareMotions(const Motion& original, int first, const Motion& rebuilt);

KINEMA_POSETREE_EXPORT LocationSuggestion suggestLocation(const SpatialPoseTree& tree, PoseTreeNodeId node,
                                                          const Pose& pose, double time = 0.0, uint64_t seed = 1);

}  // namespace kinema
