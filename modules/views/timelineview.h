#pragma once

#include <document/clip.h>
#include <views/viewsexport.h>

#include <QCborMap>
#include <QElapsedTimer>
#include <QPointF>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <map>
#include <memory>
#include <utility>
#include <vector>

class QLabel;
class QSpinBox;
class QToolButton;

namespace kinema {

class OsgViewport;
class TimelineOverview;
class TimelineScene;
class Workbench;
struct DocumentChange;
struct OrbitCamera;

// The 3D timeline (Timeline-based motion editing, §3 and Figure 2): the key poses of the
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
//   pans, the wheel zooms towards the cursor, F frames the whole clip, R
//   resets the view; Page Up / Page Down go to the previous / next key pose.
// - Under the view, an overview strip of the whole clip shows where the view
//   is; a click there goes to that frame. The view pans along time to keep
//   the playhead on screen.
// - Each clip keeps its own camera (saved with the view state); a clip seen
//   for the first time opens with a readable window of key poses.
//
// Follows the document: frames changed -> only the figures of changed key
// frames are rewritten; key poses changed -> rebuilt (or only the bars, when
// just a bar moved); selection -> colours. Renders on demand only.
class KINEMA_VIEWS_EXPORT TimelineView : public QWidget {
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
    // The whole clip, from the default angle.
    void frameAll();
    // The default angle, showing a readable window of key poses around the
    // playhead (the whole clip when it has few key poses): how a clip opens.
    void resetView();
    // Moves the playhead to the next (+1) or previous (-1) key pose.
    void stepKeyPose(int direction);
    // Frames the 3D view shows along the time axis, as [first, last].
    std::pair<double, double> shownFrames() const;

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
    void resetCameraAngle();
    void reframe();                   // as the clip was last framed: all, or the window
    void showClipCamera();            // the shown clip's own camera, or its first framing
    void keepFrameInView(int frame);  // pans along time when the frame is off screen
    QString cameraKey() const;        // which saved camera belongs to the shown clip
    void applySelection();
    void updateBars();  // they follow the picked joint's movement and the selection
    void updatePlayhead();
    void updateToolBar();
    void onDocumentChanged(const DocumentChange& change);
    void onFramesChanged(const DocumentChange& change);
    void onKeyPosesChanged(const std::vector<int>& changedKeys);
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
    TimelineOverview* m_overview = nullptr;
    // Cameras of the clips shown in this view (by clip id while the document
    // lives) and those restored from a saved state (by cameraKey()), so each
    // clip comes back as the user left it and a new one opens framed.
    std::map<ClipId, QCborMap> m_clipCameras;
    std::map<QString, QCborMap> m_savedCameras;
    bool m_userMovedCamera = false;
    bool m_framedAll = false;
    // Each key pose's own bar for m_ownBarsJoint (selected ones are
    // resolved again on each selection, as editBars holds or meets them).
    std::vector<DisplacementKey> m_ownBars;
    std::vector<bool> m_staleBars;  // per key pose: its own bar must be resolved again
    int m_ownBarsJoint = -2;
    QTimer m_playTimer;
    QElapsedTimer m_playClock;
    int m_playStartFrame = 0;
    std::vector<int> m_lastRewritten;
    int m_rebuilds = 0;
};

}  // namespace kinema
