#pragma once

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string_view>

namespace kinema {

// Axis letters in the order they are listed in a BVH CHANNELS line. "ZYX" means
// the channels read Zrotation Yrotation Xrotation and R = Rz * Ry * Rx, the
// convention every BVH exporter we know of uses (intrinsic, column vectors).
enum class RotationOrder : unsigned char { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

inline constexpr std::array<RotationOrder, 6> kAllRotationOrders = {
    RotationOrder::XYZ, RotationOrder::XZY, RotationOrder::YXZ,
    RotationOrder::YZX, RotationOrder::ZXY, RotationOrder::ZYX};

// Axis index (0 = X, 1 = Y, 2 = Z) of the first, second and third rotation.
KINEMA_MOTION_EXPORT std::array<int, 3> rotationAxes(RotationOrder order);
KINEMA_MOTION_EXPORT std::string_view rotationOrderName(RotationOrder order);
KINEMA_MOTION_EXPORT std::optional<RotationOrder> rotationOrderFromName(std::string_view name);
KINEMA_MOTION_EXPORT std::optional<RotationOrder> rotationOrderFromAxes(int first, int second, int third);

// Angles in degrees, indexed by axis (x, y, z), not by position in the order.
KINEMA_MOTION_EXPORT Eigen::Quaterniond quaternionFromEuler(const Eigen::Vector3d& degreesXYZ, RotationOrder order);

// Inverse of quaternionFromEuler. When `near` is given, the solution (of the two
// Euler triples per rotation, each modulo 360 degrees) closest to it is returned,
// so curves written back to a file stay continuous from frame to frame.
KINEMA_MOTION_EXPORT Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q, RotationOrder order,
                                                         const Eigen::Vector3d* near = nullptr);

// --- quaternion helpers used by interpolation, blending and distances ---

// q or -q, whichever lies in the same hemisphere as `reference`.
KINEMA_MOTION_EXPORT Eigen::Quaterniond alignedTo(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference);
// Shortest-path spherical interpolation; t outside [0, 1] extrapolates.
KINEMA_MOTION_EXPORT Eigen::Quaterniond slerpShortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                                      double t);
// Log map of a unit quaternion: rotation vector (axis * angle) in radians.
KINEMA_MOTION_EXPORT Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q);
KINEMA_MOTION_EXPORT Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& rotationVector);
// Rotation angle in radians of the relative rotation between two unit quaternions.
KINEMA_MOTION_EXPORT double angularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace kinema
