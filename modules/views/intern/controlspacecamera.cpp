#include "controlspacecamera.h"

#include <QCborValue>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kMinHalfHeight = 1e-6;
constexpr double kMaxHalfHeight = 1e7;
// The plane is drawn without depth testing; the planes only keep it inside clip space.
constexpr double kDepthRange = 1e7;

}  // namespace

osg::Matrixd TopDownCamera::viewMatrix() const
{
    return osg::Matrixd::lookAt(osg::Vec3d(centre.x(), centre.y(), 1.0), osg::Vec3d(centre.x(), centre.y(), 0.0),
                                osg::Vec3d(0.0, 1.0, 0.0));
}

osg::Matrixd TopDownCamera::projection(double aspect) const
{
    const double h = halfHeight, w = halfHeight * std::max(aspect, 1e-3);
    return osg::Matrixd::ortho(-w, w, -h, h, -kDepthRange, kDepthRange);
}

double TopDownCamera::unitsPerPixel(double heightPixels) const
{
    return heightPixels > 0.0 ? 2.0 * halfHeight / heightPixels : 0.0;
}

void TopDownCamera::pan(double dx, double dy, double heightPixels)
{
    const double perPixel = unitsPerPixel(heightPixels);
    centre += osg::Vec2d(-dx * perPixel, dy * perPixel);
}

void TopDownCamera::zoom(double factor, const osg::Vec2d& towards)
{
    const double next = std::clamp(halfHeight * factor, kMinHalfHeight, kMaxHalfHeight);
    centre = towards + (centre - towards) * (next / halfHeight);
    halfHeight = next;
}

void TopDownCamera::frame(const osg::BoundingBox& box, double aspect, double margin)
{
    if (!box.valid())
        return;
    const double free = 1.0 - 2.0 * std::clamp(margin, 0.0, 0.45);
    const double width = std::max(double(box.xMax() - box.xMin()), 1e-9);
    const double height = std::max(double(box.yMax() - box.yMin()), 1e-9);
    centre = osg::Vec2d(0.5 * (box.xMin() + box.xMax()), 0.5 * (box.yMin() + box.yMax()));
    const double fit = std::max(0.5 * height, 0.5 * width / std::max(aspect, 1e-3)) / free;
    halfHeight = std::clamp(fit, kMinHalfHeight, kMaxHalfHeight);
}

QCborMap TopDownCamera::save() const
{
    QCborMap map;
    map.insert(QStringLiteral("centreX"), centre.x());
    map.insert(QStringLiteral("centreY"), centre.y());
    map.insert(QStringLiteral("halfHeight"), halfHeight);
    return map;
}

bool TopDownCamera::restore(const QCborMap& state)
{
    auto number = [&](const char* key, double& out) {
        const QCborValue v = state.value(QString::fromLatin1(key));
        if ((!v.isDouble() && !v.isInteger()) || !std::isfinite(v.toDouble()))
            return false;
        out = v.toDouble();
        return true;
    };
    TopDownCamera next = *this;
    bool any = false;
    any |= number("centreX", next.centre.x());
    any |= number("centreY", next.centre.y());
    any |= number("halfHeight", next.halfHeight);
    if (!any)
        return false;
    next.halfHeight = std::clamp(std::abs(next.halfHeight), kMinHalfHeight, kMaxHalfHeight);
    *this = next;
    return true;
}

bool rayPlane(const osg::Vec3d& nearPoint, const osg::Vec3d& farPoint, const osg::Vec3d& point,
              const osg::Vec3d& normal, osg::Vec3d& hit)
{
    const osg::Vec3d ray = farPoint - nearPoint;
    const double along = ray * normal;
    if (std::abs(along) < 1e-15 * std::max(1.0, ray.length() * normal.length()))
        return false;
    const double t = ((point - nearPoint) * normal) / along;
    hit = nearPoint + ray * t;
    return hit.valid();
}

RecordedPath thinPath(const RecordedPath& path, double tolerance)
{
    const size_t n = std::min(path.times.size(), path.positions.size());
    if (n <= 2)
        return path;
    std::vector<char> keep(n, 0);
    keep.front() = keep.back() = 1;
    // An explicit stack: a long recording must not recurse thousands deep.
    std::vector<std::pair<size_t, size_t>> spans{{0, n - 1}};
    while (!spans.empty()) {
        const auto [a, b] = spans.back();
        spans.pop_back();
        if (b <= a + 1)
            continue;
        const double ta = path.times[a], span = path.times[b] - ta;
        double worst = -1.0;
        size_t worstAt = a;
        for (size_t i = a + 1; i < b; ++i) {
            const double f = span > 0.0 ? (path.times[i] - ta) / span : 0.5;
            const Eigen::Vector3d linear = path.positions[a] + f * (path.positions[b] - path.positions[a]);
            const double d = (path.positions[i] - linear).norm();
            if (d > worst) {
                worst = d;
                worstAt = i;
            }
        }
        if (worst > tolerance) {
            keep[worstAt] = 1;
            spans.push_back({a, worstAt});
            spans.push_back({worstAt, b});
        }
    }
    RecordedPath thinned;
    for (size_t i = 0; i < n; ++i)
        if (keep[i]) {
            thinned.times.push_back(path.times[i]);
            thinned.positions.push_back(path.positions[i]);
        }
    return thinned;
}

}  // namespace kinema
