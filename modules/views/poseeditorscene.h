#pragma once

// The 3D content of the pose editor: one large lit figure, the floor grid,
// and three rotation rings around the picked joint. Kept apart from the
// widget so the view's code is about interaction, and this about geometry.

#include <views/figuregeometry.h>

#include <motion/jointlimits.h>
#include <motion/motion.h>
#include <views/viewsexport.h>

#include <Eigen/Geometry>

#include <osg/AutoTransform>
#include <osg/BoundingSphere>
#include <osg/Geode>
#include <osg/Group>
#include <osg/LineWidth>
#include <osg/Matrix>
#include <osg/ref_ptr>

#include <array>
#include <vector>

namespace kinema {

// Node masks, so picking sees only the figure.
inline constexpr unsigned kPoseEditorFigureMask = 0x1;
inline constexpr unsigned kPoseEditorRingMask = 0x2;
inline constexpr unsigned kPoseEditorFloorMask = 0x4;
inline constexpr unsigned kPoseEditorBackgroundMask = 0x8;
inline constexpr unsigned kPoseEditorHoverMask = 0x10;

class KINEMA_VIEWS_EXPORT PoseEditorScene {
public:
    PoseEditorScene();

    osg::Group* root() const { return m_root.get(); }

    // The figure of `frame` of `motion`, placed in place over the origin (the
    // floor at z = 0 is the clip's ground). `highlight` is a joint to draw in
    // the picked colour, or -1.
    void setPose(const Motion& motion, const Ground& ground, int frame, int highlight);
    void clearPose();
    bool hasPose() const { return !m_points.empty(); }
    int jointCount() const { return m_jointCount; }

    // Scene position of a joint (or end site: point index) of the shown pose.
    osg::Vec3 pointPosition(int point) const;
    // Unit scene direction of joint `joint`'s local axis `axis` (0 = X) at the
    // shown pose: the world axis a rotation offset about that local axis turns
    // about.
    osg::Vec3 jointAxis(int joint, int axis) const;
    // The heading the figure faces (horizontal unit vector), for a camera in
    // front of it.
    osg::Vec3 facing() const;
    // Height of the figure's top above the floor.
    float figureTop() const;
    // A sphere holding every joint and end site of the shown pose with the
    // spheres drawn on them: what the camera frames.
    osg::BoundingSphere boundingSphere() const;

    // Drawn sizes follow the bones, so a hand's fingers stay apart while a
    // hip stays easy to see: a joint's sphere is a fraction of its shortest
    // adjacent bone (bones of about zero length, the twist and share joints
    // of iClone rigs, do not count), clamped.
    float sphereRadius(int point) const;
    // The rotation rings' size for `joint` in scene units: in proportion to
    // the bone it moves (its longest child bone), clamped, so a finger's
    // rings hug the finger and a hip's do not cover the chest.
    float naturalRingRadius(int joint) const;

    // The joint a pick on the figure hit, or -1 (end sites map to the joint they
    // hang from).
    int jointOfHit(const osgUtil::LineSegmentIntersector::Intersection& hit) const;

    // Rings about joint `joint`'s three local axes, `radius` scene units.
    // outside[a][k] marks sample k (of kRingSamples, at angle 2 pi k / n from
    // now) of ring a as leaving the joint's limits; those arcs are shaded.
    static constexpr int kRingSamples = 96;
    using RingLimits = std::array<std::vector<bool>, 3>;
    void setRings(int joint, float radius, const RingLimits& outside, bool enabled, int hoveredAxis);
    void hideRings();

    // A circle facing the camera around `joint` (or -1: none), `radius` scene
    // units, drawn over everything: the joint a click would pick.
    void setHover(int joint, float radius);
    int hoverJoint() const { return m_hoverJoint; }
    // Line widths are in device pixels: the view's device pixel ratio keeps
    // the rings as thick on a high-DPI screen.
    void setPixelRatio(float ratio) { m_pixelRatio = ratio > 0.0f ? ratio : 1.0f; }
    bool ringsShown() const { return m_ringJoint >= 0; }
    int ringJoint() const { return m_ringJoint; }
    float ringRadius() const { return m_ringRadius; }
    // A ring's point at `angle` radians from its reference (angle 0), where
    // rotating by +angle about the axis takes the reference point.
    osg::Vec3 ringPoint(int axis, double angle) const;

private:
    void buildBackground();
    void buildFloor();
    void buildHover();
    void computeSizes(const Skeleton& skeleton, double scale);

    osg::ref_ptr<osg::Group> m_root;
    osg::ref_ptr<osg::Geode> m_figure;
    osg::ref_ptr<osg::Group> m_rings;
    std::array<osg::ref_ptr<osg::Geode>, 3> m_ringGeodes;
    std::array<osg::ref_ptr<osg::LineWidth>, 3> m_ringWidths;

    figure::FigureTopology m_topology;
    std::vector<int> m_parentOfPoint;  // per point: its joint (end sites: their parent)
    int m_jointCount = 0;
    std::vector<osg::Vec3> m_points;
    std::vector<Eigen::Quaterniond> m_globals;
    Eigen::Matrix3d m_axes = Eigen::Matrix3d::Identity();
    std::vector<int> m_pointOfVertex;
    figure::FigureSizes m_sizes;
    std::vector<float> m_naturalRings;  // per joint, naturalRingRadius()
    osg::ref_ptr<osg::AutoTransform> m_hover;
    int m_hoverJoint = -1;
    int m_ringJoint = -1;
    float m_ringRadius = 0.2f;
    float m_pixelRatio = 1.0f;
};

}  // namespace kinema
