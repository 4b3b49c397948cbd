#pragma once

#include "motion.h"

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <span>
#include <vector>

namespace kinema {

// World positions of joints then end sites (Skeleton::pointCount() points).
// `globalRotations`, when not empty, receives each joint's world rotation.
// Spans shorter than the skeleton needs leave the output untouched.
KINEMA_MOTION_EXPORT void forwardKinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> rotations,
                                            std::span<const Eigen::Vector3d> translations,
                                            std::span<Eigen::Vector3d> positions,
                                            std::span<Eigen::Quaterniond> globalRotations = {});

KINEMA_MOTION_EXPORT std::vector<Eigen::Vector3d> forwardKinematics(const Motion& motion, int frame);
KINEMA_MOTION_EXPORT std::vector<Eigen::Vector3d> forwardKinematics(const Skeleton& skeleton, const Pose& pose);

// Positions of every frame, frameCount x pointCount, frame-major. Splits the
// frames over the hardware threads; each frame is independent.
KINEMA_MOTION_EXPORT std::vector<Eigen::Vector3d> forwardKinematicsAll(const Motion& motion);
// Same for frames [first, first + count) only.
KINEMA_MOTION_EXPORT std::vector<Eigen::Vector3d> forwardKinematicsRange(const Motion& motion, int first, int count);
// Same into a caller's buffer of at least count x pointCount entries (left
// untouched when shorter), for callers that run FK repeatedly and keep the
// buffer: a fresh 45 MB result costs more in page faults than in arithmetic.
KINEMA_MOTION_EXPORT void forwardKinematicsRange(const Motion& motion, int first, int count,
                                                 std::span<Eigen::Vector3d> positions);

// Ground frame of a clip: the world up axis and the floor height along it,
// estimated from the animated poses (some rigs, like the iClone one, are upright
// only once the frame rotations apply).
struct Ground {
    int upAxis = 1;           // 0 = X, 1 = Y, 2 = Z
    double upSign = 1.0;      // +1 when up is the positive axis
    double floorHeight = 0.0; // along up * upSign
    double height(const Eigen::Vector3d& p) const { return upSign * p[upAxis] - floorHeight; }
};
KINEMA_MOTION_EXPORT Ground estimateGround(const Motion& motion);
// With the clip's forwardKinematicsAll() already at hand; positions that do
// not cover every frame give the default ground (Y up, floor 0).
KINEMA_MOTION_EXPORT Ground estimateGround(const Motion& motion, std::span<const Eigen::Vector3d> allPositions);

}  // namespace kinema
