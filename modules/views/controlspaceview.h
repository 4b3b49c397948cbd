#pragma once

#include <document/documenttree.h>
#include <views/osgviewport.h>
#include <views/viewsexport.h>

#include <Eigen/Core>

#include <QCborMap>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <QPointF>
#include <QRectF>
#include <QTimer>

#include <memory>
#include <optional>
#include <span>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QToolBar;
class QToolButton;

namespace kinema {

class ClipFrameSource;
class ControlSpaceScene;
class Workbench;
struct DocumentChange;
struct OrbitCamera;
struct TopDownCamera;

// The control space of the selection's current pose tree node (Spatial pose
// trees, §3; Spatial keyframes with mocap, §III): its targets as markers
// (own targets blue, targets fed by child nodes green, targets of edit
// branches orange; the selected target gold), the cursor (red cross hairs),
// the main cursor path with its keys as dots and each branch's path in a
// colour of its own. A 2D node is seen straight down its plane
// (orthographic); a 3D node through an orbit camera. The character posed at
// the cursor stands in an inset in the lower right corner; target poses
// show as small figures on their markers, on hover or always.
//
// Mouse: a left press on a marker selects its target and dragging it moves
// it ("move-target" operations sharing one drag id: one undo step; with LAMP
// on, "relocate" with "others": "lamp", so the other markers follow). A
// left press elsewhere puts the cursor there and dragging moves it freely
// (not an edit): the character follows live. With Record on, that drag is
// recorded at the tree's frame rate, thinned, and on release becomes the
// node's cursor path ("cursor-path"). Camera: the wheel zooms towards the
// mouse; right drag orbits a 3D space (pans a 2D one), middle drag or
// Alt + left drag pans; F frames everything; a right click without a drag
// opens the context menu with the actions of the tool bar.
//
// Time: the cursor follows the node's cursor track at the selection's
// current frame (currentFrame x the tree's frame time), and the character
// is then what the node plays there (SpatialPoseTree::evaluate); a free
// cursor gives poseAt(node, cursor, time). Play runs that time forwards at
// the tree's frame rate (looping over the track) without moving the
// selection's frame; a new current frame or Play puts a free cursor back
// on its track.
//
// Follows the document: markers are rewritten only when a change names the
// shown node's targets, paths when it names its cursor or branches; the
// character is evaluated again after any change of the tree (a child's
// output feeds this node). A cursor move evaluates one pose and updates
// the cursor's transform and the figure's vertex array; the scene graph is
// not rebuilt.
//
// Motions on the tree (Spatial pose trees, §4.1-§4.2): the path that plays
// (the main path or a branch, chosen in the tool bar) is drawn highlighted,
// and Play, scrubbing and Bake to Clip follow it. Shift + drag along it
// selects frames F0..F1, Shift + click inside them the edited frame F (the
// middle by default); Edit Motion puts the current frame of the selected
// clip there as a branch (interpolate or displace; a branch chosen goes on
// being edited), Blend Branches mixes two paths, Delete Branch removes the
// chosen one, Bake to Clip plays it into a new clip of the document, which
// is then selected.
class KINEMA_VIEWS_EXPORT ControlSpaceView : public OsgViewport {
    Q_OBJECT
public:
    enum class Action {
        Play,
        Record,
        Lamp,
        AlwaysShowPoses,
        AddTarget,
        AddChildTarget,
        SuggestLocation,
        AcceptSuggestion,
        BestView,
        FrameAll,
        EditMotion,
        BlendBranches,
        DeleteBranch,
        BakeToClip,
        AddKeyPoseTarget,
    };
    // Frames of the played path (SpatialPoseTree::play's grid): F0..F1 and F.
    struct FrameRange {
        int from = 0, to = 0, frame = 0;
    };
    struct EditChoice {
        bool displace = false;
        QString branch;         // a new branch's name; ignored when a branch plays (it is edited further)
        bool atCursor = false;  // the pose at the cursor, else where it fits best (§3.1)
    };

    explicit ControlSpaceView(Workbench& workbench, QWidget* parent = nullptr);
    ~ControlSpaceView() override;

    // Cameras (one for 2D nodes, one for 3D ones) and the toggles.
    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    // --- what is shown ---
    PoseTreeId shownTree() const { return m_tree; }
    PoseTreeNodeId shownNode() const { return m_node; }
    int shownDims() const { return m_dims; }  // 0 when nothing is shown
    int markerCount() const;
    double time() const { return m_time; }
    Eigen::Vector3d cursor() const { return m_cursor; }
    bool cursorIsFree() const { return m_freeCursor; }
    // The pose drawn in the inset and its figure's scene points.
    const Pose& shownPose() const { return m_pose; }
    std::span<const osg::Vec3> figurePoints() const;
    // Children of the shown node that feed none of its targets yet.
    std::vector<PoseTreeNodeId> freeChildren() const;
    std::optional<Eigen::Vector3d> suggestion() const { return m_suggestion; }
    int targetFigureCount() const;  // small target figures drawn
    int branchPathCount() const;    // branch paths drawn

    // --- motions on the tree ---
    // The path that plays: empty for the main path, else a branch's name.
    QString playedPath() const;
    void setPlayedPath(const QString& branch);
    QComboBox* playedPathChooser() const;
    int pathFrameCount() const;  // frames of the node's motion, 0 without a path
    QPointF projectedPathFrame(int frame) const;
    std::optional<FrameRange> frameRange() const;
    void setFrameRange(const std::optional<FrameRange>& range);  // clamped; F0 < F1
    // The edits, without asking (the actions ask first); false and
    // operationFailed when refused.
    bool editMotion(const EditChoice& choice);
    bool blendPaths(const QString& a, const QString& b, double weight, const QString& name);
    bool deleteBranch();
    bool bakeToClip();

    // --- where things are, in widget coordinates ---
    QPointF projectedPoint(const Eigen::Vector3d& at) const;
    QPointF projectedTarget(int target) const;
    // Where marker `index` is drawn (the scene's copy of the target's place).
    QPointF projectedMarker(int index) const;
    QPointF projectedCursor() const { return projectedPoint(m_cursor); }
    // The target whose marker is under a widget point (nearest within a few
    // pixels), or -1.
    int targetAt(const QPointF& position) const;
    // The control-space point under a widget point: on the plane of a 2D
    // space, or on the plane through `depthOf` facing the camera in 3D.
    std::optional<Eigen::Vector3d> pointAt(const QPointF& position, const Eigen::Vector3d& depthOf) const;

    // --- toggles ---
    bool isLampOn() const;
    void setLampOn(bool on);
    bool isRecording() const;
    void setRecording(bool on);
    bool isPlaying() const { return m_playTimer.isActive(); }
    void setPlaying(bool on);
    bool alwaysShowsTargetPoses() const;
    void setAlwaysShowTargetPoses(bool on);
    QAction* action(Action which) const;
    QToolBar* toolBar() const { return m_toolBar; }

    // Counters and costs, for tests and benches: marker arrays rewritten
    // (same count) and rebuilt (new count), and the CPU time of the last
    // cursor move (evaluation and scene update, ms).
    int markerUpdates() const;
    int markerRebuilds() const;
    double lastCursorMoveMilliseconds() const { return m_lastMoveMs; }

public slots:
    // A free cursor at `at` (clamped to the node's dimensions).
    void setCursorPosition(const Eigen::Vector3d& at);
    // The cursor back on the node's track at the current time.
    void followTrack();
    // A target at the cursor with the current frame of the selection's clip
    // ("add-target"; the pose named by file and frame when the clip's file
    // holds that frame exactly).
    void addTargetFromCurrentFrame();
    // The key pose the pose editor shows (chosen on the timeline), which
    // stays while the current frame moves on.
    void addTargetFromChosenKeyPose();
    // A target at the cursor fed by child node `child`.
    void addTargetFromChild(PoseTreeNodeId child);
    // Where the current frame's pose fits the space best (§3.1), shown as a
    // ghost marker until accepted, cleared, or the node changes.
    void suggestLocation();
    void acceptSuggestion();
    void clearSuggestion();
    // §3.3 for a 3D node: the targets rearranged (k-means clusters turned to
    // the image plane, centred and scaled to the view) for the current
    // camera; one undo step.
    void bestView(int clusters = 1);
    void frameAll();

signals:
    // The cursor moved (free or following), with the pose drawn.
    void cursorMoved();

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void paintGL() override;

private:
    struct Drag;
    struct Recording;
    const DocumentTree* documentTree() const;
    const SpatialPoseTree* tree() const;
    const PoseTreeNode* node() const;

    void buildToolBar();
    void updateActions();
    void showSelection();
    void onDocumentChanged(const DocumentChange& change);
    void rebuildAll();
    void rebuildMarkers();
    void rebuildPaths();
    void rebuildTargetFigures();
    void updateHighlights();
    void updateHover(int target);
    void updateSpace();  // the figure space from the tree's first clip
    void updateStatus();
    void onCurrentFrameChanged();
    void stepPlayback();
    void moveCursor(const Eigen::Vector3d& at, bool free);
    void evaluateFigure();  // and publishes the cursor (SelectionModel::setNodeCursor)
    void followSharedCursor();

    void applyCamera();
    void userMovedCamera();
    bool runOperation(const QJsonObject& operation);
    QJsonObject operation(const char* action) const;
    QJsonArray position(const Eigen::Vector3d& at) const;
    // The "pose" of the selection's clip at the current frame, or nothing
    // (and operationFailed says why).
    std::optional<QJsonObject> currentFramePose();
    // A frame of the selected clip as a "pose" parameter; a message and
    // nothing when there is no clip or it is of another skeleton.
    std::optional<QJsonObject> clipFramePose(int frame);
    // "add-target" at `at` with `source` ("pose" or "child") set to `value`.
    void addTargetAt(const Eigen::Vector3d& at, const QString& source, const QJsonValue& value);
    void fillChildMenu(QMenu* menu);  // the children that feed no target yet

    struct MotionTools;
    void buildMotionTools();
    void refreshMotionTools();  // the chooser's entries, then drawPathHighlights
    void drawPathHighlights();  // the played path and the selected frames
    double pathFrameTime(int frame) const;
    void updateMotionActions(const PoseTreeNode* node, bool clip);
    const CursorTrack* playedTrack() const;  // null without a node
    std::string playedBranch() const;
    std::vector<int> pathFramesNear(const QPointF& position, double withinPixels) const;  // nearest first
    void askEditMotion();
    void askBlend();
    bool beginRangeDrag(const QPointF& position, Drag& drag);
    void dragRange(const QPointF& position);
    void finishRangeDrag(const Drag& drag);

    void dragMarker(const QPointF& position);
    void dragCursor(const QPointF& position);
    // A key of the recording at the clock's frame: for a mouse move, or
    // (the timer) for a mouse held still.
    void recordSample(bool moved);
    void finishRecording();
    void showContextMenu(const QPoint& position);
    double viewHeight() const;
    int insetSide() const;    // device pixels
    QRectF freeArea() const;  // what neither the tool bar nor the inset covers, logical pixels

    Workbench& m_workbench;
    std::unique_ptr<ControlSpaceScene> m_scene;
    std::unique_ptr<OrbitCamera> m_orbit;
    std::unique_ptr<TopDownCamera> m_topDown;
    std::unique_ptr<ClipFrameSource> m_frames;
    QToolBar* m_toolBar = nullptr;
    QToolButton* m_childButton = nullptr;
    std::vector<QAction*> m_actions;
    QLabel* m_hint = nullptr;
    QLabel* m_status = nullptr;

    PoseTreeId m_tree = kNoPoseTree;
    PoseTreeNodeId m_node = kNoPoseTreeNode;
    int m_dims = 0;
    struct Space;
    std::unique_ptr<Space> m_space;  // how figures of the tree's skeleton are placed
    std::unique_ptr<MotionTools> m_motion;

    double m_time = 0.0;
    Eigen::Vector3d m_cursor = Eigen::Vector3d::Zero();
    bool m_freeCursor = false;
    Pose m_pose;
    std::vector<Eigen::Vector3d> m_clipPoints;
    std::vector<osg::Vec3> m_scenePoints;
    int m_hovered = -1;
    std::optional<Eigen::Vector3d> m_suggestion;
    std::optional<QJsonObject> m_suggestionPose;
    bool m_bulkEdit = false;       // several operations in a row: refresh once after them
    bool m_sharingCursor = false;  // publishing the cursor, or showing another window's

    std::unique_ptr<Drag> m_drag;
    std::unique_ptr<Recording> m_recording;
    QTimer m_recordTimer;
    QTimer m_playTimer;
    QElapsedTimer m_playClock;
    double m_playStart = 0.0;

    bool m_cameraRestored = false;
    PoseTreeNodeId m_restoredNode = kNoPoseTreeNode;
    PoseTreeId m_restoredTree = kNoPoseTree;
    double m_lastMoveMs = 0.0;
    QSize m_paintedSize;
};

}  // namespace kinema
