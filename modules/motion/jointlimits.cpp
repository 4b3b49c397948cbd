#include "jointlimits.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kHingeMargin = 15.0;
constexpr double kBallMargin = 45.0;
// A joint whose rotation never strays this far (radians) from its first frame
// does not move: its limit stays disabled rather than pinning it in place.
constexpr double kStillAngle = 1e-9;

// Angle in [0, 360).
double positiveModulo(double degrees)
{
    double r = std::fmod(degrees, 360.0);
    if (r < 0.0)
        r += 360.0;
    return r >= 360.0 ? 0.0 : r;
}

// Angle in (-180, 180], and exactly 180 kept at 180 so a full range reads [-180, 180].
double wrapPrincipal(double degrees)
{
    const double r = std::remainder(degrees, 360.0);
    return r <= -180.0 ? r + 360.0 : r;
}

// A range as an arc on the circle: start and width.
struct Arc {
    double start;
    double width;  // [0, 360]; 360 is the full circle
};

Arc arcOf(const AngleRange& range)
{
    return {range.min, range.width()};
}

AngleRange rangeOf(const Arc& arc)
{
    if (arc.width >= 360.0)
        return {-180.0, 180.0};
    double min = wrapPrincipal(arc.start);
    if (min == 180.0)
        min = -180.0;  // the same angle; this way a range starting there does not wrap
    double max = min + arc.width;
    if (max > 180.0)
        max -= 360.0;
    return {min, max};
}

// How far past the arc's end `degrees` lies, going forward from its start;
// <= width means inside.
double offsetInArc(const Arc& arc, double degrees)
{
    return positiveModulo(degrees - arc.start);
}

// `degrees` moved to the nearer end of the arc when it lies outside, in the
// same unwrapped frame as `degrees` (so continuity with the input is kept).
double clampToArc(const Arc& arc, double degrees)
{
    if (arc.width >= 360.0)
        return degrees;
    const double d = offsetInArc(arc, degrees);
    if (d <= arc.width)
        return degrees;
    const double pastEnd = d - arc.width;
    const double beforeStart = 360.0 - d;
    return pastEnd <= beforeStart ? degrees - pastEnd : degrees + beforeStart;
}

// The smallest arc holding `arc` and `degrees`.
Arc widenedTo(Arc arc, double degrees)
{
    if (arc.width >= 360.0)
        return arc;
    const double d = offsetInArc(arc, degrees);
    if (d <= arc.width)
        return arc;
    const double pastEnd = d - arc.width;
    const double beforeStart = 360.0 - d;
    if (pastEnd <= beforeStart)
        arc.width = d;
    else {
        arc.start -= beforeStart;
        arc.width += beforeStart;
    }
    arc.width = std::min(arc.width, 360.0);
    return arc;
}

// How far, in degrees summed over the axes, a triple lies outside the box.
double outsideBy(const std::array<Arc, 3>& arcs, const Eigen::Vector3d& triple)
{
    double sum = 0.0;
    for (int a = 0; a < 3; ++a)
        sum += std::abs(clampToArc(arcs[a], triple[a]) - triple[a]);
    return sum;
}

// The other Euler triple of the same rotation: (a + 180, 180 - b, c + 180)
// by position in the order.
Eigen::Vector3d alternateTriple(const Eigen::Vector3d& triple, RotationOrder order)
{
    const auto axes = rotationAxes(order);
    Eigen::Vector3d other;
    other[axes[0]] = triple[axes[0]] + 180.0;
    other[axes[1]] = 180.0 - triple[axes[1]];
    other[axes[2]] = triple[axes[2]] + 180.0;
    return other;
}

// Of a rotation's two triples, the one nearer the box (the first on a tie).
Eigen::Vector3d nearestTriple(const std::array<Arc, 3>& arcs, const Eigen::Vector3d& principal, RotationOrder order)
{
    const Eigen::Vector3d other = alternateTriple(principal, order);
    return outsideBy(arcs, other) < outsideBy(arcs, principal) ? other : principal;
}

}  // namespace

double AngleRange::width() const
{
    if (!std::isfinite(min) || !std::isfinite(max))
        return 360.0;
    if (max - min >= 360.0)
        return 360.0;
    return min <= max ? max - min : max - min + 360.0;
}

bool AngleRange::contains(double degrees) const
{
    if (!std::isfinite(degrees))
        return false;
    const Arc arc = arcOf(*this);
    return arc.width >= 360.0 || offsetInArc(arc, degrees) <= arc.width;
}

double JointLimits::defaultMargin(const Skeleton& skeleton, int joint)
{
    for (JointRole hinge : {JointRole::LeftKnee, JointRole::RightKnee, JointRole::LeftElbow, JointRole::RightElbow})
        if (joint >= 0 && skeleton.roleJoint(hinge) == joint)
            return kHingeMargin;
    return kBallMargin;
}

JointLimits JointLimits::fromMotion(const Motion& motion)
{
    const Skeleton& skeleton = motion.skeleton();
    const int joints = skeleton.jointCount();
    const int frames = motion.frameCount();
    JointLimits limits(joints);
    if (frames == 0)
        return limits;
    for (int j = 0; j < joints; ++j) {
        const RotationOrder order = skeleton.joint(j).rotationOrder;
        const Eigen::Quaterniond& first = motion.rotation(0, j);
        bool moves = false;
        for (int f = 1; f < frames && !moves; ++f)
            moves = angularDistance(first, motion.rotation(f, j)) > kStillAngle;
        if (!moves)
            continue;

        // Follow the angles frame to frame (`near`) so an axis that crosses
        // +-180 reads as one run (170 .. 190) instead of both ends of the circle.
        Eigen::Vector3d previous = eulerFromQuaternion(first, order);
        Eigen::Vector3d lo = previous, hi = previous;
        for (int f = 1; f < frames; ++f) {
            const Eigen::Vector3d e = eulerFromQuaternion(motion.rotation(f, j), order, &previous);
            if (!e.allFinite())
                continue;
            lo = lo.cwiseMin(e);
            hi = hi.cwiseMax(e);
            previous = e;
        }
        const double margin = defaultMargin(skeleton, j);
        JointLimit limit;
        limit.enabled = true;
        for (int a = 0; a < 3; ++a) {
            const double width = hi[a] - lo[a] + 2.0 * margin;
            limit.axes[a] = width >= 360.0 || !std::isfinite(width) ? AngleRange{} : rangeOf({lo[a] - margin, width});
        }
        limits.m_limits[j] = limit;
    }
    return limits;
}

namespace {

// The limit box of a joint widened to hold the original rotation, and the
// original's triple (of its two, the one nearer the box).
struct WidenedBox {
    std::array<Arc, 3> arcs;
    Eigen::Vector3d originalTriple;
};

WidenedBox widenedBox(const JointLimit& limit, RotationOrder order, const Eigen::Quaterniond& original)
{
    WidenedBox box;
    for (int a = 0; a < 3; ++a)
        box.arcs[a] = arcOf(limit.axes[a]);
    box.originalTriple = nearestTriple(box.arcs, eulerFromQuaternion(original, order), order);
    for (int a = 0; a < 3; ++a)
        box.arcs[a] = widenedTo(box.arcs[a], box.originalTriple[a]);
    return box;
}

bool inside(const WidenedBox& box, const Eigen::Quaterniond& rotation, RotationOrder order)
{
    const Eigen::Vector3d principal = eulerFromQuaternion(rotation, order);
    return outsideBy(box.arcs, principal) == 0.0 || outsideBy(box.arcs, alternateTriple(principal, order)) == 0.0;
}

}  // namespace

bool JointLimits::allows(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                         const Eigen::Quaterniond& original) const
{
    if (joint < 0 || joint >= jointCount() || joint >= skeleton.jointCount() || !m_limits[joint].enabled)
        return true;
    if (!rotation.coeffs().allFinite() || !original.coeffs().allFinite())
        return true;
    const RotationOrder order = skeleton.joint(joint).rotationOrder;
    return inside(widenedBox(m_limits[joint], order, original), rotation, order);
}

Eigen::Quaterniond JointLimits::clamp(const Skeleton& skeleton, int joint, const Eigen::Quaterniond& rotation,
                                      const Eigen::Quaterniond& original) const
{
    if (joint < 0 || joint >= jointCount() || joint >= skeleton.jointCount() || !m_limits[joint].enabled)
        return rotation;
    if (!rotation.coeffs().allFinite() || !original.coeffs().allFinite())
        return rotation;
    const RotationOrder order = skeleton.joint(joint).rotationOrder;
    // The original widens the box (an edit never pulls a joint in on an axis
    // the capture already holds outside its limit).
    const WidenedBox box = widenedBox(m_limits[joint], order, original);
    if (inside(box, rotation, order))
        return rotation;  // as it came: an Euler round trip would change its last bits

    // Outside: clamp the triple that continues from the original, so a drag
    // past the limit slides along it instead of jumping between branches.
    const Eigen::Vector3d edited = eulerFromQuaternion(rotation, order, &box.originalTriple);
    Eigen::Vector3d clamped;
    for (int a = 0; a < 3; ++a)
        clamped[a] = clampToArc(box.arcs[a], edited[a]);
    return alignedTo(quaternionFromEuler(clamped, order), rotation);
}

}  // namespace kinema
