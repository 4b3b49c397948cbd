#include "rotation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinema {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

constexpr std::array<std::array<int, 3>, 6> kAxes = {{
    {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

constexpr std::array<std::string_view, 6> kNames = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

double wrapNear(double angle, double target)
{
    return angle + 360.0 * std::round((target - angle) / 360.0);
}

double wrapPrincipal(double angle)
{
    angle = std::remainder(angle, 360.0);
    return angle <= -180.0 ? angle + 360.0 : angle;
}

}  // namespace

std::array<int, 3> rotationAxes(RotationOrder order)
{
    return kAxes[static_cast<int>(order)];
}

std::string_view rotationOrderName(RotationOrder order)
{
    return kNames[static_cast<int>(order)];
}

std::optional<RotationOrder> rotationOrderFromName(std::string_view name)
{
    for (RotationOrder order : kAllRotationOrders) {
        if (rotationOrderName(order) == name)
            return order;
    }
    return std::nullopt;
}

std::optional<RotationOrder> rotationOrderFromAxes(int first, int second, int third)
{
    for (RotationOrder order : kAllRotationOrders) {
        const auto axes = rotationAxes(order);
        if (axes[0] == first && axes[1] == second && axes[2] == third)
            return order;
    }
    return std::nullopt;
}

Eigen::Quaterniond quaternionFromEuler(const Eigen::Vector3d& degreesXYZ, RotationOrder order)
{
    // Axis quaternions have two non-zero components, so building the product by
    // hand would save little; Eigen's product keeps this readable.
    Eigen::Quaterniond result = Eigen::Quaterniond::Identity();
    for (int axis : rotationAxes(order)) {
        const double half = 0.5 * degreesXYZ[axis] * kDegToRad;
        Eigen::Quaterniond q(std::cos(half), 0.0, 0.0, 0.0);
        q.vec()[axis] = std::sin(half);
        result *= q;
    }
    return result;
}

Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q, RotationOrder order,
                                    const Eigen::Vector3d* near)
{
    const auto axes = rotationAxes(order);
    const int i = axes[0], j = axes[1], k = axes[2];
    if (near && !near->allFinite())
        near = nullptr;
    const double norm = q.norm();
    if (!(norm > 1e-300) || !std::isfinite(norm)) {
        // Not a rotation: the identity, as close to `near` as the period allows.
        Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        if (near)
            for (int a = 0; a < 3; ++a)
                zero[a] = wrapNear(0.0, (*near)[a]);
        return zero;
    }
    const Eigen::Matrix3d m = Eigen::Quaterniond(q.coeffs() / norm).toRotationMatrix();

    // R = R_i(a) R_j(b) R_k(c). With sigma = +1 for the cyclic orders (XYZ,
    // YZX, ZXY) and -1 for the others: sin b = sigma m(i,k),
    // tan a = -sigma m(j,k) / m(k,k), tan c = -sigma m(i,j) / m(i,i).
    const double sigma = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const double cosB = std::hypot(m(i, i), m(i, j));
    const double b = std::atan2(sigma * m(i, k), cosB) * kRadToDeg;
    auto toAxes = [&](const Eigen::Vector3d& byPosition) {
        Eigen::Vector3d byAxis;
        for (int p = 0; p < 3; ++p)
            byAxis[axes[p]] = byPosition[p];
        return byAxis;
    };

    // Gimbal lock (b = +-90): only a + s c is determined, with s = sigma sin b,
    // since R_j(b) R_k(c) = R_i(s c) R_j(b) there. Below this cos b the generic
    // formulas lose more precision (eps / cos b) than assuming the lock does (cos b).
    if (cosB < 1e-8) {
        const double s = b > 0.0 ? sigma : -sigma;
        const double sum = std::atan2(sigma * m(k, j), m(j, j)) * kRadToDeg;  // a + s c
        if (!near)
            return toAxes(Eigen::Vector3d(wrapPrincipal(sum), b, 0.0));
        // The split of the sum closest to `near`.
        const double na = (*near)[i], nc = (*near)[k];
        const double r = wrapPrincipal(sum - (na + s * nc));
        return toAxes(Eigen::Vector3d(na + 0.5 * r, wrapNear(b, (*near)[j]), nc + s * 0.5 * r));
    }

    const double a = std::atan2(-sigma * m(j, k), m(k, k)) * kRadToDeg;
    const double c = std::atan2(-sigma * m(i, j), m(i, i)) * kRadToDeg;
    // Principal solution: b in [-90, 90], a and c in (-180, 180].
    const Eigen::Vector3d first(a, b, c);
    if (!near)
        return toAxes(first);
    // Every rotation has a second Tait-Bryan triple, (a+180, 180-b, c+180); each
    // angle may also move by whole turns. Take the one closest to `near`.
    const Eigen::Vector3d second(a + 180.0, 180.0 - b, c + 180.0);
    Eigen::Vector3d best;
    double bestCost = INFINITY;
    for (const Eigen::Vector3d& candidate : {first, second}) {
        Eigen::Vector3d wrapped;
        for (int p = 0; p < 3; ++p)
            wrapped[p] = wrapNear(candidate[p], (*near)[axes[p]]);
        double cost = 0.0;
        for (int p = 0; p < 3; ++p)
            cost += (wrapped[p] - (*near)[axes[p]]) * (wrapped[p] - (*near)[axes[p]]);
        if (cost < bestCost) {
            bestCost = cost;
            best = wrapped;
        }
    }
    return toAxes(best);
}

Eigen::Quaterniond alignedTo(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference)
{
    if (q.dot(reference) < 0.0)
        return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
    return q;
}

Eigen::Quaterniond slerpShortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t)
{
    const Eigen::Quaterniond bb = alignedTo(b, a);
    const double cosTheta = std::clamp(a.dot(bb), -1.0, 1.0);
    if (cosTheta > 0.9995) {
        Eigen::Quaterniond r(a.coeffs() + t * (bb.coeffs() - a.coeffs()));
        return r.normalized();
    }
    const double theta = std::acos(cosTheta);
    const double s = std::sin(theta);
    const double wa = std::sin((1.0 - t) * theta) / s;
    const double wb = std::sin(t * theta) / s;
    Eigen::Quaterniond r(wa * a.coeffs() + wb * bb.coeffs());
    return r.normalized();
}

Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q)
{
    Eigen::Quaterniond p = q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
    const double vecNorm = p.vec().norm();
    if (vecNorm < 1e-12)
        return 2.0 * p.vec();  // first-order term: exact in the limit, no division by zero
    const double angle = 2.0 * std::atan2(vecNorm, p.w());
    return p.vec() * (angle / vecNorm);
}

Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& rotationVector)
{
    const double angle = rotationVector.norm();
    if (angle < 1e-12) {
        Eigen::Quaterniond q(1.0, 0.5 * rotationVector.x(), 0.5 * rotationVector.y(),
                             0.5 * rotationVector.z());
        return q.normalized();
    }
    const double half = 0.5 * angle;
    const Eigen::Vector3d axis = rotationVector / angle;
    return Eigen::Quaterniond(std::cos(half), std::sin(half) * axis.x(), std::sin(half) * axis.y(),
                              std::sin(half) * axis.z());
}

double angularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    // atan2 of the relative rotation keeps precision for small angles, where
    // acos of the dot product loses half the digits.
    const Eigen::Quaterniond d = a.conjugate() * b;
    return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace kinema
