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
    const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
    const Eigen::Vector3d angles = m.eulerAngles(axes[0], axes[1], axes[2]) * kRadToDeg;

    // Every rotation has two Tait-Bryan solutions: (a, b, c) and (a+180, 180-b, c+180).
    std::array<Eigen::Vector3d, 2> candidates;
    candidates[0] = angles;
    candidates[1] = Eigen::Vector3d(angles[0] + 180.0, 180.0 - angles[1], angles[2] + 180.0);

    Eigen::Vector3d best;
    double bestCost = INFINITY;
    for (const Eigen::Vector3d& candidate : candidates) {
        Eigen::Vector3d ordered;  // still indexed by position in the order
        for (int i = 0; i < 3; ++i) {
            const double target = near ? (*near)[axes[i]] : 0.0;
            ordered[i] = near ? wrapNear(candidate[i], target) : wrapPrincipal(candidate[i]);
        }
        double cost = 0.0;
        if (near) {
            for (int i = 0; i < 3; ++i)
                cost += std::pow(ordered[i] - (*near)[axes[i]], 2);
        } else {
            // Without a hint prefer the middle angle in [-90, 90], then small angles.
            cost = (std::abs(ordered[1]) > 90.0 ? 1e9 : 0.0) + ordered.squaredNorm();
        }
        if (cost < bestCost) {
            bestCost = cost;
            best = ordered;
        }
    }
    Eigen::Vector3d byAxis;
    for (int i = 0; i < 3; ++i)
        byAxis[axes[i]] = best[i];
    return byAxis;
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
    const double d = std::min(1.0, std::abs(a.dot(b)));
    return 2.0 * std::acos(d);
}

}  // namespace kinema
