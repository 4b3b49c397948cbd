#pragma once

#include <document/clip.h>

#include <QCborMap>
#include <QElapsedTimer>
#include <QPointF>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

class QLabel;
class QSpinBox;
class QToolButton;

namespace kinema {

class OsgViewport;
class TimelineScene;
class Workbench;
struct FramesChange;
struct OrbitCamera;

// The 3D timeline (the timeline seed's §3 and Figure 2): the key poses of the
// selection's clip (the document's first clip when none is selected) as
// skeleton figures along a time axis, each with an icon above it showing its
// frame number; interval bars on the floor in front of them; a playhead
// figure at the current frame.
//
// - Click an icon: choose that key pose (SelectionModel::chooseKeyPose, which
//   selects the similar ones too); shift-click: add or remove it.
//   Gold = chosen, green = selected with it.
// - Drag an interval bar's red end: moves that end (one undo step per drag).
// - Space plays / pauses at the clip's frame rate, Left / Right step a frame,
//   Home / End jump; the frame field in the tool bar sets the frame.
// - Left or right drag on empty space orbits, middle drag (or shift + left)
//   pans, the wheel zooms towards the cursor, F frames the whole timeline.
//
// Follows the document: frames changed -> only the figures of changed key
// frames are rewritten; key poses changed -> rebuilt (or only the bars, when
// just a bar moved); selection -> colours. Renders on demand only.
class TimelineView : public QWidget {
    Q_OBJECT
public:
    explicit TimelineView(Workbench& workbench, QWidget* parent = nullptr);
    ~TimelineView() override;

    // The camera (and nothing of the document).
    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    ClipId shownClip() const { return m_clip; }
    int figureCount() const;
    OsgViewport* viewport() const { return m_viewport; }
    QSpinBox* frameField() const { return m_frameField; }

    bool isPlaying() const { return m_playTimer.isActive(); }
    void setPlaying(bool playing);
    void frameAll();

    // Where things appear, in viewport widget coordinates (for tests and
    // tools); a default point when the key frame is not shown.
    QPointF iconPosition(int keyFrame) const;
    QPointF barEndPosition(int keyFrame, bool end) const;
    // What is under a viewport point: the key frame whose icon is there, or
    // -1; the bar end there (key frame and which end), or false.
    int iconAt(const QPointF& position) const;
    bool barEndAt(const QPointF& position, int* keyFrame, bool* end) const;

    // For tests: the key frames whose figures the last framesChanged rewrote,
    // and how many full rebuilds happened.
    const std::vector<int>& lastRewrittenFigures() const { return m_lastRewritten; }
    int rebuildCount() const { return m_rebuilds; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    struct Drag;
    const Clip* clip() const;
    void followSelection();  // picks the clip to show
    void rebuild();
    void applyCamera();
    void applySelection();
    void updatePlayhead();
    void updateToolBar();
    void onFramesChanged(const FramesChange& change);
    void onKeyPosesChanged(ClipId clip);
    void onCurrentFrameChanged(int frame);
    void stepPlayback();
    void setCurrentFrame(int frame);
    void claimClip();  // makes the shown clip the selection's clip
    void chooseAt(int keyFrame, bool toggle);
    void dragBarEnd(const QPointF& position);
    double frameAlongBar(const QPointF& position, int index) const;  // NaN when undefined
    bool handleMouse(QEvent* event);
    bool handleKey(QKeyEvent* event);

    Workbench& m_workbench;
    OsgViewport* m_viewport = nullptr;
    QToolButton* m_playButton = nullptr;
    QSpinBox* m_frameField = nullptr;
    QLabel* m_frameCountLabel = nullptr;
    QLabel* m_clipLabel = nullptr;
    std::unique_ptr<TimelineScene> m_scene;
    std::unique_ptr<OrbitCamera> m_camera;
    std::unique_ptr<Drag> m_drag;
    ClipId m_clip = kNoClip;
    std::vector<int> m_shownKeyFrames;
    bool m_cameraRestored = false;
    bool m_userMovedCamera = false;
    QTimer m_playTimer;
    QElapsedTimer m_playClock;
    int m_playStartFrame = 0;
    std::vector<int> m_lastRewritten;
    int m_rebuilds = 0;
};

}  // namespace kinema
