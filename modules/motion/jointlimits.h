#pragma once

#include "motion.h"

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace kinema {

// Range of one Euler angle, in degrees, on the circle: from min up to max.
// Both ends lie in [-180, 180]; a range with min > max wraps through +-180
// (it holds [min, 180] and [-180, max]), so an axis the capture holds around
// 180 degrees keeps one contiguous range. max - min >= 360 is every angle.
struct KINEMA_MOTION_EXPORT AngleRange {
    double min = -180.0;
    double max = 180.0;
    bool wraps() const { return min > max; }
    // Degrees the range spans, in [0, 360].
    double width() const;
    // Whether `degrees` (any multiple of 360 away counts) lies in the range.
    bool contains(double degrees) const;
    bool operator==(const AngleRange&) const = default;
};

// Rotation limits of one joint: ranges of its Euler angles, indexed by axis
// (x, y, z) and extracted in the joint's own rotation order (the order its
// channels use, so the numbers match what an animator sees in a BVH or a
// channel box).
struct JointLimit {
    bool enabled = false;
    std::array<AngleRange, 3> axes{};
    bool operator==(const JointLimit&) const = default;
};

// Per-joint rotation limits of a skeleton, used so that an edit cannot create
// an impossible pose (Timeline-based motion editing, §4.1.1 "rotation constraints").
//
// Local joint frames differ from rig to rig (a CMU knee bends about X, an
// iClone one about another axis), so fixed anatomical numbers cannot be right
// for every file. The defaults therefore come from the capture itself: each
// axis gets the range the clip actually visits, widened by a margin that
// depends on the joint's role (tight for hinges such as knees and elbows,
// wide for ball joints), and capped at +-180. The user edits them from there.
class KINEMA_MOTION_EXPORT JointLimits {
public:
    JointLimits() = default;
    explicit JointLimits(int jointCount) : m_limits(jointCount) {}

    // Defaults as described above; joints that never move stay disabled.
    static JointLimits fromMotion(const Motion& motion);
    // The role margin, in degrees, fromMotion widens the observed range by.
    static double defaultMargin(const Skeleton& skeleton, int joint);

    int jointCount() const { return static_cast<int>(m_limits.size()); }
    const JointLimit& limit(int joint) const { return m_limits[joint]; }
    void setLimit(int joint, const JointLimit& limit) { m_limits[joint] = limit; }

    // `rotation` clamped into the joint's limit. The limit is first widened to
    // contain `original` (the rotation before the edit), so a joint the
    // capture already holds outside its limit is never pulled in by an edit
    // that does not touch that axis. Out-of-range or disabled joints return
    // `rotation` unchanged.
    //
    // A rotation is inside when either of its two Euler triples (in the
    // joint's order, each angle modulo 360) is inside every axis range: the
    // capture's frame-to-frame Euler track, which the defaults are built
    // from, may run through either near the middle axis's +-90.
    Eigen::Quaterniond clamp(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                             const Eigen::Quaterniond& original) const;
    // Whether clamp() would return `rotation` unchanged (views shade what an
    // edit may not reach with it).
    bool allows(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                const Eigen::Quaterniond& original) const;

    bool operator==(const JointLimits&) const = default;

private:
    std::vector<JointLimit> m_limits;
};

}  // namespace kinema
