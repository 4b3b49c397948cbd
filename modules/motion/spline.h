#pragma once

#include <motion/motionexport.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace kinema {

// How an interpolating cubic spline ends: with zero second derivative
// (natural) or with a given first derivative (clamped).
template <typename Value>
struct SplineEnd {
    enum class Type { Natural, Clamped };
    Type type = Type::Natural;
    Value slope{};  // clamped: dValue/dt at this end

    static SplineEnd natural() { return {}; }
    static SplineEnd clamped(Value slope) { return {Type::Clamped, std::move(slope)}; }
};

// An interpolating C2 cubic spline through (knot, value) pairs with
// non-uniform, strictly increasing knots. Value is double or an Eigen vector
// (fixed size like Eigen::Vector3d, or Eigen::VectorXd with one size for all
// values). Outside the knots it continues along the end tangents (linear), so
// the curve stays C1 and never blows up.
//
// Bad input does not crash or give NaN: points whose knot does not increase
// past the previous one, or whose knot or value is not finite (or of another
// size), are dropped; a clamped slope that is not finite or of the wrong
// size counts as natural.
template <typename Value>
class CubicSpline {
public:
    CubicSpline() = default;
    CubicSpline(std::vector<double> knots, std::vector<Value> values, SplineEnd<Value> start = {},
                SplineEnd<Value> end = {});

    bool empty() const { return m_knots.empty(); }
    int size() const { return static_cast<int>(m_knots.size()); }
    const std::vector<double>& knots() const { return m_knots; }
    const std::vector<Value>& values() const { return m_values; }
    double firstKnot() const { return m_knots.empty() ? 0.0 : m_knots.front(); }
    double lastKnot() const { return m_knots.empty() ? 0.0 : m_knots.back(); }

    // A default Value (0, or an empty VectorXd) for an empty spline.
    Value value(double t) const;
    Value derivative(double t) const;
    Value secondDerivative(double t) const;

private:
    // The segment [k_i, k_i+1] holding t, with t clamped into [first, last].
    int segment(double t) const;
    Value zero() const { return m_values.empty() ? Value{} : Value(m_values.front() * 0.0); }

    std::vector<double> m_knots;
    std::vector<Value> m_values;
    std::vector<Value> m_second;  // second derivatives at the knots
};

namespace intern {
template <typename Value>
bool splineValueOk(const Value& v, const Value& reference)
{
    if constexpr (std::is_arithmetic_v<Value>) {
        (void)reference;
        return std::isfinite(v);
    } else {
        return v.size() == reference.size() && v.allFinite();
    }
}
}  // namespace intern

template <typename Value>
CubicSpline<Value>::CubicSpline(std::vector<double> knots, std::vector<Value> values, SplineEnd<Value> start,
                                SplineEnd<Value> end)
{
    const size_t n = std::min(knots.size(), values.size());
    m_knots.reserve(n);
    m_values.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(knots[i]) || (!m_knots.empty() && !(knots[i] > m_knots.back())))
            continue;
        if (!m_values.empty() ? !intern::splineValueOk(values[i], m_values.front())
                              : !intern::splineValueOk(values[i], values[i]))
            continue;
        m_knots.push_back(knots[i]);
        m_values.push_back(std::move(values[i]));
    }
    const int count = size();
    m_second.assign(count, zero());
    if (count < 2)
        return;
    const bool clampStart = start.type == SplineEnd<Value>::Type::Clamped
                            && intern::splineValueOk(start.slope, m_values.front());
    const bool clampEnd = end.type == SplineEnd<Value>::Type::Clamped
                          && intern::splineValueOk(end.slope, m_values.front());

    // Tridiagonal system a_i M_i-1 + b_i M_i + c_i M_i+1 = d_i for the second
    // derivatives M, solved by the Thomas algorithm (diagonally dominant, so
    // stable without pivoting).
    std::vector<double> a(count, 0.0), b(count, 1.0), c(count, 0.0);
    std::vector<Value> d(count, zero());
    auto slope = [&](int i) -> Value { return (m_values[i + 1] - m_values[i]) / (m_knots[i + 1] - m_knots[i]); };
    for (int i = 1; i + 1 < count; ++i) {
        const double h0 = m_knots[i] - m_knots[i - 1], h1 = m_knots[i + 1] - m_knots[i];
        a[i] = h0;
        b[i] = 2.0 * (h0 + h1);
        c[i] = h1;
        d[i] = 6.0 * (slope(i) - slope(i - 1));
    }
    if (clampStart) {
        const double h = m_knots[1] - m_knots[0];
        b[0] = 2.0 * h;
        c[0] = h;
        d[0] = 6.0 * (slope(0) - start.slope);
    }
    if (clampEnd) {
        const double h = m_knots[count - 1] - m_knots[count - 2];
        a[count - 1] = h;
        b[count - 1] = 2.0 * h;
        d[count - 1] = 6.0 * (end.slope - slope(count - 2));
    }
    for (int i = 1; i < count; ++i) {
        const double m = a[i] / b[i - 1];
        b[i] -= m * c[i - 1];
        d[i] = d[i] - m * d[i - 1];
    }
    m_second[count - 1] = d[count - 1] / b[count - 1];
    for (int i = count - 2; i >= 0; --i)
        m_second[i] = (d[i] - c[i] * m_second[i + 1]) / b[i];
}

template <typename Value>
int CubicSpline<Value>::segment(double t) const
{
    const auto it = std::upper_bound(m_knots.begin(), m_knots.end(), t);
    const int i = static_cast<int>(it - m_knots.begin()) - 1;
    return std::clamp(i, 0, size() - 2);
}

template <typename Value>
Value CubicSpline<Value>::value(double t) const
{
    if (m_knots.empty())
        return Value{};
    if (std::isnan(t))
        return m_values.front();
    if (size() == 1 || std::isinf(t))
        return t > 0 ? m_values.back() : m_values.front();
    if (t < m_knots.front())
        return Value(m_values.front() + (t - m_knots.front()) * derivative(m_knots.front()));
    if (t > m_knots.back())
        return Value(m_values.back() + (t - m_knots.back()) * derivative(m_knots.back()));
    const int i = segment(t);
    const double h = m_knots[i + 1] - m_knots[i];
    const double A = (m_knots[i + 1] - t) / h, B = 1.0 - A;
    return Value(A * m_values[i] + B * m_values[i + 1]
                 + ((A * A * A - A) * m_second[i] + (B * B * B - B) * m_second[i + 1]) * (h * h / 6.0));
}

template <typename Value>
Value CubicSpline<Value>::derivative(double t) const
{
    if (size() < 2 || !std::isfinite(t))
        return zero();
    t = std::clamp(t, m_knots.front(), m_knots.back());
    const int i = segment(t);
    const double h = m_knots[i + 1] - m_knots[i];
    const double A = (m_knots[i + 1] - t) / h, B = 1.0 - A;
    return Value((m_values[i + 1] - m_values[i]) / h
                 + ((1.0 - 3.0 * A * A) * m_second[i] + (3.0 * B * B - 1.0) * m_second[i + 1]) * (h / 6.0));
}

template <typename Value>
Value CubicSpline<Value>::secondDerivative(double t) const
{
    if (size() < 2 || !std::isfinite(t) || t < m_knots.front() || t > m_knots.back())
        return zero();  // linear beyond the ends
    const int i = segment(t);
    const double h = m_knots[i + 1] - m_knots[i];
    const double A = (m_knots[i + 1] - t) / h;
    return Value(A * m_second[i] + (1.0 - A) * m_second[i + 1]);
}

// Compiled once in spline.cpp.
extern template class KINEMA_MOTION_EXPORT CubicSpline<double>;
extern template class KINEMA_MOTION_EXPORT CubicSpline<Eigen::Vector3d>;
extern template class KINEMA_MOTION_EXPORT CubicSpline<Eigen::VectorXd>;

using ScalarSpline = CubicSpline<double>;
using Vector3Spline = CubicSpline<Eigen::Vector3d>;
using VectorSpline = CubicSpline<Eigen::VectorXd>;

// Cubic Hermite interpolation on u in [0, 1] between p0 and p1 with tangents
// m0 and m1 (per unit of u): the local cubic that Catmull-Rom and resampling use.
template <typename Value>
Value hermite(const Value& p0, const Value& m0, const Value& p1, const Value& m1, double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return Value((2.0 * u3 - 3.0 * u2 + 1.0) * p0 + (u3 - 2.0 * u2 + u) * m0 + (-2.0 * u3 + 3.0 * u2) * p1
                 + (u3 - u2) * m1);
}

}  // namespace kinema
