#include "poseeditorscene.h"

#include <motion/forwardkinematics.h>

#include <osg/BlendFunc>
#include <osg/Camera>
#include <osg/Depth>
#include <osg/Material>
#include <osg/Point>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace kinema {

namespace {

// Drawn sizes in scene units (a figure is about 1.7 tall): the largest are
// the ones every joint had before sizes followed the bones.
constexpr float kMaxSphere = 0.034f;
constexpr float kMinSphere = 0.005f;
constexpr float kSpherePerBone = 0.25f;
constexpr float kMaxBone = 0.022f;
constexpr float kMinBone = 0.0025f;
constexpr float kBonePerLength = 0.09f;
constexpr float kMinRing = 0.05f;
constexpr float kMaxRing = 0.25f;
constexpr float kRingPerBone = 0.7f;
// Bones shorter than this (scene units) are joints stacked on one point, not
// bones: twist and share joints.
constexpr float kStackedBone = 0.012f;
const osg::Vec4 kHoverColour{1.0f, 1.0f, 1.0f, 0.95f};

const osg::Vec4 kAxisColours[3] = {
    {0.95f, 0.33f, 0.33f, 1.0f}, {0.38f, 0.86f, 0.38f, 1.0f}, {0.36f, 0.58f, 1.0f, 1.0f}};
const osg::Vec4 kDisabledRing{0.55f, 0.57f, 0.60f, 0.55f};

osg::Vec3 toOsg(const Eigen::Vector3d& v)
{
    return osg::Vec3(float(v.x()), float(v.y()), float(v.z()));
}

// An arc beyond the joint's limits: the axis hue, darkened and translucent, so
// the reachable part of the ring stands out.
osg::Vec4 shaded(const osg::Vec4& c)
{
    return osg::Vec4(c.r() * 0.35f + 0.12f, c.g() * 0.35f + 0.12f, c.b() * 0.35f + 0.12f, 0.55f);
}

}  // namespace

// --- scene ---

PoseEditorScene::PoseEditorScene() : m_root(new osg::Group), m_figure(new osg::Geode), m_rings(new osg::Group)
{
    buildBackground();
    buildFloor();

    m_figure->setNodeMask(kPoseEditorFigureMask);
    osg::StateSet* figureState = m_figure->getOrCreateStateSet();
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
    material->setShininess(osg::Material::FRONT_AND_BACK, 32.0f);
    figureState->setAttributeAndModes(material.get());
    figureState->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    figureState->setMode(GL_RESCALE_NORMAL, osg::StateAttribute::ON);
    m_root->addChild(m_figure.get());

    // Rings over everything: a joint inside the chest must stay grabbable.
    m_rings->setNodeMask(kPoseEditorRingMask);
    osg::StateSet* ringState = m_rings->getOrCreateStateSet();
    ringState->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ringState->setMode(GL_LINE_SMOOTH, osg::StateAttribute::ON);
    ringState->setMode(GL_BLEND, osg::StateAttribute::ON);
    ringState->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    ringState->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false));
    ringState->setRenderBinDetails(50, "RenderBin");
    for (int a = 0; a < 3; ++a) {
        m_ringGeodes[a] = new osg::Geode;
        m_ringWidths[a] = new osg::LineWidth(3.0f);
        m_ringGeodes[a]->getOrCreateStateSet()->setAttributeAndModes(m_ringWidths[a].get());
        m_rings->addChild(m_ringGeodes[a].get());
    }
    m_rings->setNodeMask(0);
    m_root->addChild(m_rings.get());
    buildHover();
}

void PoseEditorScene::buildHover()
{
    // A unit circle in the screen plane, scaled and moved onto the hovered
    // joint; over everything, so a finger inside the hand shows too.
    constexpr int kSamples = 40;
    osg::ref_ptr<osg::Geometry> circle = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (int k = 0; k < kSamples; ++k) {
        const float a = 2.0f * float(std::numbers::pi) * k / kSamples;
        v->push_back({std::cos(a), std::sin(a), 0.0f});
    }
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(kHoverColour);
    circle->setVertexArray(v.get());
    circle->setColorArray(c.get(), osg::Array::BIND_OVERALL);
    circle->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 0, kSamples));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(circle.get());
    m_hover = new osg::AutoTransform;
    m_hover->setAutoRotateMode(osg::AutoTransform::ROTATE_TO_SCREEN);
    m_hover->addChild(geode.get());
    m_hover->setNodeMask(0);
    osg::StateSet* state = m_hover->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setMode(GL_BLEND, osg::StateAttribute::ON);
    state->setMode(GL_LINE_SMOOTH, osg::StateAttribute::ON);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false));
    state->setAttributeAndModes(new osg::LineWidth(2.0f));
    state->setRenderBinDetails(49, "RenderBin");
    m_root->addChild(m_hover.get());
}

void PoseEditorScene::setHover(int joint, float radius)
{
    if (joint < 0 || joint >= m_jointCount || !(radius > 0.0f)) {
        m_hoverJoint = -1;
        m_hover->setNodeMask(0);
        return;
    }
    m_hoverJoint = joint;
    m_hover->setPosition(osg::Vec3d(m_points[joint]));
    m_hover->setScale(double(radius));
    m_hover->setNodeMask(kPoseEditorHoverMask);
}

void PoseEditorScene::computeSizes(const Skeleton& skeleton, double scale)
{
    const int points = skeleton.pointCount();
    const int joints = skeleton.jointCount();
    // Per point: the shortest real bone touching it, and per joint the
    // longest bone hanging from it.
    std::vector<float> shortest(points, std::numeric_limits<float>::infinity());
    std::vector<float> longestChild(joints, 0.0f);
    std::vector<float> incoming(points, 0.0f);
    auto bone = [&](int parent, int child, const Eigen::Vector3d& offset) {
        const float length = float(offset.norm() * scale);
        incoming[child] = length;
        if (parent < 0 || length < kStackedBone)
            return;
        shortest[parent] = std::min(shortest[parent], length);
        shortest[child] = std::min(shortest[child], length);
        longestChild[parent] = std::max(longestChild[parent], length);
    };
    for (int j = 0; j < joints; ++j)
        bone(skeleton.joint(j).parent, j, skeleton.joint(j).offset);
    for (int e = 0; e < skeleton.endSiteCount(); ++e)
        bone(skeleton.endSites()[e].parent, joints + e, skeleton.endSites()[e].offset);

    m_sizes.sphereRadius.assign(points, kMaxSphere);
    m_sizes.boneRadius.assign(points, kMaxBone);
    m_naturalRings.assign(joints, kMaxRing);
    for (int p = 0; p < points; ++p) {
        const int parent = p < joints ? skeleton.joint(p).parent : skeleton.endSites()[p - joints].parent;
        if (std::isfinite(shortest[p]))
            m_sizes.sphereRadius[p] = std::clamp(kSpherePerBone * shortest[p], kMinSphere, kMaxSphere);
        else if (parent >= 0)
            // Stacked on its parent (parents come first): the parent's size.
            m_sizes.sphereRadius[p] = m_sizes.sphereRadius[parent];
        if (p >= joints)
            m_sizes.sphereRadius[p] *= 0.6f;  // end sites are tips, not joints
        if (p < joints) {
            // Tubes thin with their bone; the longest child bone sets them.
            const float length = longestChild[p] > 0.0f ? longestChild[p] : incoming[p];
            m_sizes.boneRadius[p] = std::clamp(kBonePerLength * length, kMinBone, kMaxBone);
            const float moved = longestChild[p] > 0.0f ? longestChild[p] : 0.5f * incoming[p];
            m_naturalRings[p] = moved > 0.0f ? std::clamp(kRingPerBone * moved, kMinRing, kMaxRing) : kMaxRing;
        }
    }
}

float PoseEditorScene::sphereRadius(int point) const
{
    return point >= 0 && point < int(m_sizes.sphereRadius.size()) ? m_sizes.sphereRadius[point] : kMaxSphere;
}

float PoseEditorScene::naturalRingRadius(int joint) const
{
    return joint >= 0 && joint < int(m_naturalRings.size()) ? m_naturalRings[joint] : kMaxRing;
}

osg::BoundingSphere PoseEditorScene::boundingSphere() const
{
    if (m_points.empty())
        return osg::BoundingSphere();
    osg::BoundingBox box;
    for (const osg::Vec3& p : m_points)
        box.expandBy(p);
    const osg::Vec3 centre = box.center();
    float radius = 0.0f;
    for (size_t p = 0; p < m_points.size(); ++p)
        radius = std::max(radius, (m_points[p] - centre).length() + sphereRadius(int(p)));
    return osg::BoundingSphere(centre, std::max(radius, kMaxSphere));
}

void PoseEditorScene::buildBackground()
{
    // A vertical gradient behind everything, as the other 3D views have: a
    // flat colour makes the figure float.
    osg::ref_ptr<osg::Camera> hud = new osg::Camera;
    hud->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    hud->setProjectionMatrixAsOrtho2D(0.0, 1.0, 0.0, 1.0);
    hud->setViewMatrix(osg::Matrix::identity());
    hud->setClearMask(0);
    hud->setRenderOrder(osg::Camera::NESTED_RENDER);
    hud->setAllowEventFocus(false);
    hud->setNodeMask(kPoseEditorBackgroundMask);
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->push_back({0.0f, 0.0f, 0.0f});
    v->push_back({1.0f, 0.0f, 0.0f});
    v->push_back({1.0f, 1.0f, 0.0f});
    v->push_back({0.0f, 1.0f, 0.0f});
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(figure::colour::kBackground);
    c->push_back(figure::colour::kBackground);
    c->push_back(figure::colour::kBackgroundTop);
    c->push_back(figure::colour::kBackgroundTop);
    quad->setVertexArray(v.get());
    quad->setColorArray(c.get(), osg::Array::BIND_PER_VERTEX);
    quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(quad.get());
    hud->addChild(geode.get());
    osg::StateSet* state = hud->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0.0, 1.0, false));
    state->setRenderBinDetails(-100, "RenderBin");
    m_root->addChild(hud.get());
}

void PoseEditorScene::buildFloor()
{
    // A round floor that fades into the background: no hard edge to read as
    // the end of the world. Grid lines every 0.25 (about a foot), brighter
    // every metre-ish, the axes brightest.
    constexpr float kRadius = 5.0f;
    constexpr float kStep = 0.25f;
    constexpr int kRim = 64;
    osg::ref_ptr<osg::Geode> floor = new osg::Geode;
    floor->setNodeMask(kPoseEditorFloorMask);
    {
        osg::ref_ptr<osg::Geometry> plate = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
        const float z = -0.002f;
        const osg::Vec4 centre(0.19f, 0.20f, 0.23f, 1.0f);
        v->push_back({0.0f, 0.0f, z});
        c->push_back(centre);
        for (int k = 0; k <= kRim; ++k) {
            const float a = 2.0f * float(std::numbers::pi) * k / kRim;
            v->push_back({kRadius * std::cos(a), kRadius * std::sin(a), z});
            c->push_back(osg::Vec4(centre.r(), centre.g(), centre.b(), 0.0f));
        }
        plate->setVertexArray(v.get());
        plate->setColorArray(c.get(), osg::Array::BIND_PER_VERTEX);
        plate->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, GLsizei(v->size())));
        floor->addDrawable(plate.get());
    }
    osg::ref_ptr<osg::Geometry> grid = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    const int n = int(std::lround(kRadius / kStep)) - 1;
    for (int i = -n; i <= n; ++i) {
        const float t = i * kStep;
        const float half = std::sqrt(std::max(0.0f, kRadius * kRadius - t * t));
        osg::Vec4 colour = i == 0       ? osg::Vec4(0.50f, 0.52f, 0.56f, 1.0f)
                           : i % 4 == 0 ? figure::colour::kGridMajor
                                        : figure::colour::kGrid;
        osg::Vec4 faded = colour;
        faded.a() = 0.0f;
        colour.a() = 1.0f - std::abs(t) / kRadius;
        for (int axis = 0; axis < 2; ++axis) {
            // Two segments per line, opaque in the middle, clear at the rim.
            const osg::Vec3 ends[3] = {axis == 0 ? osg::Vec3(t, -half, 0.0f) : osg::Vec3(-half, t, 0.0f),
                                       axis == 0 ? osg::Vec3(t, 0.0f, 0.0f) : osg::Vec3(0.0f, t, 0.0f),
                                       axis == 0 ? osg::Vec3(t, half, 0.0f) : osg::Vec3(half, t, 0.0f)};
            v->push_back(ends[0]);
            v->push_back(ends[1]);
            v->push_back(ends[1]);
            v->push_back(ends[2]);
            c->push_back(faded);
            c->push_back(colour);
            c->push_back(colour);
            c->push_back(faded);
        }
    }
    grid->setVertexArray(v.get());
    grid->setColorArray(c.get(), osg::Array::BIND_PER_VERTEX);
    grid->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, GLsizei(v->size())));
    floor->addDrawable(grid.get());

    osg::StateSet* state = floor->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setMode(GL_BLEND, osg::StateAttribute::ON);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    // Drawn before the figure and without writing depth, so a foot that dips
    // below the floor still shows through it: the user sees the penetration.
    state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
    state->setRenderBinDetails(-1, "RenderBin");
    state->setAttributeAndModes(new osg::LineWidth(1.0f));
    m_root->addChild(floor.get());
}

void PoseEditorScene::setPose(const Motion& motion, const Ground& ground, int frame, int highlight)
{
    const Skeleton& skeleton = motion.skeleton();
    if (frame < 0 || frame >= motion.frameCount() || skeleton.jointCount() == 0) {
        clearPose();
        return;
    }
    m_topology = figure::figureTopology(skeleton);
    m_jointCount = skeleton.jointCount();
    m_parentOfPoint.resize(skeleton.pointCount());
    for (int j = 0; j < m_jointCount; ++j)
        m_parentOfPoint[j] = j;
    for (int e = 0; e < skeleton.endSiteCount(); ++e)
        m_parentOfPoint[m_jointCount + e] = skeleton.endSites()[e].parent;

    std::vector<Eigen::Vector3d> clipPoints(skeleton.pointCount());
    m_globals.resize(m_jointCount);
    forwardKinematics(skeleton, motion.frameRotations(frame), motion.frameTranslations(frame), clipPoints, m_globals);
    const figure::SceneSpace space = figure::SceneSpace::forClip(skeleton, ground);
    m_axes = space.axes;
    figure::placePoints(clipPoints, space, figure::FigureAlignment::InPlace, m_topology, m_points);

    computeSizes(skeleton, space.scale);
    figure::FigureSolid solid = figure::makeFigureSolid(m_topology, m_points, figure::FigureStyle{}, m_sizes, highlight,
                                                        figure::colour::kPicked);
    if (m_hoverJoint >= m_jointCount)
        setHover(-1, 0.0f);
    else if (m_hoverJoint >= 0)
        m_hover->setPosition(osg::Vec3d(m_points[m_hoverJoint]));
    m_pointOfVertex = std::move(solid.pointOfVertex);
    m_figure->removeDrawables(0, m_figure->getNumDrawables());
    m_figure->addDrawable(solid.geometry.get());
}

void PoseEditorScene::clearPose()
{
    m_points.clear();
    m_globals.clear();
    m_pointOfVertex.clear();
    m_jointCount = 0;
    m_figure->removeDrawables(0, m_figure->getNumDrawables());
    hideRings();
    setHover(-1, 0.0f);
}

osg::Vec3 PoseEditorScene::pointPosition(int point) const
{
    return point >= 0 && point < int(m_points.size()) ? m_points[point] : osg::Vec3();
}

osg::Vec3 PoseEditorScene::jointAxis(int joint, int axis) const
{
    if (joint < 0 || joint >= int(m_globals.size()) || axis < 0 || axis > 2)
        return osg::Vec3(axis == 0, axis == 1, axis == 2);
    // FigureAlignment::InPlace only translates, so scene directions are the
    // clip's through SceneSpace's axes.
    osg::Vec3 d = toOsg(m_axes * (m_globals[joint].toRotationMatrix().col(axis)));
    d.normalize();
    return d;
}

osg::Vec3 PoseEditorScene::facing() const
{
    auto across = [&](int l, int r) {
        if (l < 0 || r < 0 || l >= int(m_points.size()) || r >= int(m_points.size()))
            return osg::Vec3();
        osg::Vec3 d = m_points[l] - m_points[r];
        d.z() = 0.0f;
        return d;
    };
    osg::Vec3 d = across(m_topology.leftHip, m_topology.rightHip);
    if (d.length2() < 1e-8f)
        d = across(m_topology.leftShoulder, m_topology.rightShoulder);
    if (d.length2() < 1e-8f)
        return osg::Vec3(0.0f, -1.0f, 0.0f);
    osg::Vec3 forward = d ^ osg::Vec3(0.0f, 0.0f, 1.0f);
    forward.normalize();
    return forward;
}

float PoseEditorScene::figureTop() const
{
    float top = 0.0f;
    for (const osg::Vec3& p : m_points)
        top = std::max(top, p.z());
    return top;
}

int PoseEditorScene::jointOfHit(const osgUtil::LineSegmentIntersector::Intersection& hit) const
{
    if (m_figure->getNumDrawables() == 0 || hit.drawable.get() != m_figure->getDrawable(0))
        return -1;
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(hit.drawable->asGeometry()->getVertexArray());
    if (!vertices)
        return -1;
    const osg::Vec3 local = hit.getLocalIntersectPoint();
    int best = -1;
    float bestDistance = 0.0f;
    for (unsigned index : hit.indexList) {
        if (index >= vertices->size() || index >= m_pointOfVertex.size())
            continue;
        const float d = ((*vertices)[index] - local).length2();
        if (best < 0 || d < bestDistance) {
            best = int(index);
            bestDistance = d;
        }
    }
    if (best < 0)
        return -1;
    const int point = m_pointOfVertex[best];
    return point >= 0 && point < int(m_parentOfPoint.size()) ? m_parentOfPoint[point] : -1;
}

osg::Vec3 PoseEditorScene::ringPoint(int axis, double angle) const
{
    // Ring a spans the other two local axes: X rotates Y toward Z, Y rotates
    // Z toward X, Z rotates X toward Y (right-handed, positive angles).
    const osg::Vec3 u = jointAxis(m_ringJoint, (axis + 1) % 3);
    const osg::Vec3 v = jointAxis(m_ringJoint, (axis + 2) % 3);
    const osg::Vec3 centre = pointPosition(m_ringJoint);
    return centre + (u * float(std::cos(angle)) + v * float(std::sin(angle))) * m_ringRadius;
}

void PoseEditorScene::setRings(int joint, float radius, const RingLimits& outside, bool enabled, int hoveredAxis)
{
    if (joint < 0 || joint >= m_jointCount) {
        hideRings();
        return;
    }
    m_ringJoint = joint;
    m_ringRadius = radius;
    for (int a = 0; a < 3; ++a) {
        osg::ref_ptr<osg::Geometry> ring = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
        const osg::Vec4 base = enabled ? kAxisColours[a] : kDisabledRing;
        for (int k = 0; k < kRingSamples; ++k) {
            v->push_back(ringPoint(a, 2.0 * std::numbers::pi * k / kRingSamples));
            const bool out = k < int(outside[a].size()) && outside[a][k];
            c->push_back(enabled && out ? shaded(base) : base);
        }
        ring->setVertexArray(v.get());
        ring->setColorArray(c.get(), osg::Array::BIND_PER_VERTEX);
        ring->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 0, kRingSamples));
        m_ringGeodes[a]->removeDrawables(0, m_ringGeodes[a]->getNumDrawables());
        m_ringGeodes[a]->addDrawable(ring.get());
        m_ringWidths[a]->setWidth((a == hoveredAxis && enabled ? 5.0f : 3.0f) * m_pixelRatio);
    }
    m_rings->setNodeMask(kPoseEditorRingMask);
}

void PoseEditorScene::hideRings()
{
    m_ringJoint = -1;
    m_rings->setNodeMask(0);
}

}  // namespace kinema
