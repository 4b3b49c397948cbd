#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace kinema {

// One frame's channels in the same layout a Motion stores: a local rotation per
// joint and a translation per translated joint (see Joint::translationSlot).
struct Pose {
    std::vector<Eigen::Quaterniond> rotations;
    std::vector<Eigen::Vector3d> translations;
};

}  // namespace kinema
