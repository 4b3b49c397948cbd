#pragma once

#include <views/viewsexport.h>

#include <QCborMap>

#include <osg/BoundingBox>
#include <osg/Matrixd>
#include <osg/Vec3d>

#include <functional>

namespace kinema {

// A turntable camera about a centre, Z up (the scene convention of
// figuregeometry.h): azimuth 0 looks along +Y from the -Y side (the side
// figures face), positive azimuth swings the eye towards +X; elevation lifts
// it. Our own rather than an osgGA manipulator, so the view decides which
// buttons orbit (left click selects) and the state saves as plain numbers.
struct KINEMA_VIEWS_EXPORT OrbitCamera {
    osg::Vec3d centre;
    double distance = 10.0;
    double azimuth = 0.0;    // radians
    double elevation = 0.2;  // radians, kept inside (-85°, 85°)
    double fovy = 30.0;      // degrees

    osg::Vec3d eye() const;
    osg::Matrixd viewMatrix() const;
    osg::Vec3d right() const;  // camera right in the scene
    osg::Vec3d up() const;     // camera up in the scene

    void orbit(double dAzimuth, double dElevation);
    // Moves the centre by a drag of (dx, dy) pixels in a viewport `height`
    // pixels tall, so the point under the cursor follows it.
    void pan(double dx, double dy, double height);
    // Scales the distance by `factor` (< 1 zooms in), moving the centre
    // towards `towards` by the same fraction so that point stays put.
    void zoom(double factor, const osg::Vec3d& towards);

    // Places the centre at the box centre and the distance so the whole box
    // is inside the view of aspect `aspect` (width / height), with `margin`
    // (fraction of the view) left free.
    void frame(const osg::BoundingBox& box, double aspect, double margin = 0.06);
    // Places the centre at `sphereCentre` and the distance so the sphere is
    // inside the view from any angle (the cone of the narrower field of view
    // touches it), `margin` (fraction of the view) left free: a figure framed
    // this way stays in view while it is orbited.
    void frameSphere(const osg::Vec3d& sphereCentre, double radius, double aspect, double margin = 0.06);
    // Scene units one pixel covers at the centre's depth in a viewport
    // `height` pixels tall.
    double unitsPerPixel(double height) const;

    QCborMap save() const;
    // Ignores missing or non-finite values; returns whether anything applied.
    bool restore(const QCborMap& state);
};

}  // namespace kinema
