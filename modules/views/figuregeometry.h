#pragma once

// Skeleton figures for the 3D views (timeline, pose editor): where a pose's
// points go in the scene and how they become OSG geometry. Shared so every
// view draws the same figure in the same colours.
//
// Scene conventions (every 3D view uses them, so cameras and picking agree):
//   - Z is up, the floor is z = 0, a figure is about kFigureHeight (1.7) tall
//     whatever the clip's units and up axis (SceneSpace maps them);
//   - the space is right-handed, so a figure's left stays its left;
//   - a figure "facing the viewer" faces -Y, i.e. a camera at -Y looking +Y.
//
// Points are those of forwardKinematics(): the skeleton's joints, then its end
// sites (Skeleton::pointCount()). In lines geometry vertex i of a figure is
// point i. OSG's LineSegmentIntersector hits triangles only (it skips
// GL_LINES and GL_POINTS), so pick on the solid figure, whose
// FigureSolid::pointOfVertex maps a hit's vertex (pointAtIntersection) to the
// joint; or project points to the screen (OsgViewport::projectToWidget) and
// test distances, as the timeline does.
//
// Typical use, one figure (pose editor):
//   FigureTopology topo = figureTopology(motion.skeleton());
//   SceneSpace space = SceneSpace::forClip(motion.skeleton(), clip.ground);
//   std::vector<osg::Vec3> pts = figurePoints(motion, frame, space, FigureAlignment::InPlace);
//   auto geode = makeFigureLines(topo, pts, FigureStyle{});      // bones + joints, cheap
//   auto solid = makeFigureSolid(topo, pts, FigureStyle{});      // lit capsules, for one big figure
//   ... on edit: updateFigureLines(geode, pts) / rebuild the solid.
// Many figures (timeline): FigureBatch appends figures into shared arrays so a
// chunk of figures is one Geometry (draw calls stay few, culling still works).

#include <motion/forwardkinematics.h>
#include <motion/motion.h>
#include <views/viewsexport.h>

#include <Eigen/Core>

#include <osg/Array>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/PrimitiveSet>
#include <osg/ref_ptr>
#include <osgUtil/LineSegmentIntersector>

#include <span>
#include <utility>
#include <vector>

namespace kinema::figure {

inline constexpr float kFigureHeight = 1.7f;

// A clip's world space to scene space: the clip's up axis (Ground) becomes +Z,
// its floor z = 0, and its skeleton is scaled to about kFigureHeight.
struct KINEMA_VIEWS_EXPORT SceneSpace {
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows: scene X, Y, Z in clip coordinates
    double scale = 1.0;
    double floor = 0.0;  // clip floor height along up (Ground::floorHeight)

    static SceneSpace forClip(const Skeleton& skeleton, const Ground& ground);
    osg::Vec3 map(const Eigen::Vector3d& clipPoint) const;
    Eigen::Vector3d unmapDirection(const osg::Vec3& sceneDirection) const;  // scene -> clip, no scale
};

// Bones and body sides of a skeleton, computed once per skeleton.
struct FigureTopology {
    int pointCount = 0;  // joints + end sites
    int jointCount = 0;
    std::vector<std::pair<int, int>> bones;  // point index pairs (parent, child)
    std::vector<signed char> side;           // per point: -1 left, +1 right, 0 centre
    int leftHip = -1, rightHip = -1;         // point indices used for the heading
    int leftShoulder = -1, rightShoulder = -1;
};
KINEMA_VIEWS_EXPORT FigureTopology figureTopology(const Skeleton& skeleton);

// How a figure is placed.
enum class FigureAlignment {
    World,          // where the clip has it (root travel and heading kept)
    InPlace,        // root moved over the origin horizontally; height kept
    InPlaceFacing,  // InPlace and turned about Z so the hips face -Y (the viewer)
};

// Scene points of one frame (FK), placed by `alignment`. `out` is resized to
// the skeleton's point count.
KINEMA_VIEWS_EXPORT void figurePoints(const Motion& motion, int frame, const SceneSpace& space,
                                      FigureAlignment alignment, const FigureTopology& topology,
                                      std::vector<osg::Vec3>& out);
KINEMA_VIEWS_EXPORT std::vector<osg::Vec3> figurePoints(const Motion& motion, int frame, const SceneSpace& space,
                                                        FigureAlignment alignment, const FigureTopology& topology);
// Same from clip-space points already computed (e.g. forwardKinematicsRange).
KINEMA_VIEWS_EXPORT void placePoints(std::span<const Eigen::Vector3d> clipPoints, const SceneSpace& space,
                                     FigureAlignment alignment, const FigureTopology& topology,
                                     std::vector<osg::Vec3>& out);

// The palette of the 3D views: one place, so views agree on what a colour means.
namespace colour {
inline const osg::Vec4 kBackgroundTop{0.20f, 0.22f, 0.25f, 1.0f};
inline const osg::Vec4 kBackground{0.13f, 0.14f, 0.16f, 1.0f};
inline const osg::Vec4 kGrid{0.30f, 0.32f, 0.35f, 1.0f};
inline const osg::Vec4 kGridMajor{0.40f, 0.42f, 0.46f, 1.0f};
inline const osg::Vec4 kFigure{0.80f, 0.82f, 0.85f, 1.0f};       // centre bones, idle
inline const osg::Vec4 kFigureLeft{0.55f, 0.72f, 0.95f, 1.0f};   // left limbs (blue)
inline const osg::Vec4 kFigureRight{0.95f, 0.62f, 0.45f, 1.0f};  // right limbs (orange)
inline const osg::Vec4 kChosen{1.00f, 0.84f, 0.20f, 1.0f};       // the key pose being edited (gold)
inline const osg::Vec4 kSelected{0.30f, 0.90f, 0.55f, 1.0f};     // similar / selected key poses (green)
inline const osg::Vec4 kPlayhead{0.95f, 0.30f, 0.35f, 1.0f};     // the figure at the current frame (red)
inline const osg::Vec4 kPicked{1.00f, 0.25f, 0.85f, 1.0f};       // a picked joint (magenta)
inline const osg::Vec4 kBarEnd{0.95f, 0.25f, 0.25f, 1.0f};       // interval bar handles (the timeline paper's red points)
}  // namespace colour

struct KINEMA_VIEWS_EXPORT FigureStyle {
    // Left/right/centre tints; `tint`, when its alpha is > 0, replaces them all
    // by shades of one colour (highlights), keeping the sides distinguishable.
    osg::Vec4 centre = colour::kFigure;
    osg::Vec4 left = colour::kFigureLeft;
    osg::Vec4 right = colour::kFigureRight;
    osg::Vec4 tint{0, 0, 0, 0};
    float lineWidth = 2.5f;     // pixels (lines geometry)
    float pointSize = 5.0f;     // pixels (lines geometry)
    float boneRadius = 0.025f;  // scene units (solid geometry)
    float jointRadius = 0.04f;
    osg::Vec4 colourOf(int side) const;  // what a point of that side is drawn in
};

// Per-point colours of a figure in `style` (the colour array of lines geometry).
KINEMA_VIEWS_EXPORT void figureColours(const FigureTopology& topology, const FigureStyle& style, osg::Vec4Array& out,
                                       unsigned first = 0);

// Several figures in one vertex array: bones as GL_LINES (indexed), joints as
// GL_POINTS. Figure k occupies vertices [k * pointCount, (k + 1) * pointCount).
class KINEMA_VIEWS_EXPORT FigureBatch {
public:
    explicit FigureBatch(const FigureTopology& topology);

    // Appends a figure; returns its slot.
    int add(std::span<const osg::Vec3> points, const FigureStyle& style);
    // Replaces a figure's points / colours in place (marks the arrays dirty, so
    // only this chunk's buffer is uploaded again).
    void setPoints(int slot, std::span<const osg::Vec3> points);
    void setStyle(int slot, const FigureStyle& style);
    int size() const { return m_count; }

    // Two drawables on shared arrays: bones (lines) and joints (points). Their
    // state (line width, point size) is the caller's; see figureStateSet().
    osg::Geometry* bones() const { return m_bones.get(); }
    osg::Geometry* joints() const { return m_joints.get(); }
    // Slot and point of a vertex index of either drawable.
    std::pair<int, int> slotAndPoint(unsigned vertex) const;

private:
    const FigureTopology& m_topology;
    int m_count = 0;
    osg::ref_ptr<osg::Vec3Array> m_vertices;
    osg::ref_ptr<osg::Vec4Array> m_colours;
    osg::ref_ptr<osg::DrawElementsUInt> m_lines;
    osg::ref_ptr<osg::DrawArrays> m_points;
    osg::ref_ptr<osg::Geometry> m_bones, m_joints;
};

// State for lines figures: unlit, smooth wide lines and round points, depth
// tested. Share one per view (state sorting groups drawables by it).
KINEMA_VIEWS_EXPORT osg::ref_ptr<osg::StateSet> figureLineState(float lineWidth, float pointSize);

// One figure as lines and points (a Geode with the bones and joints drawables,
// state included). Vertex i of both is point i.
KINEMA_VIEWS_EXPORT osg::ref_ptr<osg::Geode>
makeFigureLines(const FigureTopology& topology, std::span<const osg::Vec3> points, const FigureStyle& style);
KINEMA_VIEWS_EXPORT void updateFigureLines(osg::Geode* figure, std::span<const osg::Vec3> points);
KINEMA_VIEWS_EXPORT void updateFigureColours(osg::Geode* figure, const FigureTopology& topology,
                                             const FigureStyle& style);

// One figure as a lit solid: a tapered capsule per bone and a sphere per joint
// in one Geometry (a few thousand triangles: for one large figure, not 500).
// The vertex -> point table lets a pick name the joint: pointOfVertex[v].
struct FigureSolid {
    osg::ref_ptr<osg::Geometry> geometry;
    std::vector<int> pointOfVertex;
};
KINEMA_VIEWS_EXPORT FigureSolid makeFigureSolid(const FigureTopology& topology, std::span<const osg::Vec3> points,
                                                const FigureStyle& style, int highlightPoint = -1,
                                                const osg::Vec4& highlight = colour::kPicked);
// Sizes per point instead of the style's two radii, for a rig whose bones
// differ by an order of magnitude (fingers beside a thigh): sphereRadius[p]
// is point p's sphere, boneRadius[p] the radius at p of the bones hanging
// from p (thinning to 0.6 of it at the child). Both have topology.pointCount
// entries.
struct FigureSizes {
    std::vector<float> sphereRadius;
    std::vector<float> boneRadius;
};
KINEMA_VIEWS_EXPORT FigureSolid makeFigureSolid(const FigureTopology& topology, std::span<const osg::Vec3> points,
                                                const FigureStyle& style, const FigureSizes& sizes,
                                                int highlightPoint = -1, const osg::Vec4& highlight = colour::kPicked);

// The vertex of the hit triangle nearest the hit point, or -1: for a
// FigureSolid, pointOfVertex[result] is the joint.
KINEMA_VIEWS_EXPORT int pointAtIntersection(const osgUtil::LineSegmentIntersector::Intersection& hit);

}  // namespace kinema::figure
