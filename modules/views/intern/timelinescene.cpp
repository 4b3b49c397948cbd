#include "timelinescene.h"

#include <motion/forwardkinematics.h>

#include <osg/LOD>
#include <osg/LineWidth>
#include <osg/MatrixTransform>
#include <osg/PolygonOffset>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema {

namespace {

// Scene units between neighbouring key poses on average: about half a figure
// height, so a walk's figures stand shoulder to shoulder without touching.
constexpr double kMeanSpacing = 0.9;
constexpr float kIconHeight = 0.36f;
constexpr float kRulerLabelHeight = 0.22f;
constexpr float kGroundMargin = 1.5f;
constexpr float kGroundHalfDepth = 2.0f;
constexpr float kNearFigurePixels = 36.0f;

osg::ref_ptr<osg::Geometry> lineGeometry(osg::Vec3Array* vertices, osg::Vec4Array* colours, GLenum mode)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    g->setVertexArray(vertices);
    g->setColorArray(colours, osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, int(vertices->size())));
    return g;
}

void addLine(osg::Vec3Array& v, osg::Vec4Array& c, const osg::Vec3& a, const osg::Vec3& b, const osg::Vec4& colour)
{
    v.push_back(a);
    v.push_back(b);
    c.push_back(colour);
    c.push_back(colour);
}

// The smallest of 1, 2, 5, 10, 20, 50, ... frames that is at least `minimum`.
int niceStep(double minimum)
{
    for (long long scale = 1; scale < 100000000; scale *= 10)
        for (int m : {1, 2, 5})
            if (double(m * scale) >= minimum)
                return int(m * scale);
    return 100000000;
}

}  // namespace

struct TimelineScene::Chunk {
    std::unique_ptr<figure::FigureBatch> figures;
    std::unique_ptr<LabelBatch> labels;
    osg::ref_ptr<osg::Group> group;
};

TimelineScene::TimelineScene()
    : m_root(new osg::Group), m_keys(new osg::Group), m_ground(new osg::Group), m_barsGeode(new osg::Geode),
      m_playhead(new osg::MatrixTransform), m_atlas(DigitAtlas::create())
{
    m_figureState = figure::figureLineState(2.5f, 5.0f);
    m_farFigureState = new osg::StateSet;
    m_farFigureState->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    m_farFigureState->setAttributeAndModes(new osg::LineWidth(1.0f));
    m_farFigureState->setMode(GL_LINE_SMOOTH, osg::StateAttribute::OFF);
    m_farFigureState->setMode(GL_BLEND, osg::StateAttribute::OFF);
    m_labelState = labelState(m_atlas);
    m_ground->setNodeMask(kGroundMask);
    m_barsGeode->setNodeMask(kBarMask);
    m_barsGeode->setStateSet(figure::figureLineState(3.0f, 10.0f).get());
    m_playhead->setNodeMask(kPlayheadMask);
    m_root->addChild(m_ground.get());
    m_root->addChild(m_keys.get());
    m_root->addChild(m_barsGeode.get());
    m_root->addChild(m_playhead.get());
}

TimelineScene::~TimelineScene() = default;

int TimelineScene::indexOf(int keyFrame) const
{
    const auto it = std::lower_bound(m_frames.begin(), m_frames.end(), keyFrame);
    return it != m_frames.end() && *it == keyFrame ? int(it - m_frames.begin()) : -1;
}

figure::FigureStyle TimelineScene::styleFor(KeyState state) const
{
    figure::FigureStyle style;
    if (state == KeyState::Chosen)
        style.tint = figure::colour::kChosen;
    else if (state == KeyState::Selected)
        style.tint = figure::colour::kSelected;
    return style;
}

LabelBatch::Style TimelineScene::labelStyleFor(KeyState state) const
{
    LabelBatch::Style style;
    if (state == KeyState::Chosen) {
        style.background = figure::colour::kChosen;
        style.text = osg::Vec4(0.10f, 0.09f, 0.05f, 1.0f);
    } else if (state == KeyState::Selected) {
        style.background = figure::colour::kSelected;
        style.text = osg::Vec4(0.04f, 0.12f, 0.07f, 1.0f);
    }
    return style;
}

void TimelineScene::build(const Clip* clip)
{
    // Batches hold the topology by reference: drop them before it changes.
    m_keys->removeChildren(0, m_keys->getNumChildren());
    m_chunks.clear();
    m_ground->removeChildren(0, m_ground->getNumChildren());
    m_barsGeode->removeDrawables(0, m_barsGeode->getNumDrawables());
    m_playhead->removeChildren(0, m_playhead->getNumChildren());
    m_playheadFigure = nullptr;
    m_playheadLabelGeode = nullptr;
    m_playheadLabel.reset();
    m_rulerLabels.reset();
    m_frames.clear();
    m_states.clear();
    m_bars.clear();
    m_contentBound.init();
    m_playheadFrame = -1;
    m_figureWrites = 0;
    m_hasClip = clip && clip->motion.frameCount() > 0 && clip->motion.jointCount() > 0;
    if (!m_hasClip)
        return;

    const Motion& motion = clip->motion;
    m_frameCount = motion.frameCount();
    m_topology = figure::figureTopology(motion.skeleton());
    m_space = figure::SceneSpace::forClip(motion.skeleton(), clip->ground);
    for (int f : clip->keyPoses.frames)
        if (f >= 0 && f < m_frameCount && (m_frames.empty() || f > m_frames.back()))
            m_frames.push_back(f);
    const int n = keyCount();
    const double meanGap = n >= 2 ? double(m_frames.back() - m_frames.front()) / (n - 1) : double(m_frameCount);
    m_unitsPerFrame = kMeanSpacing / std::max(meanGap, 1.0);
    m_states.assign(n, KeyState::Normal);

    // Every key pose's points first: the icons line up above the tallest.
    std::vector<std::vector<osg::Vec3>> points(n);
    float top = 0.0f;
    for (int i = 0; i < n; ++i) {
        const std::vector<Eigen::Vector3d> clipPoints = forwardKinematics(motion, m_frames[i]);
        figure::placePoints(clipPoints, m_space, figure::FigureAlignment::InPlaceFacing, m_topology, points[i]);
        const osg::Vec3 offset(xOf(m_frames[i]), 0.0f, 0.0f);
        for (osg::Vec3& p : points[i]) {
            p += offset;
            top = std::max(top, p.z());
            m_contentBound.expandBy(p);
        }
    }
    m_labelZ = std::clamp(top + 0.3f, 1.2f, 3.6f);
    // Icons of key poses closer than their width apart would overlap: such a
    // one goes to a second row above, so every number stays readable.
    m_iconZ.assign(n, m_labelZ);
    {
        LabelBatch measure(m_atlas);
        float rightEdge[2] = {-1e30f, -1e30f};
        int row = 0;
        for (int i = 0; i < n; ++i) {
            const float x = xOf(m_frames[i]);
            const float half = measure.measure(m_frames[i], kIconHeight).x();
            row = x - half < rightEdge[0] + 0.03f ? 1 - row : 0;
            if (row == 1 && x - half < rightEdge[1] + 0.03f)
                row = 0;  // both rows crowded: the lower one overlaps least
            m_iconZ[i] = m_labelZ + (row == 1 ? kIconHeight * 1.25f : 0.0f);
            rightEdge[row] = x + half;
        }
    }
    m_topZ = (m_iconZ.empty() ? m_labelZ : *std::max_element(m_iconZ.begin(), m_iconZ.end())) + kIconHeight;

    for (int first = 0; first < n; first += kChunkSize) {
        auto chunk = std::make_unique<Chunk>();
        chunk->figures = std::make_unique<figure::FigureBatch>(m_topology);
        chunk->labels = std::make_unique<LabelBatch>(m_atlas);
        for (int i = first; i < std::min(n, first + kChunkSize); ++i) {
            chunk->figures->add(points[i], styleFor(KeyState::Normal));
            chunk->labels->add(iconAnchor(i), m_frames[i], kIconHeight, labelStyleFor(KeyState::Normal));
            const osg::Vec2 half = chunk->labels->halfExtent(i - first);
            m_contentBound.expandBy(iconAnchor(i) + osg::Vec3(half.x(), 0, half.y()));
            m_contentBound.expandBy(iconAnchor(i) - osg::Vec3(half.x(), 0, half.y()));
        }
        osg::ref_ptr<osg::Geode> nearFigures = new osg::Geode;
        nearFigures->setStateSet(m_figureState.get());
        nearFigures->addDrawable(chunk->figures->bones());
        nearFigures->addDrawable(chunk->figures->joints());
        osg::ref_ptr<osg::Geode> farFigures = new osg::Geode;
        farFigures->setStateSet(m_farFigureState.get());
        farFigures->addDrawable(chunk->figures->bones());
        osg::ref_ptr<osg::LOD> figures = new osg::LOD;
        figures->setNodeMask(kFigureMask);
        figures->setRangeMode(osg::LOD::PIXEL_SIZE_ON_SCREEN);
        // OSG measures the chunk's bounding sphere (radius in pixels); near
        // detail from figures about kNearFigurePixels tall.
        const float radius = std::max(0.5f, nearFigures->getBound().radius());
        const float nearPixels = kNearFigurePixels * radius / figure::kFigureHeight;
        figures->addChild(nearFigures.get(), nearPixels, std::numeric_limits<float>::max());
        figures->addChild(farFigures.get(), 0.0f, nearPixels);
        osg::ref_ptr<osg::Geode> labels = new osg::Geode;
        labels->setNodeMask(kLabelMask);
        labels->setStateSet(m_labelState.get());
        labels->addDrawable(chunk->labels->geometry());
        chunk->group = new osg::Group;
        chunk->group->addChild(figures.get());
        chunk->group->addChild(labels.get());
        m_keys->addChild(chunk->group.get());
        m_chunks.push_back(std::move(chunk));
    }
    m_figureWrites = n;
    // Until the view resolves them, each bar is its key alone.
    std::vector<DisplacementKey> bars(n);
    for (int i = 0; i < n; ++i)
        bars[i] = {double(m_frames[i]), double(m_frames[i]), double(m_frames[i])};
    setBars(std::move(bars));
    buildRuler();
    buildGround();
    m_contentBound.expandBy(osg::Vec3(xOf(0), kBarRowY[1] - 0.2f, 0.0f));
    m_contentBound.expandBy(osg::Vec3(xOf(m_frameCount - 1), kPlayheadY, 0.0f));
}

osg::Vec3 TimelineScene::iconAnchor(int index) const
{
    return osg::Vec3(xOf(m_frames[index]), 0.0f, m_iconZ[index]);
}

osg::Vec2 TimelineScene::iconHalfExtent(int index) const
{
    const Chunk& chunk = *m_chunks[index / kChunkSize];
    return chunk.labels->halfExtent(index % kChunkSize);
}

void TimelineScene::writeFigure(const Clip& clip, int index)
{
    const std::vector<Eigen::Vector3d> clipPoints = forwardKinematics(clip.motion, m_frames[index]);
    figure::placePoints(clipPoints, m_space, figure::FigureAlignment::InPlaceFacing, m_topology, m_scratch);
    const osg::Vec3 offset(xOf(m_frames[index]), 0.0f, 0.0f);
    for (osg::Vec3& p : m_scratch)
        p += offset;
    m_chunks[index / kChunkSize]->figures->setPoints(index % kChunkSize, m_scratch);
    ++m_figureWrites;
}

std::vector<int> TimelineScene::updateFrames(const Clip& clip, const DocumentChange& change, int playheadFrame)
{
    std::vector<int> written;
    if (!m_hasClip || clip.motion.frameCount() != m_frameCount)
        return written;
    auto touched = [&](int frame) {
        return std::any_of(change.spans.begin(), change.spans.end(),
                           [&](const FrameSpan& span) { return span.contains(frame); });
    };
    for (const FrameSpan& span : change.spans) {
        // Only the key frames inside the span: binary search, not a scan of
        // every key for every span.
        auto it = std::lower_bound(m_frames.begin(), m_frames.end(), span.first);
        for (; it != m_frames.end() && *it < span.end(); ++it) {
            if (!written.empty() && written.back() == *it)
                continue;
            writeFigure(clip, int(it - m_frames.begin()));
            written.push_back(*it);
        }
    }
    std::sort(written.begin(), written.end());
    written.erase(std::unique(written.begin(), written.end()), written.end());
    if (playheadFrame >= 0 && touched(playheadFrame))
        setPlayhead(clip, playheadFrame);
    return written;
}

void TimelineScene::setSelection(int chosenKeyFrame, const std::vector<int>& selectedKeyFrames)
{
    bool changed = false;
    for (int i = 0; i < keyCount(); ++i) {
        const int frame = m_frames[i];
        const KeyState state = frame == chosenKeyFrame ? KeyState::Chosen
                               : std::binary_search(selectedKeyFrames.begin(), selectedKeyFrames.end(), frame)
                                   ? KeyState::Selected
                                   : KeyState::Normal;
        if (state == m_states[i])
            continue;
        m_states[i] = state;
        Chunk& chunk = *m_chunks[i / kChunkSize];
        chunk.figures->setStyle(i % kChunkSize, styleFor(state));
        chunk.labels->setStyle(i % kChunkSize, labelStyleFor(state));
        changed = true;
    }
    if (changed)
        drawBars();  // bar colours follow the selection (a few vertices per key pose)
}

osg::Vec3 TimelineScene::barPoint(int index, double frame) const
{
    return osg::Vec3(xOf(frame), barRowY(index), kBarZ);
}

osg::Vec3 TimelineScene::barHandle(int index, bool end) const
{
    const DisplacementKey& bar = m_bars[index];
    // A small gap at each end keeps abutting auto bars apart.
    const float gap = std::min(0.04f, 0.25f * (xOf(bar.end) - xOf(bar.start)));
    return end ? barPoint(index, bar.end) - osg::Vec3(gap, 0, 0) : barPoint(index, bar.start) + osg::Vec3(gap, 0, 0);
}

void TimelineScene::setBars(std::vector<DisplacementKey> bars)
{
    bars.resize(m_frames.size());
    m_bars = std::move(bars);
    drawBars();
}

void TimelineScene::drawBars()
{
    osg::ref_ptr<osg::Vec3Array> lines = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> lineColours = new osg::Vec4Array;
    osg::ref_ptr<osg::Vec3Array> handles = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> handleColours = new osg::Vec4Array;
    const osg::Vec4 idle(0.42f, 0.44f, 0.48f, 1.0f);
    const osg::Vec4 idleHandle(0.55f, 0.57f, 0.62f, 1.0f);
    for (int i = 0; i < keyCount(); ++i) {
        const DisplacementKey& bar = m_bars[i];
        const KeyState state = m_states[i];
        const osg::Vec4 colour = state == KeyState::Chosen     ? figure::colour::kChosen
                                 : state == KeyState::Selected ? figure::colour::kSelected
                                                               : idle;
        addLine(*lines, *lineColours, barHandle(i, false), barHandle(i, true), colour);
        // The key's tick, rising towards its figure.
        addLine(*lines, *lineColours, barPoint(i, bar.key), barPoint(i, bar.key) + osg::Vec3(0, 0.22f, 0), colour);
        const osg::Vec4 handle = state == KeyState::Normal ? idleHandle : figure::colour::kBarEnd;
        for (bool end : {false, true}) {
            handles->push_back(barHandle(i, end));
            handleColours->push_back(handle);
        }
    }
    m_barsGeode->removeDrawables(0, m_barsGeode->getNumDrawables());
    m_barsGeode->addDrawable(lineGeometry(lines.get(), lineColours.get(), GL_LINES).get());
    m_barsGeode->addDrawable(lineGeometry(handles.get(), handleColours.get(), GL_POINTS).get());
}

void TimelineScene::buildRuler()
{
    // Ticks at a round number of frames at least 0.3 units apart, labelled
    // every few ticks (about every 1.5 units).
    const int step = niceStep(0.3 / m_unitsPerFrame);
    const int labelStep = niceStep(1.5 / m_unitsPerFrame);
    const int last = m_frameCount - 1;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    const osg::Vec4 colour(0.55f, 0.57f, 0.62f, 1.0f);
    const float z = 0.004f;
    addLine(*v, *c, osg::Vec3(xOf(0), kRulerY, z), osg::Vec3(xOf(last), kRulerY, z), colour);
    m_rulerLabels = std::make_unique<LabelBatch>(m_atlas);
    LabelBatch::Style labelStyle;
    labelStyle.withBackground = false;
    labelStyle.text = osg::Vec4(0.74f, 0.76f, 0.80f, 1.0f);
    for (int f = 0; f <= last; f += step) {
        const bool major = f % labelStep == 0;
        const float length = major ? 0.16f : 0.07f;
        addLine(*v, *c, osg::Vec3(xOf(f), kRulerY, z), osg::Vec3(xOf(f), kRulerY - length, z), colour);
        if (major)
            m_rulerLabels->add(osg::Vec3(xOf(f), kRulerY - 0.3f, 0.03f), f, kRulerLabelHeight, labelStyle);
    }
    osg::ref_ptr<osg::Geode> ruler = new osg::Geode;
    ruler->setStateSet(figure::figureLineState(1.5f, 1.0f).get());
    ruler->addDrawable(lineGeometry(v.get(), c.get(), GL_LINES).get());
    osg::ref_ptr<osg::Geode> labels = new osg::Geode;
    labels->setStateSet(m_labelState.get());
    labels->addDrawable(m_rulerLabels->geometry());
    m_ground->addChild(ruler.get());
    m_ground->addChild(labels.get());
}

void TimelineScene::buildGround()
{
    const float x0 = std::floor(xOf(0) - kGroundMargin);
    const float x1 = std::ceil(xOf(m_frameCount - 1) + kGroundMargin);
    const float y0 = -kGroundHalfDepth, y1 = kGroundHalfDepth;

    // The floor: a slightly lighter slab than the background, pushed back in
    // depth so the grid lines on it never flicker.
    osg::ref_ptr<osg::Vec3Array> fv = new osg::Vec3Array;
    fv->push_back({x0, y0, 0});
    fv->push_back({x1, y0, 0});
    fv->push_back({x1, y1, 0});
    fv->push_back({x0, y1, 0});
    osg::ref_ptr<osg::Vec4Array> fc = new osg::Vec4Array;
    for (int i = 0; i < 4; ++i)
        fc->push_back(osg::Vec4(0.165f, 0.175f, 0.195f, 1.0f));
    osg::ref_ptr<osg::Geometry> floor = lineGeometry(fv.get(), fc.get(), GL_QUADS);
    osg::ref_ptr<osg::Geode> floorGeode = new osg::Geode;
    floorGeode->addDrawable(floor.get());
    osg::StateSet* floorState = floorGeode->getOrCreateStateSet();
    floorState->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    floorState->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    floorState->setAttributeAndModes(new osg::PolygonOffset(1.0f, 1.0f));
    floorState->setRenderBinDetails(-1, "RenderBin");

    // Metre lines, every fifth brighter; a very long timeline gets 10 m ones
    // so the grid stays a few hundred lines.
    const int step = x1 - x0 > 1000.0f ? 10 : 1;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    for (int x = int(x0) / step * step; x <= int(x1); x += step)
        addLine(*v, *c, osg::Vec3(float(x), y0, 0), osg::Vec3(float(x), y1, 0),
                (x / step) % 5 == 0 ? figure::colour::kGridMajor : figure::colour::kGrid);
    for (int y = int(y0); y <= int(y1); ++y)
        addLine(*v, *c, osg::Vec3(x0, float(y), 0), osg::Vec3(x1, float(y), 0),
                y == 0 ? figure::colour::kGridMajor : figure::colour::kGrid);
    osg::ref_ptr<osg::Geode> grid = new osg::Geode;
    grid->addDrawable(lineGeometry(v.get(), c.get(), GL_LINES).get());
    grid->setStateSet(figure::figureLineState(1.0f, 1.0f).get());
    grid->getStateSet()->setRenderBinDetails(-1, "RenderBin");
    m_ground->insertChild(0, grid.get());
    m_ground->insertChild(0, floorGeode.get());
}

void TimelineScene::setPlayhead(const Clip& clip, int frame)
{
    if (!m_hasClip || clip.motion.frameCount() != m_frameCount)
        return;
    frame = std::clamp(frame, 0, m_frameCount - 1);
    // The figure is built once and rewritten in place; the transform carries
    // it along the time axis, so playback changes a matrix and a few points.
    figure::figurePoints(clip.motion, frame, m_space, figure::FigureAlignment::InPlaceFacing, m_topology, m_scratch);
    if (!m_playheadFigure) {
        figure::FigureStyle style;
        style.tint = figure::colour::kPlayhead;
        style.lineWidth = 3.0f;
        style.pointSize = 6.0f;
        m_playheadFigure = figure::makeFigureLines(m_topology, m_scratch, style);
        // The cursor: a line across the floor and a post up to the icons.
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
        osg::Vec4 faint = figure::colour::kPlayhead;
        faint.a() = 0.55f;
        addLine(*v, *c, osg::Vec3(0, kRulerY - 0.2f - kPlayheadY, 0.006f), osg::Vec3(0, 0.0f, 0.006f),
                figure::colour::kPlayhead);
        addLine(*v, *c, osg::Vec3(0, 0.0f, 0.0f), osg::Vec3(0, 0.0f, m_topZ + 0.1f - 0.5f * kIconHeight), faint);
        osg::ref_ptr<osg::Geode> cursor = new osg::Geode;
        cursor->addDrawable(lineGeometry(v.get(), c.get(), GL_LINES).get());
        cursor->setStateSet(figure::figureLineState(2.0f, 1.0f).get());
        m_playheadLabelGeode = new osg::Geode;
        m_playheadLabelGeode->setStateSet(m_labelState.get());
        m_playhead->addChild(m_playheadFigure.get());
        m_playhead->addChild(cursor.get());
        m_playhead->addChild(m_playheadLabelGeode.get());
    } else {
        figure::updateFigureLines(m_playheadFigure.get(), m_scratch);
    }
    // The figure stands behind the key poses' row, so it never hides one.
    for (unsigned d = 0; d < m_playheadFigure->getNumDrawables(); ++d)
        m_playheadFigure->getDrawable(d)->dirtyBound();
    if (frame != m_playheadFrame || m_playheadLabelGeode->getNumDrawables() == 0) {
        m_playheadLabel = std::make_unique<LabelBatch>(m_atlas);
        LabelBatch::Style style;
        style.background = figure::colour::kPlayhead;
        style.text = osg::Vec4(1, 1, 1, 1);
        m_playheadLabel->add(osg::Vec3(0, 0.0f, m_topZ + 0.1f), frame, kIconHeight, style);
        m_playheadLabelGeode->removeDrawables(0, m_playheadLabelGeode->getNumDrawables());
        m_playheadLabelGeode->addDrawable(m_playheadLabel->geometry());
    }
    m_playhead->setMatrix(osg::Matrix::translate(xOf(frame), kPlayheadY, 0.0f));
    m_playheadFrame = frame;
}

}  // namespace kinema
