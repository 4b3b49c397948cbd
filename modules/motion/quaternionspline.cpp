#include "quaternionspline.h"

#include "rotation.h"

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

// The rotation from a's body frame to b's, as a rotation vector; the same
// vector in either frame, since it is the axis of the relative rotation.
Eigen::Vector3d relative(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return quaternionLog(a.conjugate() * b);
}

double cumulative1(double u) { return 1.0 - (1.0 - u) * (1.0 - u) * (1.0 - u); }
double cumulative2(double u) { return u * u * (3.0 - 2.0 * u); }
double cumulative3(double u) { return u * u * u; }

Eigen::Vector3d middleRotation(const Eigen::Quaterniond& q0, const Eigen::Vector3d& w1, const Eigen::Quaterniond& q1,
                               const Eigen::Vector3d& w3)
{
    return quaternionLog(quaternionExp(-w1) * q0.conjugate() * q1 * quaternionExp(-w3));
}

Eigen::Quaterniond evaluate(const Eigen::Quaterniond& q0, const Eigen::Vector3d& w1, const Eigen::Vector3d& w2,
                            const Eigen::Vector3d& w3, double u)
{
    return q0 * quaternionExp(w1 * cumulative1(u)) * quaternionExp(w2 * cumulative2(u))
           * quaternionExp(w3 * cumulative3(u));
}

}  // namespace

QuaternionSpline::QuaternionSpline(std::vector<double> knots, std::vector<Eigen::Quaterniond> rotations)
    : QuaternionSpline(std::move(knots), std::move(rotations), Options{})
{
}

QuaternionSpline::QuaternionSpline(std::vector<double> knots, std::vector<Eigen::Quaterniond> rotations,
                                   const Options& options)
{
    const size_t n = std::min(knots.size(), rotations.size());
    for (size_t i = 0; i < n; ++i) {
        const double norm = rotations[i].norm();
        if (!std::isfinite(knots[i]) || !std::isfinite(norm) || norm < 1e-12
            || (!m_knots.empty() && !(knots[i] > m_knots.back())))
            continue;
        Eigen::Quaterniond q(rotations[i].coeffs() / norm);
        m_knots.push_back(knots[i]);
        m_rotations.push_back(m_rotations.empty() ? q : alignedTo(q, m_rotations.back()));
    }
    const int count = size();
    m_velocities.assign(count, Eigen::Vector3d::Zero());
    if (count < 2)
        return;
    const auto& k = m_knots;
    const auto& q = m_rotations;
    for (int i = 1; i + 1 < count; ++i)
        m_velocities[i] = knotVelocity(q[i - 1], k[i] - k[i - 1], q[i], q[i + 1], k[i + 1] - k[i]);
    if (count == 2) {
        m_velocities[0] = m_velocities[1] = relative(q[0], q[1]) / (k[1] - k[0]);
    } else {
        m_velocities[0] = startVelocity(q[0], k[1] - k[0], q[1], k[2] - k[1], q[2]);
        m_velocities[count - 1] = endVelocity(q[count - 3], k[count - 2] - k[count - 3], q[count - 2],
                                              k[count - 1] - k[count - 2], q[count - 1]);
    }
    if (options.startVelocity && options.startVelocity->allFinite())
        m_velocities[0] = *options.startVelocity;
    if (options.endVelocity && options.endVelocity->allFinite())
        m_velocities[count - 1] = *options.endVelocity;

    m_segments.resize(count - 1);
    for (int i = 0; i + 1 < count; ++i) {
        const double h = k[i + 1] - k[i];
        Segment& s = m_segments[i];
        s.w1 = m_velocities[i] * (h / 3.0);
        s.w3 = m_velocities[i + 1] * (h / 3.0);
        s.w2 = middleRotation(q[i], s.w1, q[i + 1], s.w3);
    }
}

Eigen::Vector3d QuaternionSpline::knotVelocity(const Eigen::Quaterniond& prev, double hPrev,
                                               const Eigen::Quaterniond& q, const Eigen::Quaterniond& next,
                                               double hNext)
{
    if (!(hPrev > 0.0) || !(hNext > 0.0))
        return Eigen::Vector3d::Zero();
    const Eigen::Vector3d before = relative(prev, q) / hPrev;
    const Eigen::Vector3d after = relative(q, next) / hNext;
    return (hNext * before + hPrev * after) / (hPrev + hNext);
}

Eigen::Vector3d QuaternionSpline::startVelocity(const Eigen::Quaterniond& q0, double h0, const Eigen::Quaterniond& q1,
                                                double h1, const Eigen::Quaterniond& q2)
{
    if (!(h0 > 0.0) || !(h1 > 0.0))
        return Eigen::Vector3d::Zero();
    const Eigen::Vector3d s0 = relative(q0, q1) / h0;
    // The second segment's velocity, carried from q1's frame into q0's.
    const Eigen::Vector3d s1 = (q0.conjugate() * q1) * (relative(q1, q2) / h1);
    return s0 - (s1 - s0) * (h0 / (h0 + h1));
}

Eigen::Vector3d QuaternionSpline::endVelocity(const Eigen::Quaterniond& q0, double h0, const Eigen::Quaterniond& q1,
                                              double h1, const Eigen::Quaterniond& q2)
{
    if (!(h0 > 0.0) || !(h1 > 0.0))
        return Eigen::Vector3d::Zero();
    const Eigen::Vector3d s1 = relative(q1, q2) / h1;
    const Eigen::Vector3d s0 = (q2.conjugate() * q1) * (relative(q0, q1) / h0);
    return s1 + (s1 - s0) * (h1 / (h0 + h1));
}

Eigen::Quaterniond QuaternionSpline::hermite(const Eigen::Quaterniond& q0, const Eigen::Vector3d& v0,
                                             const Eigen::Quaterniond& q1, const Eigen::Vector3d& v1, double u)
{
    const Eigen::Vector3d w1 = v0 / 3.0, w3 = v1 / 3.0;
    const Eigen::Quaterniond end = alignedTo(q1, q0);
    return evaluate(q0, w1, middleRotation(q0, w1, end, w3), w3, u);
}

int QuaternionSpline::segment(double t) const
{
    const auto it = std::upper_bound(m_knots.begin(), m_knots.end(), t);
    return std::clamp(static_cast<int>(it - m_knots.begin()) - 1, 0, size() - 2);
}

Eigen::Quaterniond QuaternionSpline::value(double t) const
{
    if (m_knots.empty())
        return Eigen::Quaterniond::Identity();
    if (std::isnan(t) || t <= m_knots.front())
        return m_rotations.front();
    if (t >= m_knots.back())
        return m_rotations.back();
    const int i = segment(t);
    if (t == m_knots[i])
        return m_rotations[i];
    const double u = (t - m_knots[i]) / (m_knots[i + 1] - m_knots[i]);
    const Segment& s = m_segments[i];
    return evaluate(m_rotations[i], s.w1, s.w2, s.w3, u);
}

Eigen::Vector3d QuaternionSpline::angularVelocity(double t) const
{
    if (size() < 2 || !(t >= m_knots.front() && t <= m_knots.back()))
        return Eigen::Vector3d::Zero();
    const int i = segment(t);
    const double h = m_knots[i + 1] - m_knots[i];
    const double u = (t - m_knots[i]) / h;
    const Segment& s = m_segments[i];
    // q = q_i E1 E2 E3 with E_k = exp(w_k b_k(u)), so the body velocity is
    // b3' w3 + b2' E3^-1 w2 + b1' (E2 E3)^-1 w1 (each E turns about its own axis).
    const Eigen::Quaterniond e3 = quaternionExp(s.w3 * cumulative3(u));
    const Eigen::Quaterniond e23 = quaternionExp(s.w2 * cumulative2(u)) * e3;
    const double d1 = 3.0 * (1.0 - u) * (1.0 - u), d2 = 6.0 * u * (1.0 - u), d3 = 3.0 * u * u;
    const Eigen::Vector3d perU = d3 * s.w3 + d2 * (e3.conjugate() * s.w2) + d1 * (e23.conjugate() * s.w1);
    return perU / h;
}

}  // namespace kinema
