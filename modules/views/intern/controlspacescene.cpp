#include "controlspacescene.h"

#include <osg/BlendFunc>
#include <osg/LineWidth>
#include <osg/Point>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace kinema {

namespace {

namespace colour = figure::colour;

const osg::Vec4 kOwnMarker{0.36f, 0.68f, 1.00f, 1.0f};     // blue: the node's own targets
const osg::Vec4 kChildMarker{0.40f, 0.86f, 0.48f, 1.0f};   // green: fed by a child node
const osg::Vec4 kBranchMarker{0.98f, 0.58f, 0.24f, 1.0f};  // orange: added by an edit (a branch)
const osg::Vec4 kMarkerOutline{0.05f, 0.05f, 0.07f, 0.95f};
const osg::Vec4 kHoverRing{1.0f, 1.0f, 1.0f, 0.95f};
const osg::Vec4 kGhost{1.0f, 0.25f, 0.85f, 0.75f};
const osg::Vec4 kPath{0.86f, 0.88f, 0.92f, 0.85f};
const osg::Vec4 kPathKey{0.98f, 0.92f, 0.55f, 1.0f};
const osg::Vec4 kRange{1.0f, 0.82f, 0.20f, 0.95f};  // gold: the selected frames
const osg::Vec4 kEditedFrame{1.0f, 1.0f, 1.0f, 1.0f};
const osg::Vec4 kCursor = colour::kPlayhead;
const osg::Vec4 kGridAxis{0.52f, 0.55f, 0.60f, 1.0f};  // the lines through the origin
const osg::Vec4 kInsetFloor{0.40f, 0.42f, 0.46f, 1.0f};
// Distinct from the marker colours and from each other.
const osg::Vec4 kBranchPalette[] = {
    {0.95f, 0.35f, 0.80f, 0.95f}, {0.30f, 0.90f, 0.90f, 0.95f}, {0.85f, 0.90f, 0.30f, 0.95f},
    {0.70f, 0.55f, 1.00f, 0.95f}, {1.00f, 0.45f, 0.45f, 0.95f}, {0.55f, 1.00f, 0.70f, 0.95f},
};

constexpr float kMarkerPixels = 9.0f;
constexpr float kOutlinePixels = 13.0f;
constexpr float kSelectedPixels = 17.0f;
constexpr float kHoverPixels = 18.0f;
constexpr float kCursorPixels = 14.0f;
constexpr float kThumbnailPixels = 56.0f;
constexpr float kHoverFigurePixels = 120.0f;
constexpr float kPlayedPathWidth = 6.0f;
constexpr float kRangeWidth = 4.0f;
constexpr float kEditedFramePixels = 11.0f;

enum Bin {
    kGridBin = 0,
    kPlayedBin,
    kPathBin,
    kFigureBin,
    kHoverFigureBin,
    kHoverRingBin,
    kMarkerBin,
    kRangeBin,
    kHighlightBin,
    kGhostBin,
    kCursorBin
};

osg::StateSet* binned(osg::Node* node, int bin)
{
    osg::StateSet* state = node->getOrCreateStateSet();
    state->setRenderBinDetails(bin, "RenderBin");
    return state;
}

osg::ref_ptr<osg::Geometry> dynamicGeometry(osg::Vec3Array* vertices, osg::Array* colours, GLenum mode)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    g->setDataVariance(osg::Object::DYNAMIC);
    g->setVertexArray(vertices);
    if (colours)
        g->setColorArray(colours,
                         colours->getNumElements() == 1 ? osg::Array::BIND_OVERALL : osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, int(vertices->size())));
    return g;
}

osg::ref_ptr<osg::Geometry> pointGeometry(osg::Vec3Array* vertices, osg::Array* colours, float pixels)
{
    osg::ref_ptr<osg::Geometry> g = dynamicGeometry(vertices, colours, GL_POINTS);
    g->getOrCreateStateSet()->setAttributeAndModes(new osg::Point(pixels));
    return g;
}

osg::ref_ptr<osg::Geometry> stripGeometry(std::span<const osg::Vec3> points, const osg::Vec4& colour, GLenum mode)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(points.begin(), points.end());
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array(1, &colour);
    return dynamicGeometry(vertices.get(), colours.get(), mode);
}

void setSinglePoint(osg::Geode* geode, const std::optional<osg::Vec3>& at)
{
    for (unsigned d = 0; d < geode->getNumDrawables(); ++d) {
        osg::Geometry* g = geode->getDrawable(d)->asGeometry();
        auto* vertices = static_cast<osg::Vec3Array*>(g->getVertexArray());
        if (at)
            (*vertices)[0] = *at;
        vertices->dirty();
        static_cast<osg::DrawArrays*>(g->getPrimitiveSet(0))->setCount(at ? 1 : 0);
        g->dirtyBound();
    }
}

// A circle about the origin in the XY plane, as GL_LINES segments.
void appendCircle(osg::Vec3Array& out, float radius, int segments)
{
    for (int k = 0; k < segments; ++k)
        for (int e : {k, k + 1}) {
            const float a = 2.0f * float(M_PI) * float(e) / float(segments);
            out.push_back(osg::Vec3(radius * std::cos(a), radius * std::sin(a), 0.0f));
        }
}

// 1, 2 or 5 times a power of ten, at least `minimum`.
double niceStep(double minimum)
{
    const double decade = std::pow(10.0, std::floor(std::log10(std::max(minimum, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= minimum)
            return m * decade;
    return 10.0 * decade;
}

}  // namespace

ControlSpaceScene::ControlSpaceScene()
    : m_space(new osg::Group), m_grid(new osg::Geode), m_paths(new osg::Geode), m_branches(new osg::Geode),
      m_played(new osg::Geode), m_range(new osg::Geode), m_markers(new osg::Geode), m_highlights(new osg::Geode),
      m_hoverRing(new osg::Geode), m_ghost(new osg::Geode), m_cursor(new osg::MatrixTransform),
      m_targetFigureGroup(new osg::Group), m_inset(new osg::Camera), m_markerVertices(new osg::Vec3Array),
      m_markerColours(new osg::Vec4Array)
{
    osg::StateSet* state = m_space->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));

    binned(m_grid.get(), kGridBin)->setAttributeAndModes(new osg::LineWidth(1.0f));
    osg::StateSet* pathState = binned(m_paths.get(), kPathBin);
    pathState->setAttributeAndModes(new osg::LineWidth(2.0f));
    pathState->setAttributeAndModes(new osg::Point(6.0f));
    pathState->setMode(GL_POINT_SMOOTH, osg::StateAttribute::ON);
    binned(m_branches.get(), kPathBin)->setAttributeAndModes(new osg::LineWidth(2.0f));
    binned(m_played.get(), kPlayedBin)->setAttributeAndModes(new osg::LineWidth(kPlayedPathWidth));
    osg::StateSet* rangeState = binned(m_range.get(), kRangeBin);
    rangeState->setAttributeAndModes(new osg::LineWidth(kRangeWidth));
    rangeState->setAttributeAndModes(new osg::Point(kEditedFramePixels));
    // Thin, unsmoothed lines: llvmpipe turns wide or smooth lines into
    // triangles on the CPU, and two hundred small figures are many lines.
    m_thumbnailState = figure::figureLineState(1.5f, 3.0f);
    m_thumbnailState->setMode(GL_LINE_SMOOTH, osg::StateAttribute::OFF);
    m_thumbnailState->setMode(GL_POINT_SMOOTH, osg::StateAttribute::OFF);
    m_thumbnailState->setRenderBinDetails(kFigureBin, "RenderBin");
    m_targetFigureGroup->setStateSet(m_thumbnailState.get());
    binned(m_markers.get(), kMarkerBin);
    binned(m_highlights.get(), kHighlightBin);
    binned(m_hoverRing.get(), kHoverRingBin);
    binned(m_ghost.get(), kGhostBin);
    binned(m_cursor.get(), kCursorBin)->setAttributeAndModes(new osg::LineWidth(2.0f));

    // Markers: a dark square under a coloured one, on one vertex array.
    osg::ref_ptr<osg::Vec4Array> outline = new osg::Vec4Array(1, &kMarkerOutline);
    m_markers->addDrawable(pointGeometry(m_markerVertices.get(), outline.get(), kOutlinePixels).get());
    m_markers->addDrawable(pointGeometry(m_markerVertices.get(), m_markerColours.get(), kMarkerPixels).get());
    // Highlights: the selected target (gold, larger, over its marker) and
    // the hovered one (a white ring: a square behind the marker).
    for (const auto& [c, pixels, geode] : {std::tuple{colour::kChosen, kSelectedPixels, m_highlights.get()},
                                           std::tuple{kHoverRing, kHoverPixels, m_hoverRing.get()}}) {
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(1);
        osg::ref_ptr<osg::Vec4Array> cs = new osg::Vec4Array(1, &c);
        geode->addDrawable(pointGeometry(v.get(), cs.get(), pixels).get());
    }
    {
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(1);
        osg::ref_ptr<osg::Vec4Array> cs = new osg::Vec4Array(1, &kGhost);
        m_ghost->addDrawable(pointGeometry(v.get(), cs.get(), 15.0f).get());
        setSinglePoint(m_ghost.get(), std::nullopt);
    }
    buildCursor();
    buildInset();

    m_space->addChild(m_grid.get());
    m_space->addChild(m_played.get());
    m_space->addChild(m_branches.get());
    m_space->addChild(m_paths.get());
    m_space->addChild(m_targetFigureGroup.get());
    m_space->addChild(m_markers.get());
    m_space->addChild(m_range.get());
    m_space->addChild(m_hoverRing.get());
    m_space->addChild(m_highlights.get());
    m_space->addChild(m_ghost.get());
    m_space->addChild(m_cursor.get());
    clear();
}

ControlSpaceScene::~ControlSpaceScene() = default;

void ControlSpaceScene::buildCursor()
{
    // Cross hairs (the paper's cursor icon) with a gap at the centre, so the
    // blended spot stays visible, and a ring; unit size, in the screen's
    // right/up plane, scaled to kCursorPixels by setView.
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (float s : {-1.0f, 1.0f}) {
        v->push_back(osg::Vec3(s * 0.35f, 0, 0));
        v->push_back(osg::Vec3(s * 1.4f, 0, 0));
        v->push_back(osg::Vec3(0, s * 0.35f, 0));
        v->push_back(osg::Vec3(0, s * 1.4f, 0));
    }
    appendCircle(*v, 0.8f, 32);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1, &kCursor);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(dynamicGeometry(v.get(), c.get(), GL_LINES).get());
    m_cursor->addChild(geode.get());
}

void ControlSpaceScene::buildInset()
{
    m_inset->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    m_inset->setRenderOrder(osg::Camera::POST_RENDER);
    m_inset->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m_inset->setClearColor(colour::kBackgroundTop);
    m_inset->setAllowEventFocus(false);
    m_inset->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    m_inset->setViewport(0, 0, 1, 1);
    // A three-quarter view from the front, a little above: the figure is
    // drawn in place (root over the origin), so it stays framed.
    const double azimuth = 25.0 * M_PI / 180.0, elevation = 8.0 * M_PI / 180.0, distance = 4.4;
    const osg::Vec3d centre(0.0, 0.0, 0.5 * figure::kFigureHeight);
    const osg::Vec3d eye = centre + osg::Vec3d(std::sin(azimuth) * std::cos(elevation),
                                               -std::cos(azimuth) * std::cos(elevation), std::sin(elevation)) *
                                        distance;
    m_inset->setViewMatrixAsLookAt(eye, centre, osg::Vec3d(0, 0, 1));
    m_inset->setProjectionMatrixAsPerspective(30.0, 1.0, 0.1, 100.0);
    m_inset->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);

    // A floor ring under the figure.
    osg::ref_ptr<osg::Vec3Array> ring = new osg::Vec3Array;
    appendCircle(*ring, 0.55f, 48);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array(1, &kInsetFloor);
    osg::ref_ptr<osg::Geode> floor = new osg::Geode;
    floor->addDrawable(dynamicGeometry(ring.get(), c.get(), GL_LINES).get());
    floor->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(1.0f));
    m_inset->addChild(floor.get());
}

void ControlSpaceScene::clear()
{
    setMarkers({}, {});
    setHighlights(-1, -1);
    setGhost(std::nullopt);
    setMainPath({}, {});
    setBranchPaths({});
    setPlayedPath({}, mainPathColour());
    setRange({}, std::nullopt);
    m_grid->removeDrawables(0, m_grid->getNumDrawables());
    setCursorVisible(false);
    setSkeleton(nullptr);
}

// --- markers ---

void ControlSpaceScene::setMarkers(std::span<const osg::Vec3> positions, std::span<const MarkerKind> kinds)
{
    const size_t count = std::min(positions.size(), kinds.size());
    const bool sameCount = count == m_markerKinds.size();
    m_markerKinds.assign(kinds.begin(), kinds.begin() + count);
    m_markerVertices->assign(positions.begin(), positions.begin() + count);
    m_markerColours->resize(std::max<size_t>(count, 1));
    for (size_t i = 0; i < count; ++i)
        (*m_markerColours)[i] = m_markerKinds[i] == MarkerKind::Own     ? kOwnMarker
                                : m_markerKinds[i] == MarkerKind::Child ? kChildMarker
                                                                        : kBranchMarker;
    m_markerVertices->dirty();
    m_markerColours->dirty();
    for (unsigned d = 0; d < m_markers->getNumDrawables(); ++d) {
        osg::Geometry* g = m_markers->getDrawable(d)->asGeometry();
        static_cast<osg::DrawArrays*>(g->getPrimitiveSet(0))->setCount(int(count));
        // A buffer object sized for the old count is made again.
        if (!sameCount)
            g->dirtyGLObjects();
        g->dirtyBound();
    }
    ++(sameCount ? m_markerUpdates : m_markerRebuilds);
    setHighlights(m_selected < int(count) ? m_selected : -1, m_hovered < int(count) ? m_hovered : -1);
}

osg::Vec3 ControlSpaceScene::marker(int index) const
{
    return index >= 0 && index < markerCount() ? (*m_markerVertices)[size_t(index)] : osg::Vec3();
}

void ControlSpaceScene::setHighlights(int selected, int hovered)
{
    m_selected = selected >= 0 && selected < markerCount() ? selected : -1;
    m_hovered = hovered >= 0 && hovered < markerCount() ? hovered : -1;
    setSinglePoint(m_highlights.get(), m_selected >= 0 ? std::optional<osg::Vec3>(marker(m_selected)) : std::nullopt);
    setSinglePoint(m_hoverRing.get(), m_hovered >= 0 ? std::optional<osg::Vec3>(marker(m_hovered)) : std::nullopt);
}

void ControlSpaceScene::setGhost(const std::optional<osg::Vec3>& at)
{
    setSinglePoint(m_ghost.get(), at);
}

// --- cursor, paths, grid ---

void ControlSpaceScene::setCursor(const osg::Vec3& at)
{
    m_cursorAt = at;
    const float s = kCursorPixels * m_unitsPerPixel;
    const osg::Vec3 r = m_right * s, u = m_up * s, t = m_towards * s;
    m_cursor->setMatrix(
        osg::Matrix(r.x(), r.y(), r.z(), 0, u.x(), u.y(), u.z(), 0, t.x(), t.y(), t.z(), 0, at.x(), at.y(), at.z(), 1));
}

void ControlSpaceScene::setCursorVisible(bool visible)
{
    m_cursorVisible = visible;
    m_cursor->setNodeMask(visible ? ~0u : 0u);
}

void ControlSpaceScene::setMainPath(std::span<const osg::Vec3> samples, std::span<const osg::Vec3> keys)
{
    m_paths->removeDrawables(0, m_paths->getNumDrawables());
    if (samples.size() >= 2)
        m_paths->addDrawable(stripGeometry(samples, kPath, GL_LINE_STRIP).get());
    if (!keys.empty())
        m_paths->addDrawable(stripGeometry(keys, kPathKey, GL_POINTS).get());
}

void ControlSpaceScene::setBranchPaths(const std::vector<std::vector<osg::Vec3>>& paths)
{
    m_branches->removeDrawables(0, m_branches->getNumDrawables());
    for (size_t b = 0; b < paths.size(); ++b)
        if (paths[b].size() >= 2)
            m_branches->addDrawable(stripGeometry(paths[b], branchColour(int(b)), GL_LINE_STRIP).get());
}

void ControlSpaceScene::setPlayedPath(std::span<const osg::Vec3> samples, const osg::Vec4& colour)
{
    m_played->removeDrawables(0, m_played->getNumDrawables());
    // Half as opaque: a glow the path itself is drawn on.
    if (samples.size() >= 2)
        m_played->addDrawable(
            stripGeometry(samples, osg::Vec4(colour.r(), colour.g(), colour.b(), 0.45f), GL_LINE_STRIP).get());
}

void ControlSpaceScene::setRange(std::span<const osg::Vec3> samples, const std::optional<osg::Vec3>& editedFrame)
{
    m_range->removeDrawables(0, m_range->getNumDrawables());
    m_rangeVertices = samples.size() >= 2 ? int(samples.size()) : 0;
    if (m_rangeVertices)
        m_range->addDrawable(stripGeometry(samples, kRange, GL_LINE_STRIP).get());
    if (editedFrame) {
        const osg::Vec3 at[] = {*editedFrame};
        m_range->addDrawable(stripGeometry(at, kEditedFrame, GL_POINTS).get());
    }
}

osg::Vec4 ControlSpaceScene::mainPathColour()
{
    return kPath;
}

osg::Vec4 ControlSpaceScene::branchColour(int index)
{
    constexpr int n = int(std::size(kBranchPalette));
    return kBranchPalette[((index % n) + n) % n];
}

void ControlSpaceScene::setGrid(const osg::BoundingBox& box)
{
    m_grid->removeDrawables(0, m_grid->getNumDrawables());
    if (!box.valid())
        return;
    const double extent = std::max({double(box.xMax() - box.xMin()), double(box.yMax() - box.yMin()), 1e-6});
    // About ten cells across the content, as far again around it, so a
    // framed view is covered and a pan does not fall off the edge at once.
    const double step = niceStep(extent / 10.0);
    const double cells = std::ceil(extent / step);
    const double x0 = std::floor(box.xMin() / step - cells) * step, x1 = std::ceil(box.xMax() / step + cells) * step;
    const double y0 = std::floor(box.yMin() / step - cells) * step, y1 = std::ceil(box.yMax() / step + cells) * step;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    auto line = [&](const osg::Vec3& a, const osg::Vec3& b, double coordinate) {
        const bool major = std::abs(std::remainder(coordinate, 5.0 * step)) < 0.25 * step;
        const osg::Vec4 colour = std::abs(coordinate) < 0.25 * step ? kGridAxis
                                 : major                            ? colour::kGridMajor
                                                                    : colour::kGrid;
        v->push_back(a);
        v->push_back(b);
        c->push_back(colour);
        c->push_back(colour);
    };
    const int cellsX = int(std::lround((x1 - x0) / step)), cellsY = int(std::lround((y1 - y0) / step));
    for (int i = 0; i <= cellsX && i <= 400; ++i) {
        const double x = x0 + i * step;
        line(osg::Vec3(float(x), float(y0), 0), osg::Vec3(float(x), float(y1), 0), x);
    }
    for (int i = 0; i <= cellsY && i <= 400; ++i) {
        const double y = y0 + i * step;
        line(osg::Vec3(float(x0), float(y), 0), osg::Vec3(float(x1), float(y), 0), y);
    }
    m_grid->addDrawable(dynamicGeometry(v.get(), c.get(), GL_LINES).get());
}

void ControlSpaceScene::setView(float unitsPerPixel, const osg::Vec3& right, const osg::Vec3& up,
                                const osg::Vec3& towards)
{
    m_unitsPerPixel = unitsPerPixel > 0.0f && std::isfinite(unitsPerPixel) ? unitsPerPixel : 0.01f;
    m_right = right;
    m_up = up;
    m_towards = towards;
    setCursor(m_cursorAt);
    placeTargetFigures();
    placeHoverFigure();
}

// --- figures ---

void ControlSpaceScene::setSkeleton(const Skeleton* skeleton)
{
    if (m_character) {
        m_inset->removeChild(m_character.get());
        m_character = nullptr;
    }
    if (m_hoverFigure) {
        m_space->removeChild(m_hoverFigure.get());
        m_hoverFigure = nullptr;
    }
    // The batch refers to the topology: it goes first.
    setTargetFigures({}, {});
    m_hoverPoints.clear();
    m_hasSkeleton = skeleton != nullptr;
    m_topology = skeleton ? figure::figureTopology(*skeleton) : figure::FigureTopology{};
    m_characterPoints.assign(size_t(m_topology.pointCount), osg::Vec3());
    m_inset->setNodeMask(m_hasSkeleton ? ~0u : 0u);
    if (!m_hasSkeleton)
        return;
    figure::FigureStyle style;
    m_character = figure::makeFigureLines(m_topology, m_characterPoints, style);
    m_inset->addChild(m_character.get());
    figure::FigureStyle hover;
    hover.lineWidth = 2.0f;
    hover.pointSize = 4.0f;
    m_hoverFigure = figure::makeFigureLines(m_topology, m_characterPoints, hover);
    binned(m_hoverFigure.get(), kHoverFigureBin);
    m_hoverFigure->setNodeMask(0u);
    m_space->addChild(m_hoverFigure.get());
}

void ControlSpaceScene::setCharacter(std::span<const osg::Vec3> points)
{
    if (!m_character)
        return;
    m_characterPoints.assign(points.begin(), points.end());
    figure::updateFigureLines(m_character.get(), m_characterPoints);
}

void ControlSpaceScene::mapFigure(std::span<const osg::Vec3> points, const osg::Vec3& anchor, float scale,
                                  std::vector<osg::Vec3>& out) const
{
    // Figure space (Z up, facing -Y) onto the screen plane at the anchor:
    // its up along the screen's up, its front towards the viewer.
    out.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const osg::Vec3& p = points[i];
        out[i] = anchor + (m_right * p.x() + m_up * p.z() - m_towards * p.y()) * scale;
    }
}

void ControlSpaceScene::setTargetFigures(std::vector<std::vector<osg::Vec3>> figures, std::vector<osg::Vec3> anchors)
{
    const bool sameCount = m_targetBatch && !figures.empty() && figures.size() == m_targetFigures.size();
    m_targetFigures = std::move(figures);
    m_targetAnchors = std::move(anchors);
    m_targetAnchors.resize(m_targetFigures.size());
    if (sameCount) {
        // A marker dragged: the same figures, rewritten in place.
        placeTargetFigures();
        return;
    }
    m_targetBatch.reset();
    m_targetFigureGroup->removeChildren(0, m_targetFigureGroup->getNumChildren());
    if (!m_hasSkeleton || m_targetFigures.empty())
        return;
    m_targetBatch = std::make_unique<figure::FigureBatch>(m_topology);
    figure::FigureStyle style;
    style.centre *= 0.85f;
    style.left *= 0.85f;
    style.right *= 0.85f;
    for (const auto& f : m_targetFigures) {
        mapFigure(f, osg::Vec3(), 0.0f, m_scratch);
        m_targetBatch->add(m_scratch, style);
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m_targetBatch->bones());
    geode->addDrawable(m_targetBatch->joints());
    m_targetFigureGroup->addChild(geode.get());
    placeTargetFigures();
}

void ControlSpaceScene::placeTargetFigures()
{
    if (!m_targetBatch)
        return;
    const float scale = kThumbnailPixels * m_unitsPerPixel / figure::kFigureHeight;
    for (size_t k = 0; k < m_targetFigures.size(); ++k) {
        mapFigure(m_targetFigures[k], m_targetAnchors[k], scale, m_scratch);
        m_targetBatch->setPoints(int(k), m_scratch);
    }
}

void ControlSpaceScene::setHoverFigure(std::span<const osg::Vec3> points, const osg::Vec3& anchor)
{
    m_hoverPoints.assign(points.begin(), points.end());
    m_hoverAnchor = anchor;
    placeHoverFigure();
}

void ControlSpaceScene::placeHoverFigure()
{
    if (!m_hoverFigure)
        return;
    if (m_hoverPoints.empty()) {
        m_hoverFigure->setNodeMask(0u);
        return;
    }
    mapFigure(m_hoverPoints, m_hoverAnchor, kHoverFigurePixels * m_unitsPerPixel / figure::kFigureHeight, m_scratch);
    figure::updateFigureLines(m_hoverFigure.get(), m_scratch);
    m_hoverFigure->setNodeMask(~0u);
}

void ControlSpaceScene::setInsetViewport(int x, int y, int width, int height)
{
    width = std::max(1, width);
    height = std::max(1, height);
    m_inset->setViewport(x, y, width, height);
    m_inset->setProjectionMatrixAsPerspective(30.0, double(width) / double(height), 0.1, 100.0);
}

}  // namespace kinema
