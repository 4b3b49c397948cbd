#include "figuregeometry.h"

#include <osg/BlendFunc>
#include <osg/LineWidth>
#include <osg/Point>

#include <algorithm>
#include <cmath>

namespace kinema::figure {

SceneSpace SceneSpace::forClip(const Skeleton& skeleton, const Ground& ground)
{
    SceneSpace space;
    const int u = std::clamp(ground.upAxis, 0, 2);
    const double s = ground.upSign < 0.0 ? -1.0 : 1.0;
    // Scene X, Y, Z = the clip's axes in cyclic order after up, with one
    // horizontal axis flipped along with up so the frame stays right-handed
    // (a mirrored figure would swap its left and right).
    space.axes.setZero();
    space.axes(0, (u + 1) % 3) = 1.0;
    space.axes(1, (u + 2) % 3) = s;
    space.axes(2, u) = s;
    const double height = skeleton.height();
    space.scale = height > 1e-9 && std::isfinite(height) ? kFigureHeight / height : 1.0;
    space.floor = std::isfinite(ground.floorHeight) ? ground.floorHeight : 0.0;
    return space;
}

osg::Vec3 SceneSpace::map(const Eigen::Vector3d& clipPoint) const
{
    Eigen::Vector3d p = axes * clipPoint;
    p.z() -= floor;
    p *= scale;
    return osg::Vec3(float(p.x()), float(p.y()), float(p.z()));
}

Eigen::Vector3d SceneSpace::unmapDirection(const osg::Vec3& d) const
{
    return axes.transpose() * Eigen::Vector3d(d.x(), d.y(), d.z());
}

namespace {

signed char sideOfRole(const Skeleton& skeleton, int joint)
{
    using R = JointRole;
    static constexpr R kLeft[] = {R::LeftShoulder, R::LeftElbow, R::LeftHand, R::LeftHip,
                                  R::LeftKnee,     R::LeftFoot,  R::LeftToe};
    static constexpr R kRight[] = {R::RightShoulder, R::RightElbow, R::RightHand, R::RightHip,
                                   R::RightKnee,     R::RightFoot,  R::RightToe};
    // A joint belongs to a side when it or an ancestor is a side's role joint
    // (the clavicle above the shoulder role stays centre: it reads as torso).
    for (int j = joint; j >= 0; j = skeleton.joint(j).parent) {
        for (R r : kLeft)
            if (skeleton.roleJoint(r) == j)
                return -1;
        for (R r : kRight)
            if (skeleton.roleJoint(r) == j)
                return 1;
    }
    return 0;
}

}  // namespace

FigureTopology figureTopology(const Skeleton& skeleton)
{
    FigureTopology t;
    t.jointCount = skeleton.jointCount();
    t.pointCount = skeleton.pointCount();
    t.side.resize(t.pointCount, 0);
    for (int j = 0; j < t.jointCount; ++j) {
        t.side[j] = sideOfRole(skeleton, j);
        const int parent = skeleton.joint(j).parent;
        if (parent >= 0)
            t.bones.emplace_back(parent, j);
    }
    for (int e = 0; e < skeleton.endSiteCount(); ++e) {
        const int parent = skeleton.endSites()[e].parent;
        const int point = t.jointCount + e;
        t.side[point] = parent >= 0 ? t.side[parent] : 0;
        if (parent >= 0)
            t.bones.emplace_back(parent, point);
    }
    t.leftHip = skeleton.roleJoint(JointRole::LeftHip);
    t.rightHip = skeleton.roleJoint(JointRole::RightHip);
    t.leftShoulder = skeleton.roleJoint(JointRole::LeftShoulder);
    t.rightShoulder = skeleton.roleJoint(JointRole::RightShoulder);
    return t;
}

void placePoints(std::span<const Eigen::Vector3d> clipPoints, const SceneSpace& space, FigureAlignment alignment,
                 const FigureTopology& topology, std::vector<osg::Vec3>& out)
{
    out.resize(clipPoints.size());
    for (size_t i = 0; i < clipPoints.size(); ++i)
        out[i] = space.map(clipPoints[i]);
    if (alignment == FigureAlignment::World || out.empty())
        return;
    const osg::Vec3 root(out[0].x(), out[0].y(), 0.0f);
    for (osg::Vec3& p : out)
        p -= root;
    if (alignment != FigureAlignment::InPlaceFacing)
        return;
    auto across = [&](int l, int r) -> osg::Vec3 {
        if (l < 0 || r < 0 || l >= int(out.size()) || r >= int(out.size()))
            return {};
        osg::Vec3 d = out[l] - out[r];
        d.z() = 0.0f;
        return d;
    };
    // The hips give the heading (the pelvis turns least with gestures); the
    // shoulders stand in for rigs without hip roles.
    osg::Vec3 d = across(topology.leftHip, topology.rightHip);
    if (d.length2() < 1e-8f)
        d = across(topology.leftShoulder, topology.rightShoulder);
    if (d.length2() < 1e-8f)
        return;
    // Left-to-right across +X means facing -Y (forward = across x up).
    const float angle = -std::atan2(d.y(), d.x());
    const float c = std::cos(angle), s = std::sin(angle);
    for (osg::Vec3& p : out)
        p.set(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
}

void figurePoints(const Motion& motion, int frame, const SceneSpace& space, FigureAlignment alignment,
                  const FigureTopology& topology, std::vector<osg::Vec3>& out)
{
    if (frame < 0 || frame >= motion.frameCount()) {
        out.assign(motion.skeleton().pointCount(), osg::Vec3());
        return;
    }
    const std::vector<Eigen::Vector3d> clip = forwardKinematics(motion, frame);
    placePoints(clip, space, alignment, topology, out);
}

std::vector<osg::Vec3> figurePoints(const Motion& motion, int frame, const SceneSpace& space, FigureAlignment alignment,
                                    const FigureTopology& topology)
{
    std::vector<osg::Vec3> out;
    figurePoints(motion, frame, space, alignment, topology, out);
    return out;
}

osg::Vec4 FigureStyle::colourOf(int sideOfPoint) const
{
    if (tint.a() > 0.0f) {
        // One hue for a highlight, the sides a little darker / lighter so the
        // figure still reads left from right.
        const float f = sideOfPoint < 0 ? 0.78f : sideOfPoint > 0 ? 1.0f : 0.9f;
        return osg::Vec4(tint.r() * f, tint.g() * f, tint.b() * f, 1.0f);
    }
    return sideOfPoint < 0 ? left : sideOfPoint > 0 ? right : centre;
}

void figureColours(const FigureTopology& topology, const FigureStyle& style, osg::Vec4Array& out, unsigned first)
{
    if (out.size() < first + topology.pointCount)
        out.resize(first + topology.pointCount);
    for (int i = 0; i < topology.pointCount; ++i)
        out[first + i] = style.colourOf(topology.side[i]);
}

FigureBatch::FigureBatch(const FigureTopology& topology)
    : m_topology(topology), m_vertices(new osg::Vec3Array), m_colours(new osg::Vec4Array),
      m_lines(new osg::DrawElementsUInt(GL_LINES)), m_points(new osg::DrawArrays(GL_POINTS, 0, 0)),
      m_bones(new osg::Geometry), m_joints(new osg::Geometry)
{
    for (osg::Geometry* g : {m_bones.get(), m_joints.get()}) {
        g->setUseDisplayList(false);
        g->setUseVertexBufferObjects(true);
        g->setDataVariance(osg::Object::STATIC);
        g->setVertexArray(m_vertices.get());
        g->setColorArray(m_colours.get(), osg::Array::BIND_PER_VERTEX);
    }
    m_bones->addPrimitiveSet(m_lines.get());
    m_joints->addPrimitiveSet(m_points.get());
}

int FigureBatch::add(std::span<const osg::Vec3> points, const FigureStyle& style)
{
    const unsigned base = m_vertices->size();
    const int n = m_topology.pointCount;
    for (int i = 0; i < n; ++i)
        m_vertices->push_back(i < int(points.size()) ? points[i] : osg::Vec3());
    figureColours(m_topology, style, *m_colours, base);
    for (const auto& [a, b] : m_topology.bones) {
        m_lines->push_back(base + a);
        m_lines->push_back(base + b);
    }
    m_points->setCount(int(m_vertices->size()));
    m_vertices->dirty();
    m_colours->dirty();
    m_lines->dirty();
    m_points->dirty();
    m_bones->dirtyBound();
    m_joints->dirtyBound();
    return m_count++;
}

void FigureBatch::setPoints(int slot, std::span<const osg::Vec3> points)
{
    if (slot < 0 || slot >= m_count)
        return;
    const unsigned base = unsigned(slot) * m_topology.pointCount;
    for (int i = 0; i < m_topology.pointCount && i < int(points.size()); ++i)
        (*m_vertices)[base + i] = points[i];
    m_vertices->dirty();
    m_bones->dirtyBound();
    m_joints->dirtyBound();
}

void FigureBatch::setStyle(int slot, const FigureStyle& style)
{
    if (slot < 0 || slot >= m_count)
        return;
    figureColours(m_topology, style, *m_colours, unsigned(slot) * m_topology.pointCount);
    m_colours->dirty();
}

std::pair<int, int> FigureBatch::slotAndPoint(unsigned vertex) const
{
    const int n = std::max(1, m_topology.pointCount);
    return {int(vertex) / n, int(vertex) % n};
}

osg::ref_ptr<osg::StateSet> figureLineState(float lineWidth, float pointSize)
{
    osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::LineWidth(lineWidth));
    state->setAttributeAndModes(new osg::Point(pointSize));
    // Smooth points are round; blending softens the edges of lines and points
    // (cheap on llvmpipe compared with multisampling the whole frame).
    state->setMode(GL_POINT_SMOOTH, osg::StateAttribute::ON);
    state->setMode(GL_LINE_SMOOTH, osg::StateAttribute::ON);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    return state;
}

osg::ref_ptr<osg::Geode> makeFigureLines(const FigureTopology& topology, std::span<const osg::Vec3> points,
                                         const FigureStyle& style)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(topology.pointCount);
    for (int i = 0; i < topology.pointCount && i < int(points.size()); ++i)
        (*vertices)[i] = points[i];
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    figureColours(topology, style, *colours);
    osg::ref_ptr<osg::DrawElementsUInt> lines = new osg::DrawElementsUInt(GL_LINES);
    for (const auto& [a, b] : topology.bones) {
        lines->push_back(a);
        lines->push_back(b);
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    for (osg::PrimitiveSet* primitives :
         {static_cast<osg::PrimitiveSet*>(lines.get()),
          static_cast<osg::PrimitiveSet*>(new osg::DrawArrays(GL_POINTS, 0, topology.pointCount))}) {
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        g->setUseDisplayList(false);
        g->setUseVertexBufferObjects(true);
        g->setDataVariance(osg::Object::DYNAMIC);
        g->setVertexArray(vertices.get());
        g->setColorArray(colours.get(), osg::Array::BIND_PER_VERTEX);
        g->addPrimitiveSet(primitives);
        geode->addDrawable(g.get());
    }
    geode->setStateSet(figureLineState(style.lineWidth, style.pointSize).get());
    return geode;
}

void updateFigureLines(osg::Geode* figure, std::span<const osg::Vec3> points)
{
    if (!figure || figure->getNumDrawables() == 0)
        return;
    auto* geometry = figure->getDrawable(0)->asGeometry();
    auto* vertices = geometry ? dynamic_cast<osg::Vec3Array*>(geometry->getVertexArray()) : nullptr;
    if (!vertices)
        return;
    for (size_t i = 0; i < vertices->size() && i < points.size(); ++i)
        (*vertices)[i] = points[i];
    vertices->dirty();
    for (unsigned d = 0; d < figure->getNumDrawables(); ++d)
        figure->getDrawable(d)->dirtyBound();
}

void updateFigureColours(osg::Geode* figure, const FigureTopology& topology, const FigureStyle& style)
{
    if (!figure || figure->getNumDrawables() == 0)
        return;
    auto* geometry = figure->getDrawable(0)->asGeometry();
    auto* colours = geometry ? dynamic_cast<osg::Vec4Array*>(geometry->getColorArray()) : nullptr;
    if (!colours)
        return;
    figureColours(topology, style, *colours);
    colours->dirty();
}

namespace {

// An orthonormal pair perpendicular to `axis` (unit).
std::pair<osg::Vec3, osg::Vec3> perpendiculars(const osg::Vec3& axis)
{
    osg::Vec3 helper = std::abs(axis.z()) < 0.9f ? osg::Vec3(0, 0, 1) : osg::Vec3(1, 0, 0);
    osg::Vec3 u = axis ^ helper;
    u.normalize();
    osg::Vec3 v = axis ^ u;
    v.normalize();
    return {u, v};
}

void addTriangle(osg::DrawElementsUInt& triangles, unsigned a, unsigned b, unsigned c)
{
    triangles.push_back(a);
    triangles.push_back(b);
    triangles.push_back(c);
}

}  // namespace

FigureSolid makeFigureSolid(const FigureTopology& topology, std::span<const osg::Vec3> points, const FigureStyle& style,
                            int highlightPoint, const osg::Vec4& highlight)
{
    FigureSizes sizes;
    sizes.sphereRadius.resize(topology.pointCount);
    sizes.boneRadius.assign(topology.pointCount, style.boneRadius);
    for (int p = 0; p < topology.pointCount; ++p)
        sizes.sphereRadius[p] = style.jointRadius * (p < topology.jointCount ? 1.0f : 0.6f);
    return makeFigureSolid(topology, points, style, sizes, highlightPoint, highlight);
}

FigureSolid makeFigureSolid(const FigureTopology& topology, std::span<const osg::Vec3> points, const FigureStyle& style,
                            const FigureSizes& sizes, int highlightPoint, const osg::Vec4& highlight)
{
    constexpr int kSides = 10;
    constexpr int kRings = 6;
    FigureSolid solid;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    const float pi = float(M_PI);
    auto point = [&](int i) { return i >= 0 && i < int(points.size()) ? points[i] : osg::Vec3(); };
    auto colourOf = [&](int p) { return p == highlightPoint ? highlight : style.colourOf(topology.side[p]); };
    auto sizeOf = [](const std::vector<float>& table, int p, float fallback) {
        return p >= 0 && p < int(table.size()) ? table[p] : fallback;
    };

    // Bones: a cone-ish tube, thicker at the parent, owned by the child point
    // for picking (clicking a bone picks the joint it moves... the parent).
    for (const auto& [a, b] : topology.bones) {
        osg::Vec3 axis = point(b) - point(a);
        const float length = axis.length();
        if (length < 1e-6f)
            continue;
        axis /= length;
        const auto [u, v] = perpendiculars(axis);
        const unsigned base = vertices->size();
        for (int end = 0; end < 2; ++end) {
            const osg::Vec3 centre = end == 0 ? point(a) : point(b);
            const float radius = sizeOf(sizes.boneRadius, a, style.boneRadius) * (end == 0 ? 1.0f : 0.6f);
            for (int k = 0; k < kSides; ++k) {
                const float t = 2.0f * pi * k / kSides;
                const osg::Vec3 n = u * std::cos(t) + v * std::sin(t);
                vertices->push_back(centre + n * radius);
                normals->push_back(n);
                colours->push_back(colourOf(a));
                solid.pointOfVertex.push_back(a);
            }
        }
        for (int k = 0; k < kSides; ++k) {
            const unsigned k1 = (k + 1) % kSides;
            addTriangle(*triangles, base + k, base + k1, base + kSides + k1);
            addTriangle(*triangles, base + k, base + kSides + k1, base + kSides + k);
        }
    }
    // Joints: spheres (end sites smaller).
    for (int p = 0; p < topology.pointCount; ++p) {
        const float radius = sizeOf(sizes.sphereRadius, p, style.jointRadius);
        const unsigned base = vertices->size();
        for (int r = 0; r <= kRings; ++r) {
            const float phi = pi * r / kRings;
            for (int k = 0; k < kSides; ++k) {
                const float t = 2.0f * pi * k / kSides;
                const osg::Vec3 n(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi));
                vertices->push_back(point(p) + n * radius);
                normals->push_back(n);
                colours->push_back(colourOf(p));
                solid.pointOfVertex.push_back(p);
            }
        }
        for (int r = 0; r < kRings; ++r)
            for (int k = 0; k < kSides; ++k) {
                const unsigned k1 = (k + 1) % kSides;
                const unsigned i0 = base + r * kSides, i1 = base + (r + 1) * kSides;
                addTriangle(*triangles, i0 + k, i1 + k, i1 + k1);
                addTriangle(*triangles, i0 + k, i1 + k1, i0 + k1);
            }
    }
    solid.geometry = new osg::Geometry;
    solid.geometry->setUseDisplayList(false);
    solid.geometry->setUseVertexBufferObjects(true);
    solid.geometry->setVertexArray(vertices.get());
    solid.geometry->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    solid.geometry->setColorArray(colours.get(), osg::Array::BIND_PER_VERTEX);
    solid.geometry->addPrimitiveSet(triangles.get());
    return solid;
}

int pointAtIntersection(const osgUtil::LineSegmentIntersector::Intersection& hit)
{
    const auto* geometry = hit.drawable ? hit.drawable->asGeometry() : nullptr;
    const auto* vertices = geometry ? dynamic_cast<const osg::Vec3Array*>(geometry->getVertexArray()) : nullptr;
    if (!vertices || hit.indexList.empty())
        return -1;
    const osg::Vec3 local = hit.getLocalIntersectPoint();
    int best = -1;
    float bestDistance = 0.0f;
    for (unsigned index : hit.indexList) {
        if (index >= vertices->size())
            continue;
        const float d = ((*vertices)[index] - local).length2();
        if (best < 0 || d < bestDistance) {
            best = int(index);
            bestDistance = d;
        }
    }
    return best;
}

}  // namespace kinema::figure
