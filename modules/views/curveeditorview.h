#pragma once

#include <document/clip.h>
#include <document/documenttree.h>
#include <views/viewsexport.h>

#include <QCborMap>
#include <QPointF>
#include <QRectF>
#include <QWidget>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace kinema {

class CurveEditorCache;
class CursorTimingLane;
struct CursorTimingDrag;
struct DocumentChange;
class Workbench;

// The channels of the selected joint (the root when none is selected) over
// time, drawn with QPainter: its local Euler angles in its own rotation order
// as X/Y/Z curves in a rotation lane and, for a joint with position channels,
// its translation in a second lane. Key pose frames, the interval bars of the
// selected key poses and the playhead are marked; the time ruler sets the
// current frame. Dragging a curve's handle at a selected key frame changes
// that angle at that key pose through the workbench's PoseEditHandler.
//
// When a pose-tree node was selected more recently than a clip or joint and
// its cursor has keys, the editor shows that node's cursor timing instead
// (CursorTimingLane): path time over play time, both in the tree's frames,
// with a handle at each cursor key. Dragging a handle along play time
// re-times that key and nothing else, one "cursor-timing" operation per
// drag (Spatial keyframes with mocap, §III.C). Selecting a clip or joint
// again brings the joint's channels back.
//
// Mouse: wheel zooms time around the cursor, ctrl+wheel the value axis of the
// lane under the cursor, shift+wheel pans time, middle drag pans; F frames
// all; clicking a legend entry hides or shows its curve.
class KINEMA_VIEWS_EXPORT CurveEditorView : public QWidget {
    Q_OBJECT
public:
    enum Channel { RotationX, RotationY, RotationZ, TranslationX, TranslationY, TranslationZ, ChannelCount };
    enum class Lane { Rotation, Translation };

    explicit CurveEditorView(Workbench& workbench, QWidget* parent = nullptr);
    ~CurveEditorView() override;

    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    ClipId shownClip() const { return m_clip; }  // kNoClip while a cursor timing is shown
    int shownJoint() const;                      // -1 when nothing is shown
    bool hasChannel(Channel channel) const;
    bool isChannelVisible(Channel channel) const { return m_visible[channel]; }
    void setChannelVisible(Channel channel, bool visible);

    // The cached value of a channel at a frame: degrees for rotations, clip
    // units for translations.
    double sample(Channel channel, int frame) const;
    int sampleCount() const;
    // Frames the last update from Document::changed recomputed.
    int lastRecomputedFrames() const { return m_lastRecomputed; }

    // The cursor timing channel, when shown (see the class comment).
    bool showsCursorTiming() const { return m_timing != nullptr; }
    PoseTreeId timingTree() const;
    PoseTreeNodeId timingNode() const;
    int timingKeyCount() const;
    // A cursor key's handle, in widget coordinates.
    QPointF timingKeyPoint(int key) const;
    // The timing as drawn: path frame at a play frame.
    double timingPathFrame(double playFrame) const;
    // How often the shown node's cursor was read from the document.
    int timingLoads() const { return m_timingLoads; }
    // The title of a lane's legend: the joint, or the node whose timing it is.
    QString legendTitle(Lane lane) const;

    // The visible time range, in frames (fractional).
    double firstVisibleFrame() const { return m_firstFrame; }
    double lastVisibleFrame() const { return m_lastFrame; }
    void setVisibleFrames(double first, double last);
    // The value range of a lane.
    // Where a lane's legend is drawn (widget coordinates): it never leaves
    // the lane, so the value axis beside it stays readable.
    QRectF legendRect(Lane lane) const;
    double valueMin(Lane lane) const { return m_valueRange[laneIndex(lane)][0]; }
    double valueMax(Lane lane) const { return m_valueRange[laneIndex(lane)][1]; }
    void setValueRange(Lane lane, double min, double max);
    // Fits the whole clip and every visible curve (the F key).
    void frameAll();

    // Layout, in widget coordinates, for tests and tools.
    QRectF rulerRect() const;
    QRectF laneRect(Lane lane) const;  // empty when the lane is not shown
    QPointF pointAt(Channel channel, double frame, double value) const;
    QPointF samplePoint(Channel channel, int frame) const { return pointAt(channel, frame, sample(channel, frame)); }
    double frameAtX(double x) const;

signals:
    void visibleRangeChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct Drag;
    struct Layout {
        QRectF ruler, bars, rotation, translation;
    };
    struct LegendLayout {
        QRectF box;  // empty when the lane is not shown
        QString title;
        QRectF titleRect;
        std::vector<std::pair<int, QRectF>> entries;  // channel and its hit area
    };
    LegendLayout legendLayout(int lane, const Layout& l) const;
    static int laneIndex(Lane lane) { return lane == Lane::Rotation ? 0 : 1; }
    static Lane laneOf(Channel channel) { return channel >= TranslationX ? Lane::Translation : Lane::Rotation; }

    const Clip* clip() const;
    void showSelection();  // follows the selection's clip and joint, or node
    bool nothingShown() const;
    // The last frame of what is shown (clip frames, or the timing's play frames).
    double contentLastFrame() const;
    bool playheadShown() const;

    // The cursor timing mode (intern/curveeditortiming.cpp).
    // Shows the selected node's timing when it is the one to show; false
    // when it is not (and no timing is shown). `reload` reads the cursor
    // again when the node shown stays.
    bool showNodeTiming(bool reload);
    void leaveTiming();
    // The joint's channels go (a timing is shown); they are read again when they come back.
    void dropJointChannels();
    // Tree changes: true when the change was a tree's (clips are unaffected).
    bool onTreeChanged(const DocumentChange& change);
    int timingHandleAt(const QPointF& point) const;
    void beginTimingDrag(int key, const QPointF& pos);
    void sendTimingStep(const QPointF& pos, bool free);
    void showTimingHover(int key);
    void paintTiming(QPainter& painter, const Layout& l) const;
    void onDocumentChanged(const DocumentChange& change);
    void fitValues(Lane lane);
    void fitUnzoomedValues();  // every lane the user has not zoomed or panned
    void applyValueRange(Lane lane, double min, double max);
    Layout layout() const;
    double xOfFrame(double frame) const;
    double yOfValue(Lane lane, double value) const;
    double valueAtY(Lane lane, double y) const;
    // The lane under a widget point, or -1.
    int laneAt(const QPointF& point) const;
    // The draggable key handle under a point: {channel, key frame}, channel -1
    // when none.
    std::pair<int, int> handleAt(const QPointF& point) const;
    int legendEntryAt(const QPointF& point) const;
    void zoomTime(double factor, double aroundFrame);
    void zoomValue(Lane lane, double factor, double aroundValue);
    void setCurrentFrameAt(double x);
    void sendDragStep(double value);

    // The clip's key frames inside the visible range.
    std::pair<std::vector<int>::const_iterator, std::vector<int>::const_iterator> visibleKeys() const;
    void paintRuler(QPainter& painter, const Layout& l) const;
    void paintLane(QPainter& painter, const Layout& l, Lane lane) const;
    // A lane's background, time grid, value grid and value labels.
    void paintGrid(QPainter& painter, const QRectF& r, Lane lane, bool degrees) const;
    void paintPlayhead(QPainter& painter, const Layout& l, double bottom) const;
    // A lane's border and its title, over the curves.
    void paintLaneFrame(QPainter& painter, const QRectF& r, const QString& title) const;
    void paintCurve(QPainter& painter, const QRectF& lane, Channel channel) const;
    void paintKeys(QPainter& painter, const Layout& l) const;
    void paintLegend(QPainter& painter, const Layout& l) const;

    Workbench& m_workbench;
    std::unique_ptr<CurveEditorCache> m_cache;
    ClipId m_clip = kNoClip;
    double m_firstFrame = 0.0;
    double m_lastFrame = 100.0;
    std::array<std::array<double, 2>, 2> m_valueRange{{{-180.0, 180.0}, {-1.0, 1.0}}};
    std::array<bool, ChannelCount> m_visible{true, true, true, true, true, true};
    // A lane the user zoomed or panned keeps its range; the others follow
    // the data on every change (edits, another joint, resizes).
    std::array<bool, 2> m_valuesZoomed{false, false};
    int m_lastRecomputed = 0;

    // The cursor timing shown instead of the joint's channels, or null.
    std::unique_ptr<CursorTimingLane> m_timing;
    std::unique_ptr<CursorTimingDrag> m_timingDrag;
    // The node selection changed after the clip and joint selection did.
    bool m_followNode = false;
    int m_timingLoads = 0;
    // m_hover's channel for a cursor key's handle.
    static constexpr int kTimingHandle = ChannelCount;

    enum class Gesture { None, Playhead, Pan, Key, TimingKey };
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    double m_panFirstFrame = 0.0;
    double m_panLastFrame = 0.0;
    int m_panLane = -1;
    std::array<double, 2> m_panValues{};
    std::unique_ptr<Drag> m_drag;
    std::pair<int, int> m_hover{-1, -1};
};

}  // namespace kinema
