#pragma once

#include <motion/motionexport.h>

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace kinema {

// A smooth curve through unit quaternions at non-uniform, strictly increasing
// knots: exact at the knots, unit length everywhere, C1 (continuous angular
// velocity).
//
// Each segment is a cumulative cubic Hermite curve (Kim, Kim and Shin,
// SIGGRAPH 1995): with u in [0, 1] over the segment [t_i, t_i+1] of length h,
//     q(u) = q_i exp(w1 b1(u)) exp(w2 b2(u)) exp(w3 b3(u)),
//     b1 = 1 - (1-u)^3, b2 = 3u^2 - 2u^3, b3 = u^3,
//     w1 = v_i h / 3, w3 = v_i+1 h / 3, w2 = log(exp(-w1) q_i^-1 q_i+1 exp(-w3)),
// where v are body-frame angular velocities at the knots (q' = q v / 2) and
// exp/log map rotation vectors. Products of unit quaternions stay unit
// without renormalising, and the curve reaches q_i+1 exactly by construction
// of w2. The knot velocities are the non-uniform three-point estimate (the
// tangent of the parabola through the neighbours), so a rotation at constant
// angular velocity comes out as exactly that rotation (slerp).
//
// Input quaternions are normalised and sign-aligned to their predecessor (q
// and -q are the same rotation; the curve takes the short way). Points whose
// knot does not increase or whose quaternion is zero or not finite are
// dropped. Outside the knots the curve holds the end rotations.
class KINEMA_MOTION_EXPORT QuaternionSpline {
public:
    struct Options {
        // Body-frame angular velocity at the first / last knot, radians per
        // unit of t. Unset: the end tangent of the parabola through the first
        // (last) three knots.
        std::optional<Eigen::Vector3d> startVelocity;
        std::optional<Eigen::Vector3d> endVelocity;
    };

    QuaternionSpline() = default;
    QuaternionSpline(std::vector<double> knots, std::vector<Eigen::Quaterniond> rotations);
    QuaternionSpline(std::vector<double> knots, std::vector<Eigen::Quaterniond> rotations, const Options& options);

    bool empty() const { return m_knots.empty(); }
    int size() const { return static_cast<int>(m_knots.size()); }
    const std::vector<double>& knots() const { return m_knots; }
    // The rotations as used: normalised and sign-aligned.
    const std::vector<Eigen::Quaterniond>& rotations() const { return m_rotations; }
    // Body-frame angular velocities at the knots.
    const std::vector<Eigen::Vector3d>& knotVelocities() const { return m_velocities; }

    // Identity for an empty spline.
    Eigen::Quaterniond value(double t) const;
    // Body-frame angular velocity (q' = q v / 2), radians per unit of t; zero
    // outside the knots.
    Eigen::Vector3d angularVelocity(double t) const;

    // --- building blocks (resampling evaluates single segments with them) ---

    // Angular velocity at q between prev (hPrev before) and next (hNext after),
    // in q's body frame. Quaternions need not be aligned.
    static Eigen::Vector3d knotVelocity(const Eigen::Quaterniond& prev, double hPrev, const Eigen::Quaterniond& q,
                                        const Eigen::Quaterniond& next, double hNext);
    // Velocity at the first of three knots (q0, q1, q2 with spacings h0, h1),
    // in q0's frame: the parabola's end tangent. endVelocity is the mirror for
    // the last of three, in q2's frame.
    static Eigen::Vector3d startVelocity(const Eigen::Quaterniond& q0, double h0, const Eigen::Quaterniond& q1,
                                         double h1, const Eigen::Quaterniond& q2);
    static Eigen::Vector3d endVelocity(const Eigen::Quaterniond& q0, double h0, const Eigen::Quaterniond& q1,
                                       double h1, const Eigen::Quaterniond& q2);
    // One segment from q0 to q1 with body velocities v0 and v1 given per unit
    // of u (already multiplied by the segment length), at u in [0, 1].
    static Eigen::Quaterniond hermite(const Eigen::Quaterniond& q0, const Eigen::Vector3d& v0,
                                      const Eigen::Quaterniond& q1, const Eigen::Vector3d& v1, double u);

private:
    struct Segment {
        Eigen::Vector3d w1, w2, w3;
    };
    int segment(double t) const;

    std::vector<double> m_knots;
    std::vector<Eigen::Quaterniond> m_rotations;
    std::vector<Eigen::Vector3d> m_velocities;
    std::vector<Segment> m_segments;
};

}  // namespace kinema
