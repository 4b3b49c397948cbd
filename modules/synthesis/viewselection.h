#pragma once

#include <synthesis/synthesisexport.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace kinema {

// The view a 3D control space is seen through, in control-space units:
// `center` is the point the image centre looks at, `right` and `up` the
// image axes (orthonormalised on use: `up` keeps only its part orthogonal to
// `right`), and `width` x `height` the extent of the image plane through
// `center`. The view direction (into the screen) is -normal().
struct ViewFrame {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::UnitX();
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    double width = 2.0, height = 2.0;
    // right x up: towards the viewer.
    Eigen::Vector3d normal() const { return right.cross(up).normalized(); }
};

struct ViewSelectionOptions {
    int clusters = 1;   // k-means clusters (capped at the distinct targets); 1 = one group
    uint64_t seed = 1;  // for the k-means start
    double fill = 0.8;  // fraction of the image's width and height the targets span
};

struct ViewSelection {
    Eigen::MatrixXd positions;  // 3 x n, the new control target positions
    std::vector<int> labels;    // per target, its cluster
    int clusters = 0;
};

// Control-space view selection, Spatial pose trees, §3.3: the targets are
// split by k-means; each cluster is turned about its centroid so that its
// two principal axes of largest variance lie in the image plane (along
// `right` and `up`, the signs chosen so the turn is the smaller one) and its
// axis of least variance along the view normal; then the whole set is
// centred on the view (its projected bounding box on `center`, its centroid
// at `center`'s depth) and scaled uniformly so the projection spans `fill`
// of the image. Turning keeps each cluster's shape and the common scale
// keeps the clusters' relative sizes, so the share of each cluster's spread
// the screen shows only grows.
//
// `positions` is 3 x n. Throws std::invalid_argument on other sizes,
// non-finite entries, a degenerate view (right and up parallel, width or
// height not positive) or a fill outside (0, 1].
KINEMA_SYNTHESIS_EXPORT ViewSelection selectViewLayout(const Eigen::MatrixXd& positions, const ViewFrame& view,
                                                       const ViewSelectionOptions& options = {});
// The positions only.
KINEMA_SYNTHESIS_EXPORT Eigen::MatrixXd selectView(const Eigen::MatrixXd& positions3xN, const ViewFrame& view,
                                                   int clusters = 1, uint64_t seed = 1);

}  // namespace kinema
