#pragma once

#include <document/clip.h>

#include <Eigen/Geometry>

#include <QCborMap>
#include <QPointF>
#include <QWidget>

#include <array>
#include <memory>

class QDoubleSpinBox;
class QLabel;
class QGroupBox;

namespace kinema {

class JointLimitsEditor;
class OsgViewport;
class PoseEditorScene;
struct PoseEditorCamera;
struct FramesChange;
class Workbench;

// The editing window of the timeline seed (§4.1.1): the chosen key pose,
// large, over the clip's floor. A click picks a joint (SelectionModel::
// setJoint); the picked joint gets three rotation rings about its local X, Y
// and Z axes, and dragging a ring turns the joint about that axis. Three
// numeric fields show and edit the joint's local Euler angles in its own
// rotation order; the joint's limits are shown beside them (and as shaded
// arcs on the rings) and edited below. Rotations go to the workbench's
// PoseEditHandler as PoseEditRequests; without a handler (the technique is
// not loaded) the rings and fields are disabled and say why. Without a
// chosen key pose the current frame is shown, read-only.
//
// Camera: left drag on empty space orbits, middle drag (or shift + left)
// pans, the wheel zooms, F frames the figure.
class PoseEditorView : public QWidget {
    Q_OBJECT
public:
    explicit PoseEditorView(Workbench& workbench, QWidget* parent = nullptr);
    ~PoseEditorView() override;

    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    ClipId shownClip() const { return m_clip; }
    int shownFrame() const { return m_frame; }  // -1 when nothing is shown
    // True when the shown pose is the chosen key pose and a handler is there.
    bool isEditable() const;
    // Why the rotation tools are disabled (empty when they are not).
    QString disabledReason() const;

    OsgViewport* viewport() const { return m_viewport; }
    QDoubleSpinBox* angleField(int axis) const { return m_fields[axis]; }
    QLabel* rangeLabel(int axis) const { return m_ranges[axis]; }
    JointLimitsEditor* limitsEditor() const { return m_limits; }

    // Where things appear in viewport widget coordinates, for tests and tools.
    QPointF projectedJoint(int joint) const;
    QPointF projectedRingPoint(int axis, double angleRadians) const;
    QPointF projectedRingCentre() const { return projectedJoint(m_ringJoint); }
    // The ring under a viewport point (0 = X), or -1.
    int ringAt(const QPointF& position) const;
    // The joint a click at a viewport point would pick, or -1.
    int jointAt(const QPointF& position) const;

    // Camera, in degrees and scene units.
    void setCamera(double yaw, double pitch, double distance);
    void frameFigure();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct RingDrag;
    const Clip* clip() const;
    void showSelection();  // chooses what pose to show from the selection
    void onFramesChanged(const FramesChange& change);
    void rebuildScene();  // figure and rings from the document
    void updateRings();
    void updateFields();
    void updateEnabled();
    void applyCamera();
    float ringRadius() const;
    void fieldEdited(int axis);
    void sendOffset(const Eigen::Quaterniond& offset, quint64 dragId);

    bool mousePress(QMouseEvent* event);
    bool mouseMove(QMouseEvent* event);
    bool mouseRelease(QMouseEvent* event);

    Workbench& m_workbench;
    OsgViewport* m_viewport = nullptr;
    std::unique_ptr<PoseEditorScene> m_scene;
    std::unique_ptr<PoseEditorCamera> m_camera;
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
    int m_ringJoint = -1;
    int m_fieldJoint = -1;
    int m_fieldFrame = -1;
    ClipId m_fieldClip = kNoClip;
    Eigen::Vector3d m_fieldAngles = Eigen::Vector3d::Zero();
    bool m_updatingFields = false;
    bool m_cameraPlaced = false;

    enum class Gesture { None, Click, Orbit, Pan, Ring };
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    int m_hoverAxis = -1;
    std::unique_ptr<RingDrag> m_drag;
};

}  // namespace kinema
