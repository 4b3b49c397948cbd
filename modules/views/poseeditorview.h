#pragma once

#include <document/clip.h>
#include <document/documenttree.h>
#include <views/viewsexport.h>

#include <Eigen/Geometry>

#include <QCborMap>
#include <QPointF>
#include <QWidget>

#include <array>
#include <memory>

class QDoubleSpinBox;
class QLabel;
class QGroupBox;
class QScrollArea;
class QSplitter;
class QToolButton;

namespace kinema {

class JointLimitsEditor;
class JointTree;
class OsgViewport;
class PoseEditorScene;
struct OrbitCamera;
struct DocumentChange;
class Workbench;

// The editing window of Timeline-based motion editing (§4.1.1): the chosen key pose,
// large, over the clip's floor. A click picks a joint (SelectionModel::
// setJoint); the picked joint gets three rotation rings about its local X, Y
// and Z axes, and dragging a ring turns the joint about that axis. Three
// numeric fields show and edit the joint's local Euler angles in its own
// rotation order; the joint's limits are shown beside them (and as shaded
// arcs on the rings) and edited below. Rotations go to the workbench as pose
// edit gestures, which the registry hands to the technique that takes them;
// without one (the technique is not loaded) the rings and fields are
// disabled and say why. Without a chosen key pose the current frame is
// shown, read-only.
//
// A pose tree node (Spatial pose trees, §3) selected after the last clip, key
// pose or joint is shown instead, read-only: its output where the Control
// Space's cursor is (SelectionModel::nodeCursor: free, poseAt there; on a
// path, what the node plays at the cursor's time), over the floor of the
// tree's first clip. Joints are picked here without touching the
// selection's joint, which belongs to its clip; the fields show the picked
// joint's angles in that pose. It follows the cursor live, and is evaluated
// again only when a change touches the node or a node under it (their
// outputs feed it). Selecting a clip, key pose or joint shows the clip again.
//
// Camera: left drag on empty space orbits, middle drag (or shift + left)
// pans, the wheel zooms towards the cursor, F or Frame fits the figure, Reset
// View goes back to the three-quarter front view. Until the user moves the
// camera it follows the figure: every new frame or clip, and every resize,
// fits the pose's bounding sphere. Hovering a joint rings it and names it;
// the joint tree beside the view picks by name. A splitter shares the width
// between the view and the side (tree, angles, limits), which scrolls when
// narrow, so the view keeps most of a narrow dock.
class KINEMA_VIEWS_EXPORT PoseEditorView : public QWidget {
    Q_OBJECT
public:
    explicit PoseEditorView(Workbench& workbench, QWidget* parent = nullptr);
    ~PoseEditorView() override;

    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    ClipId shownClip() const { return m_clip; }
    int shownFrame() const { return m_frame; }  // -1 when nothing is shown
    // True when the shown pose is the chosen key pose and a technique takes
    // pose edits.
    bool isEditable() const;
    // Why the rotation tools are disabled (empty when they are not).
    QString disabledReason() const;

    // The node shown (kNoPoseTreeNode when a clip is), its tree and the pose
    // on screen: the node's output at the shared cursor.
    bool showsNode() const;
    PoseTreeId shownTree() const;
    PoseTreeNodeId shownNode() const;
    const Pose* shownNodePose() const;  // null unless showsNode()
    int shownJoint() const { return m_ringJoint; }
    // The node's poses evaluated so far (the tests read it: an unrelated
    // change evaluates none).
    quint64 nodeEvaluations() const;

    OsgViewport* viewport() const { return m_viewport; }
    QSplitter* splitter() const { return m_splitter; }
    QScrollArea* panelArea() const { return m_panelArea; }
    JointTree* jointTree() const { return m_tree; }
    QToolButton* frameButton() const { return m_frameButton; }
    QToolButton* resetViewButton() const { return m_resetButton; }
    QLabel* hoverLabel() const { return m_hoverLabel; }
    int hoverJoint() const { return m_hoverJoint; }
    const OrbitCamera& camera() const { return *m_camera; }
    bool cameraMovedByUser() const { return m_userMovedCamera; }
    // Frames redrawn after document changes so far (the bench reads it: an
    // edit away from the shown frame redraws none).
    quint64 redrawnFrames() const { return m_redrawnFrames; }
    QDoubleSpinBox* angleField(int axis) const { return m_fields[axis]; }
    QLabel* rangeLabel(int axis) const { return m_ranges[axis]; }
    JointLimitsEditor* limitsEditor() const { return m_limits; }

    // Where things appear in viewport widget coordinates, for tests and tools.
    QPointF projectedJoint(int joint) const;
    QPointF projectedRingPoint(int axis, double angleRadians) const;
    QPointF projectedRingCentre() const { return projectedJoint(m_ringJoint); }
    // The ring under a viewport point (0 = X), or -1.
    int ringAt(const QPointF& position) const;
    // The joint a click at a viewport point would pick, or -1: the nearest
    // joint centre on screen within kJointPickPixels device pixels (or its
    // drawn sphere, when larger), a larger joint winning near-ties so a
    // finger does not take a click meant for the wrist.
    int jointAt(const QPointF& position) const;
    // A joint's drawn sphere radius on screen, logical pixels.
    double projectedJointRadius(int joint) const;

    // Camera: the eye at `yaw` degrees about Z from +X and `pitch` above the
    // floor, `distance` from the centre; counts as the user's camera.
    void setCamera(double yaw, double pitch, double distance);
    // Fits the shown pose at the current angle and follows the figure again.
    void frameFigure();
    // The default angle (three-quarter front), framed.
    void resetView();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct RingDrag;
    struct NodeView;
    const Clip* clip() const;
    // What is on screen: the clip's motion, or the node's pose as one frame.
    const Motion* shownMotion() const;
    void connectSelection();
    void showSelection();      // chooses what pose to show from the selection
    bool showNodeSelection();  // false when no node is to be shown
    void leaveNode();
    void evaluateNode();  // the node's pose at the shared cursor, drawn
    void updateNodeTitle();
    bool nodeDocumentChanged(const DocumentChange& change);  // true when a node is shown
    bool touchesShownSubtree(const DocumentChange& change) const;
    // A click or the joint tree picked `joint`: the selection's joint for a
    // clip, the view's own for a node.
    void pickJoint(int joint);
    void onDocumentChanged(const DocumentChange& change);
    void rebuildScene();  // figure and rings from the document
    void updateRings();
    void updateFields();
    void updateEnabled();
    void applyCamera();
    void fitCamera();     // frames the pose, keeps the angle
    void followFigure();  // fitCamera unless the user moved it
    void userMovedCamera();
    void setHover(int joint);
    void placeHoverLabel();
    // Shares the width between view and side by default, until the user
    // drags the splitter; keepPanelWidth holds the side at its panel's minimum.
    void layoutSplit(int width);
    void keepPanelWidth();
    void buildPanel();
    float ringRadius() const;
    void fieldEdited(int axis);
    void sendOffset(const Eigen::Quaterniond& offset, quint64 dragId);

    bool mousePress(QMouseEvent* event);
    bool mouseMove(QMouseEvent* event);
    bool mouseRelease(QMouseEvent* event);

    Workbench& m_workbench;
    OsgViewport* m_viewport = nullptr;
    std::unique_ptr<PoseEditorScene> m_scene;
    std::unique_ptr<OrbitCamera> m_camera;
    QSplitter* m_splitter = nullptr;
    QSplitter* m_side = nullptr;
    QScrollArea* m_panelArea = nullptr;
    JointTree* m_tree = nullptr;
    QToolButton* m_frameButton = nullptr;
    QToolButton* m_resetButton = nullptr;
    QLabel* m_hoverLabel = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_jointName = nullptr;
    QLabel* m_hint = nullptr;
    QGroupBox* m_rotationBox = nullptr;
    std::array<QDoubleSpinBox*, 3> m_fields{};
    std::array<QLabel*, 3> m_axisNames{};
    std::array<QLabel*, 3> m_ranges{};
    JointLimitsEditor* m_limits = nullptr;

    ClipId m_clip = kNoClip;
    int m_frame = -1;
    bool m_isKeyPose = false;
    quint64 m_redrawnFrames = 0;
    int m_ringJoint = -1;
    int m_fieldJoint = -1;
    int m_fieldFrame = -1;
    ClipId m_fieldClip = kNoClip;
    Eigen::Vector3d m_fieldAngles = Eigen::Vector3d::Zero();
    bool m_updatingFields = false;
    bool m_userMovedCamera = false;
    bool m_userSplit = false;
    ClipId m_treeClip = kNoClip;
    int m_treeJointCount = -1;
    int m_hoverJoint = -1;

    enum class Gesture { None, Click, Orbit, Pan, Ring };
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    int m_hoverAxis = -1;
    std::unique_ptr<RingDrag> m_drag;

    bool m_followNode = false;  // a node was selected after the clip, key pose or joint
    std::unique_ptr<NodeView> m_node;
};

}  // namespace kinema
