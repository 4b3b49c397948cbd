#pragma once

#include <QCborMap>

#include <osg/BoundingBox>
#include <osg/Matrixd>
#include <osg/Vec2d>
#include <osg/Vec3d>

#include <Eigen/Core>

#include <vector>

namespace kinema {

// The camera of a 2D control space: straight down on the plane z = 0,
// orthographic, +X right and +Y up on screen. `halfHeight` is half the
// plane's visible height.
struct TopDownCamera {
    osg::Vec2d centre;
    double halfHeight = 1.0;

    osg::Matrixd viewMatrix() const;
    osg::Matrixd projection(double aspect) const;
    double unitsPerPixel(double heightPixels) const;
    // Moves the plane with a drag of (dx, dy) logical pixels.
    void pan(double dx, double dy, double heightPixels);
    // Scales the visible height by `factor`, keeping `towards` where it is on screen.
    void zoom(double factor, const osg::Vec2d& towards);
    // Shows the box's x and y range with `margin` (fraction of the view) free.
    void frame(const osg::BoundingBox& box, double aspect, double margin);

    QCborMap save() const;
    bool restore(const QCborMap& state);  // ignores missing or non-finite values
};

// Where a ray from `nearPoint` to `farPoint` meets the plane through `point`
// with normal `normal`; false when it runs along the plane.
bool rayPlane(const osg::Vec3d& nearPoint, const osg::Vec3d& farPoint, const osg::Vec3d& point,
              const osg::Vec3d& normal, osg::Vec3d& hit);

// A recorded cursor path thinned for a cursor track: keys whose removal
// moves no point of the path (linear in time between the kept keys) by
// more than `tolerance` go (Douglas-Peucker on time-parametrised positions,
// so the timing survives with the shape). The first and last key stay.
struct RecordedPath {
    std::vector<double> times;
    std::vector<Eigen::Vector3d> positions;
};
RecordedPath thinPath(const RecordedPath& path, double tolerance);

}  // namespace kinema
