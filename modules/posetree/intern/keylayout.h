#pragma once

// Where spatial keyframes put their key poses on the plane.

#include "../motionembedding.h"

#include <Eigen/Core>

#include <span>

namespace kinema::intern {

// The key poses' places (2 x k) for `options.layout`, from their feature
// vectors (features x k, keys in capture order) and frames. Empty when a
// projection cannot place them.
Eigen::MatrixXd placeKeyPoses(const Eigen::MatrixXd& keyData, std::span<const int> keyFrames,
                              const SpatialKeyframeOptions& options);

// The spiral layout (SpatialKeyframeOptions::Layout::Spiral): each key the
// feature distance from its predecessor further along an Archimedean
// spiral, offset across it by its first principal coordinate, turns a band
// plus the key set's diameter apart.
Eigen::MatrixXd spiralLayout(const Eigen::MatrixXd& keyData);

}  // namespace kinema::intern
