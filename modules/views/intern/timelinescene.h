#pragma once

#include "labelbatch.h"
#include <views/figuregeometry.h>

#include <document/clip.h>
#include <document/document.h>

#include <osg/BoundingBox>
#include <osg/Geode>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <memory>
#include <set>
#include <vector>

namespace kinema {

// The scene graph of the 3D timeline (TimelineView): a clip's key poses as
// skeleton figures along +X (x proportional to the frame), each with a frame
// number icon above it, interval bars in front of them on the floor, a time
// ruler, a ground grid and a playhead figure behind the row.
//
// Figures stand in place facing the viewer (-Y): root travel and heading are
// taken out, height kept. The time axis owns X; a walk's 10 m of travel would
// otherwise drag figures into their neighbours' slots, and a turning clip
// would show half its poses edge-on. Jumps and crouches still read.
//
// Static geometry in VBOs, batched: chunks of kChunkSize figures share one
// bones and one joints Geometry and one label Geometry, so a 500-pose clip is
// ~100 drawables (not 500 x 31 shapes or 500 osgText labels) and a zoomed-in
// camera still culls whole chunks. Each chunk's figures are an osg::LOD on
// their size on screen: wide anti-aliased bones and round joints when a
// figure is tall enough to show them, 1 px bones when it is a few pixels
// tall (llvmpipe turns every wide or smooth line into triangles on the CPU:
// for 500 far figures that alone was most of the frame). Changes touch only what changed: a pose
// edit rewrites the figures whose frames changed, a selection change rewrites
// colours.
class TimelineScene {
public:
    static constexpr int kChunkSize = 16;
    // Node masks, for picking and tests.
    static constexpr unsigned kFigureMask = 0x1, kLabelMask = 0x2, kBarMask = 0x4, kGroundMask = 0x8,
                              kPlayheadMask = 0x10;
    // Depths (scene Y) of the rows.
    static constexpr float kBarRowY[2] = {-0.50f, -0.70f};
    static constexpr float kRulerY = -1.0f;
    static constexpr float kBarZ = 0.012f;
    static constexpr float kPlayheadY = 0.95f;

    enum class KeyState { Normal, Selected, Chosen };

    TimelineScene();
    ~TimelineScene();
    TimelineScene(const TimelineScene&) = delete;
    TimelineScene& operator=(const TimelineScene&) = delete;

    osg::Group* root() const { return m_root.get(); }

    // Everything for `clip` (nullptr: empty scene).
    void build(const Clip* clip);
    bool isEmpty() const { return m_frames.empty() && !m_hasClip; }
    int keyCount() const { return int(m_frames.size()); }
    const std::vector<int>& keyFrames() const { return m_frames; }
    int indexOf(int keyFrame) const;  // -1 when not a key frame

    // Frame <-> scene X.
    double unitsPerFrame() const { return m_unitsPerFrame; }
    float xOf(double frame) const { return float(frame * m_unitsPerFrame); }
    double frameAt(double x) const { return m_unitsPerFrame > 0 ? x / m_unitsPerFrame : 0.0; }

    // Figures of the key poses whose frames `change` touched, rebuilt from
    // `clip`; returns their key frames (the playhead follows too).
    std::vector<int> updateFrames(const Clip& clip, const DocumentChange& change, int playheadFrame);
    // Highlight: the chosen key frame and the selected ones. Only figures whose
    // state changes are rewritten.
    void setSelection(int chosenKeyFrame, const std::vector<int>& selectedKeyFrames);
    KeyState stateOf(int index) const { return m_states[index]; }
    // Interval bars, one per key pose in key order, as an edit would use
    // them (TimelineView resolves them for the picked joint and selection).
    void setBars(std::vector<DisplacementKey> bars);
    void setPlayhead(const Clip& clip, int frame);
    int playheadFrame() const { return m_playheadFrame; }

    // Where things are, in scene space, for hit tests and tests.
    osg::Vec3 iconAnchor(int index) const;
    osg::Vec2 iconHalfExtent(int index) const;
    DisplacementKey bar(int index) const { return m_bars[index]; }
    osg::Vec3 barPoint(int index, double frame) const;  // on the bar's line
    osg::Vec3 barHandle(int index, bool end) const;     // where an end's handle is drawn
    float barRowY(int index) const { return kBarRowY[index % 2]; }
    osg::Vec3 rulerPoint(double frame) const { return osg::Vec3(xOf(frame), kRulerY, 0.0f); }
    // The key figures, labels and bars (not the grid): what "frame all" shows.
    osg::BoundingBox contentBound() const { return m_contentBound; }
    float labelHeight() const { return m_labelZ; }

    // Counters for tests: how many figures were (re)written since build.
    int figureWrites() const { return m_figureWrites; }

private:
    struct Chunk;
    figure::FigureStyle styleFor(KeyState state) const;
    LabelBatch::Style labelStyleFor(KeyState state) const;
    void writeFigure(const Clip& clip, int index);
    void buildGround();
    void buildRuler();
    void drawBars();

    osg::ref_ptr<osg::Group> m_root;
    osg::ref_ptr<osg::Group> m_keys;    // chunks
    osg::ref_ptr<osg::Group> m_ground;  // floor, grid, ruler
    osg::ref_ptr<osg::Geode> m_barsGeode;
    osg::ref_ptr<osg::MatrixTransform> m_playhead;
    osg::ref_ptr<osg::Geode> m_playheadFigure;
    osg::ref_ptr<osg::StateSet> m_figureState;     // near: wide smooth bones, round joints
    osg::ref_ptr<osg::StateSet> m_farFigureState;  // far: 1 px bones only
    osg::ref_ptr<osg::StateSet> m_labelState;
    DigitAtlas m_atlas;

    bool m_hasClip = false;
    figure::FigureTopology m_topology;
    figure::SceneSpace m_space;
    std::vector<int> m_frames;
    std::vector<KeyState> m_states;
    std::vector<DisplacementKey> m_bars;
    std::vector<std::unique_ptr<Chunk>> m_chunks;
    std::unique_ptr<LabelBatch> m_playheadLabel;
    std::unique_ptr<LabelBatch> m_rulerLabels;
    osg::ref_ptr<osg::Geode> m_playheadLabelGeode;
    double m_unitsPerFrame = 1.0 / 30.0;
    int m_frameCount = 0;
    float m_labelZ = 2.0f;  // the icons' lower row
    float m_topZ = 2.0f;    // above every icon
    std::vector<float> m_iconZ;
    int m_playheadFrame = -1;
    int m_figureWrites = 0;
    osg::BoundingBox m_contentBound;
    std::vector<osg::Vec3> m_scratch;
};

}  // namespace kinema
