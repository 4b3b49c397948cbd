#include "orbitcamera.h"

#include <osg/Vec4d>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kMaxElevation = 85.0 * M_PI / 180.0;
constexpr double kMinDistance = 0.05;
constexpr double kMaxDistance = 1e5;

osg::Vec3d direction(double azimuth, double elevation)
{
    return osg::Vec3d(std::sin(azimuth) * std::cos(elevation), -std::cos(azimuth) * std::cos(elevation),
                      std::sin(elevation));
}

}  // namespace

osg::Vec3d OrbitCamera::eye() const
{
    return centre + direction(azimuth, elevation) * distance;
}

osg::Matrixd OrbitCamera::viewMatrix() const
{
    return osg::Matrixd::lookAt(eye(), centre, osg::Vec3d(0, 0, 1));
}

osg::Vec3d OrbitCamera::right() const
{
    return osg::Vec3d(std::cos(azimuth), std::sin(azimuth), 0.0);
}

osg::Vec3d OrbitCamera::up() const
{
    osg::Vec3d forward = -direction(azimuth, elevation);
    osg::Vec3d u = right() ^ forward;
    u.normalize();
    return u;
}

void OrbitCamera::orbit(double dAzimuth, double dElevation)
{
    azimuth = std::remainder(azimuth + dAzimuth, 2.0 * M_PI);
    elevation = std::clamp(elevation + dElevation, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::pan(double dx, double dy, double height)
{
    if (height <= 0.0)
        return;
    const double perPixel = unitsPerPixel(height);
    centre += right() * (-dx * perPixel) + up() * (dy * perPixel);
}

void OrbitCamera::zoom(double factor, const osg::Vec3d& towards)
{
    const double next = std::clamp(distance * factor, kMinDistance, kMaxDistance);
    const double applied = next / distance;
    centre = towards + (centre - towards) * applied;
    distance = next;
}

void OrbitCamera::frame(const osg::BoundingBox& box, double aspect, double margin)
{
    if (!box.valid())
        return;
    centre = box.center();
    aspect = std::max(aspect, 1e-3);
    const double limit = 1.0 - 2.0 * std::clamp(margin, 0.0, 0.45);
    const double tanY = std::tan(fovy * M_PI / 360.0);
    const double tanX = tanY * aspect;
    // The box fits when every corner projects inside the view; the distance
    // that achieves it is found by bisection (perspective makes the near
    // corners grow faster than a sphere fit predicts, and a sphere fit of a
    // long, low timeline wastes most of the view).
    auto fits = [&](double d) {
        OrbitCamera c = *this;
        c.distance = d;
        const osg::Matrixd view = c.viewMatrix();
        for (int i = 0; i < 8; ++i) {
            const osg::Vec3d p = osg::Vec3d(box.corner(i)) * view;
            const double depth = -p.z();
            if (depth <= 1e-6)
                return false;
            if (std::abs(p.x()) > limit * tanX * depth || std::abs(p.y()) > limit * tanY * depth)
                return false;
        }
        return true;
    };
    double lo = kMinDistance, hi = std::max(1.0, double(box.radius()) * 4.0);
    while (!fits(hi) && hi < kMaxDistance)
        hi *= 2.0;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid) ? hi : lo) = mid;
    }
    distance = hi;
}

void OrbitCamera::frameSphere(const osg::Vec3d& sphereCentre, double radius, double aspect, double margin)
{
    if (!(radius > 0.0) || !std::isfinite(radius) || !sphereCentre.valid())
        return;
    const double limit = 1.0 - 2.0 * std::clamp(margin, 0.0, 0.45);
    const double tanY = std::tan(fovy * M_PI / 360.0) * limit;
    const double tanX = tanY * std::max(aspect, 1e-3);
    const double halfAngle = std::atan(std::min(tanX, tanY));
    centre = sphereCentre;
    distance = std::clamp(radius / std::sin(halfAngle), kMinDistance, kMaxDistance);
}

double OrbitCamera::unitsPerPixel(double height) const
{
    return height > 0.0 ? 2.0 * distance * std::tan(fovy * M_PI / 360.0) / height : 0.0;
}

QCborMap OrbitCamera::save() const
{
    QCborMap map;
    map.insert(QStringLiteral("centreX"), centre.x());
    map.insert(QStringLiteral("centreY"), centre.y());
    map.insert(QStringLiteral("centreZ"), centre.z());
    map.insert(QStringLiteral("distance"), distance);
    map.insert(QStringLiteral("azimuth"), azimuth);
    map.insert(QStringLiteral("elevation"), elevation);
    return map;
}

bool OrbitCamera::restore(const QCborMap& state)
{
    auto number = [&](const char* key, double& out) {
        const QCborValue v = state.value(QString::fromLatin1(key));
        if (!v.isDouble() && !v.isInteger())
            return false;
        const double d = v.toDouble();
        if (!std::isfinite(d))
            return false;
        out = d;
        return true;
    };
    OrbitCamera next = *this;
    bool any = false;
    any |= number("centreX", next.centre.x());
    any |= number("centreY", next.centre.y());
    any |= number("centreZ", next.centre.z());
    any |= number("distance", next.distance);
    any |= number("azimuth", next.azimuth);
    any |= number("elevation", next.elevation);
    if (!any)
        return false;
    next.distance = std::clamp(next.distance, kMinDistance, kMaxDistance);
    next.elevation = std::clamp(next.elevation, -kMaxElevation, kMaxElevation);
    next.azimuth = std::remainder(next.azimuth, 2.0 * M_PI);
    *this = next;
    return true;
}

}  // namespace kinema
