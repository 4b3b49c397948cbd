#include "poseeditorview.h"

#include "intern/poseeditorstate.h"
#include "jointlimitseditor.h"
#include "jointtree.h"
#include "orbitcamera.h"
#include "osgviewport.h"
#include "poseeditorscene.h"
#include "workbench.h"

#include <document/documentcommand.h>
#include <motion/rotation.h>

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QResizeEvent>
#include <QSplitter>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinema {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRingPickPixels = 7.0;
constexpr double kJointPickPixels = 12.0;  // device pixels per device pixel ratio
constexpr double kPickTiePixels = 1.0;
constexpr double kClickSlop = 4.0;
constexpr double kOrbitPerPixel = 0.4 * kPi / 180.0;
constexpr double kMinRingPixels = 16.0;
constexpr double kMaxRingShare = 0.3;  // of the view's smaller side
constexpr double kHoverMinPixels = 7.0;
constexpr double kFrameMargin = 0.04;
constexpr double kDefaultSwing = 30.0 * kPi / 180.0;
constexpr double kDefaultElevation = 10.0 * kPi / 180.0;

QString degreesText(double value)
{
    return QString::number(value, 'f', 1) + QChar(0x00B0);
}

double pointSegmentDistance(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF q = a + t * ab - p;
    return std::hypot(q.x(), q.y());
}

}  // namespace

PoseEditorView::PoseEditorView(Workbench& workbench, QWidget* parent)
    : QWidget(parent), m_workbench(workbench), m_scene(std::make_unique<PoseEditorScene>()),
      m_camera(std::make_unique<OrbitCamera>()), m_node(std::make_unique<NodeView>())
{
    setObjectName(QStringLiteral("poseEditorView"));
    buildPanel();

    connect(&workbench.document(), &Document::changed, this, &PoseEditorView::onDocumentChanged);
    connectSelection();
    connect(&workbench, &Workbench::gestureRoutesChanged, this, [this] {
        updateEnabled();
        updateRings();
    });
    connect(m_tree, &JointTree::jointPicked, this, &PoseEditorView::pickJoint);
    connect(m_frameButton, &QToolButton::clicked, this, &PoseEditorView::frameFigure);
    connect(m_resetButton, &QToolButton::clicked, this, &PoseEditorView::resetView);
    connect(m_splitter, &QSplitter::splitterMoved, this, [this] { m_userSplit = true; });
    resetView();
    showSelection();
}

PoseEditorView::~PoseEditorView() = default;

const Clip* PoseEditorView::clip() const
{
    return m_workbench.document().clip(m_clip);
}

bool PoseEditorView::isEditable() const
{
    return clip() && m_isKeyPose && m_workbench.handlesGesture(GestureKind::PoseEdit);
}

QString PoseEditorView::disabledReason() const
{
    if (showsNode())
        return tr("The pose tree blends this pose from the node's targets: move or re-pose them in the Control "
                  "Space. Choose a clip, key pose or joint to edit a clip again.");
    if (!clip())
        return tr("No clip to edit.");
    if (!m_workbench.handlesGesture(GestureKind::PoseEdit))
        return tr("Rotating joints needs the pose propagation plugin, which is not "
                  "loaded.");
    if (!m_isKeyPose)
        return tr("This is the current frame, read-only: choose a key pose on the "
                  "timeline to edit it.");
    if (m_ringJoint < 0)
        return tr("Click a joint of the figure to edit it.");
    return {};
}

void PoseEditorView::showSelection()
{
    if (showNodeSelection())
        return;
    const Document& document = m_workbench.document();
    const SelectionModel& selection = document.selection();
    ClipId id = selection.clip();
    if (!document.clip(id))
        id = document.firstClip();
    const Clip* shown = document.clip(id);
    int frame = -1;
    bool keyPose = false;
    int joint = -1;
    if (shown) {
        const bool ours = id == selection.clip();
        const int chosen = ours ? selection.chosenKeyFrame() : -1;
        keyPose = chosen >= 0 && chosen < shown->motion.frameCount();
        frame = keyPose ? chosen : std::clamp(ours ? selection.currentFrame() : 0, 0, shown->motion.frameCount() - 1);
        joint = ours ? selection.joint() : -1;
        if (joint >= shown->motion.jointCount())
            joint = -1;
    }
    const ClipId previousClip = m_clip;
    const int previousFrame = m_frame;
    const bool changed = id != m_clip || frame != m_frame || joint != m_ringJoint || keyPose != m_isKeyPose;
    if (changed) {
        m_drag.reset();
        if (m_gesture == Gesture::Ring)
            m_gesture = Gesture::None;
    }
    m_clip = shown ? id : kNoClip;
    m_frame = frame;
    m_isKeyPose = keyPose;
    m_ringJoint = joint;

    if (!shown) {
        m_title->setText(tr("No clip"));
        m_jointName->clear();
    } else if (keyPose) {
        m_title->setText(tr("Key pose at frame %1").arg(frame));
    } else {
        m_title->setText(tr("Frame %1 (read-only)").arg(frame));
    }
    if (shown && joint >= 0) {
        const Joint& j = shown->motion.skeleton().joint(joint);
        m_jointName->setText(tr("Joint: %1 (%2 order)")
                                 .arg(QString::fromStdString(j.name),
                                      QString::fromLatin1(rotationOrderName(j.rotationOrder).data(), 3)));
    } else if (shown) {
        m_jointName->setText(tr("No joint picked"));
    }
    m_limits->setJoint(m_clip, joint);
    const int jointCount = shown ? shown->motion.jointCount() : -1;
    if (m_clip != m_treeClip || jointCount != m_treeJointCount) {
        m_treeClip = m_clip;
        m_treeJointCount = jointCount;
        m_tree->setSkeleton(shown ? &shown->motion.skeleton() : nullptr);
    }
    m_tree->setJoint(joint);
    const bool poseChanged = m_clip != previousClip || frame != previousFrame;
    if (changed) {
        if (m_hoverJoint >= jointCount)
            setHover(-1);
        rebuildScene();
    }
    if (m_clip != previousClip && !m_userMovedCamera)
        resetView();  // the new figure's front
    else if (poseChanged)
        followFigure();
    updateFields();
    updateEnabled();
    keepPanelWidth();
}

void PoseEditorView::onDocumentChanged(const DocumentChange& change)
{
    if (nodeDocumentChanged(change))
        return;
    if (change.has(DocumentChange::Reset)) {
        m_clip = kNoClip;
        showSelection();
        return;
    }
    if (change.has(DocumentChange::ClipAboutToBeRemoved)) {
        if (change.clip == m_clip) {
            m_drag.reset();
            m_gesture = Gesture::None;
            m_clip = kNoClip;
            m_frame = -1;
            m_scene->clearPose();
            m_hoverJoint = -1;
            m_hoverLabel->hide();
        }
        return;
    }
    if (change.has(DocumentChange::ClipAdded) || change.has(DocumentChange::ClipRemoved) ||
        (change.has(DocumentChange::KeyPoses) && change.clip == m_clip)) {
        showSelection();
        return;
    }
    if (change.clip != m_clip)
        return;
    if (change.has(DocumentChange::JointLimits)) {
        updateRings();
        updateFields();
    }
    // Only the shown frame is drawn: an edit elsewhere redraws nothing.
    if (change.has(DocumentChange::Frames) && m_frame >= 0 && change.framesWithin(m_frame, m_frame) > 0) {
        ++m_redrawnFrames;
        rebuildScene();
        updateFields();
    }
}

void PoseEditorView::rebuildScene()
{
    if (showsNode()) {
        evaluateNode();
        return;
    }
    const Clip* shown = clip();
    if (!shown || m_frame < 0)
        m_scene->clearPose();
    else
        m_scene->setPose(shown->motion, shown->ground, m_frame, m_ringJoint);
    updateRings();
}

float PoseEditorView::ringRadius() const
{
    // In proportion to the bone the joint moves, but never too small to grab
    // nor so large that it covers the figure on screen.
    const double perPixel = m_camera->unitsPerPixel(std::max(1, m_viewport->height()));
    const double smallest = kMinRingPixels * perPixel;
    const double largest =
        std::max(smallest, kMaxRingShare * std::min(m_viewport->width(), m_viewport->height()) * perPixel);
    return float(std::clamp(double(m_scene->naturalRingRadius(m_ringJoint)), smallest, largest));
}

void PoseEditorView::updateRings()
{
    const Clip* shown = clip();
    const Motion* motion = shownMotion();
    if (!motion || m_ringJoint < 0 || !m_scene->hasPose() || m_frame < 0) {
        m_scene->hideRings();
        m_viewport->requestRedraw();
        return;
    }
    // Shade the arcs a turn from the current pose would take outside the limits.
    PoseEditorScene::RingLimits outside;
    const Skeleton& skeleton = motion->skeleton();
    const bool limited = shown && m_ringJoint < shown->limits.jointCount() && shown->limits.limit(m_ringJoint).enabled;
    if (limited) {
        const Eigen::Quaterniond current = motion->rotation(m_frame, m_ringJoint);
        for (int axis = 0; axis < 3; ++axis) {
            outside[axis].resize(PoseEditorScene::kRingSamples);
            for (int k = 0; k < PoseEditorScene::kRingSamples; ++k) {
                const double angle = 2.0 * kPi * k / PoseEditorScene::kRingSamples;
                const Eigen::Quaterniond turned =
                    current * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)));
                // The same test the clamp makes, so the shading shows exactly
                // where an edit would stop (either Euler triple may be inside).
                outside[axis][k] = !shown->limits.allows(skeleton, m_ringJoint, turned, current);
            }
        }
    }
    m_scene->setPixelRatio(float(m_viewport->devicePixelRatioF()));
    m_scene->setRings(m_ringJoint, ringRadius(), outside, isEditable(), m_hoverAxis);
    m_viewport->requestRedraw();
}

void PoseEditorView::updateFields()
{
    const Clip* shown = clip();
    const Motion* motion = shownMotion();
    const bool valid = motion && m_ringJoint >= 0 && m_frame >= 0;
    m_updatingFields = true;
    if (!valid) {
        for (int a = 0; a < 3; ++a) {
            m_fields[a]->setValue(0.0);
            m_fields[a]->setSpecialValueText(QString());
            m_ranges[a]->clear();
        }
        m_fieldJoint = -1;
        m_fieldFrame = -1;
        m_updatingFields = false;
        return;
    }
    const Skeleton& skeleton = motion->skeleton();
    const RotationOrder order = skeleton.joint(m_ringJoint).rotationOrder;
    const Eigen::Quaterniond& current = motion->rotation(m_frame, m_ringJoint);
    const bool limited = shown && m_ringJoint < shown->limits.jointCount() && shown->limits.limit(m_ringJoint).enabled;
    const JointLimit limit = limited ? shown->limits.limit(m_ringJoint) : JointLimit{};
    Eigen::Vector3d angles;
    if (m_fieldJoint == m_ringJoint && m_fieldFrame == m_frame && m_fieldClip == m_clip) {
        // The same joint moving: keep the numbers continuous (no jump at 180).
        angles = eulerFromQuaternion(current, order, &m_fieldAngles);
    } else if (limited) {
        // Read on the branch of the limits, so angle and range compare like for
        // like.
        Eigen::Vector3d centre;
        for (int a = 0; a < 3; ++a)
            centre[a] = limit.axes[a].min + 0.5 * std::min(360.0, limit.axes[a].width());
        angles = eulerFromQuaternion(current, order, &centre);
    } else {
        angles = eulerFromQuaternion(current, order);
    }
    m_fieldAngles = angles;
    m_fieldJoint = m_ringJoint;
    m_fieldFrame = m_frame;
    m_fieldClip = m_clip;
    for (int a = 0; a < 3; ++a) {
        m_fields[a]->setValue(angles[a]);
        if (limited) {
            m_ranges[a]->setText(degreesText(limit.axes[a].min) + QStringLiteral(" \u2026 ") +
                                 degreesText(limit.axes[a].max));
            m_ranges[a]->setToolTip(tr("Limit of the %1 angle").arg(QChar('X' + a)));
        } else {
            m_ranges[a]->setText(tr("no limit"));
            m_ranges[a]->setToolTip(tr("This joint has no rotation limit"));
        }
    }
    m_updatingFields = false;
}

void PoseEditorView::updateEnabled()
{
    const bool editable = isEditable() && m_ringJoint >= 0;
    const QString reason = disabledReason();
    for (QDoubleSpinBox* field : m_fields) {
        field->setEnabled(editable);
        field->setToolTip(editable ? tr("Local Euler angle; type a value to turn the joint") : reason);
    }
    m_rotationBox->setToolTip(editable ? QString() : reason);
    m_viewport->setToolTip(isEditable() || reason.isEmpty() ? QString() : reason);
    m_hint->setText(editable ? tr("Drag a ring to turn the joint about its axis; "
                                  "shaded arcs lie beyond its "
                                  "limits. Left drag orbits, middle drag pans, "
                                  "the wheel zooms, F frames.")
                             : reason);
}

void PoseEditorView::sendOffset(const Eigen::Quaterniond& offset, quint64 dragId)
{
    if (!isEditable() || m_ringJoint < 0 || !offset.coeffs().allFinite())
        return;
    kinema::Gesture gesture;
    gesture.kind = GestureKind::PoseEdit;
    gesture.clip = m_clip;
    gesture.keyFrame = m_frame;
    gesture.joint = m_ringJoint;
    gesture.offset = offset.normalized();
    gesture.dragId = dragId;
    const RunResult result = m_workbench.runGesture(gesture);
    if (!result.ok) {
        m_hint->setText(result.message);
        emit m_workbench.operationFailed(result.message);
    }
}

void PoseEditorView::fieldEdited(int axis)
{
    if (m_updatingFields)
        return;
    const Clip* shown = clip();
    if (!shown || m_ringJoint < 0 || m_frame < 0 || !isEditable())
        return;
    Eigen::Vector3d wanted = m_fieldAngles;
    wanted[axis] = m_fields[axis]->value();
    const RotationOrder order = shown->motion.skeleton().joint(m_ringJoint).rotationOrder;
    const Eigen::Quaterniond current = shown->motion.rotation(m_frame, m_ringJoint);
    // new local = current x offset, so offset = current^-1 x new.
    const Eigen::Quaterniond offset = current.conjugate() * quaternionFromEuler(wanted, order);
    sendOffset(offset, newDragId());
    // A clamped or refused edit: show what the pose really is.
    updateFields();
}

// --- camera ---

void PoseEditorView::applyCamera()
{
    m_viewport->viewer()->getCamera()->setViewMatrix(m_camera->viewMatrix());
    if (m_scene->ringsShown())
        updateRings();
    if (m_hoverJoint >= 0)
        setHover(m_hoverJoint);  // its circle keeps a size on screen
    m_viewport->requestRedraw();
}

void PoseEditorView::setCamera(double yaw, double pitch, double distance)
{
    // OrbitCamera's azimuth 0 puts the eye at -Y, the yaw convention's -90.
    m_camera->azimuth = 0.0;
    m_camera->elevation = 0.0;
    m_camera->orbit((yaw + 90.0) * kPi / 180.0, pitch * kPi / 180.0);
    m_camera->zoom(distance / m_camera->distance, m_camera->centre);
    m_userMovedCamera = true;
    applyCamera();
}

void PoseEditorView::fitCamera()
{
    osg::BoundingSphere sphere = m_scene->boundingSphere();
    if (!sphere.valid())
        sphere =
            osg::BoundingSphere(osg::Vec3(0.0f, 0.0f, 0.5f * figure::kFigureHeight), 0.55f * figure::kFigureHeight);
    const double aspect = double(std::max(1, m_viewport->width())) / std::max(1, m_viewport->height());
    m_camera->frameSphere(osg::Vec3d(sphere.center()), sphere.radius(), aspect, kFrameMargin);
    applyCamera();
}

void PoseEditorView::followFigure()
{
    if (!m_userMovedCamera)
        fitCamera();
}

void PoseEditorView::userMovedCamera()
{
    m_userMovedCamera = true;
    applyCamera();
}

void PoseEditorView::frameFigure()
{
    m_userMovedCamera = false;
    fitCamera();
}

void PoseEditorView::resetView()
{
    // A three-quarter view from in front of the figure, a little above it.
    const osg::Vec3 forward = m_scene->hasPose() ? m_scene->facing() : osg::Vec3(0.0f, -1.0f, 0.0f);
    m_camera->azimuth = 0.0;
    m_camera->elevation = 0.0;
    m_camera->orbit(std::atan2(forward.x(), -forward.y()) + kDefaultSwing, kDefaultElevation);
    frameFigure();
}

void PoseEditorView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    layoutSplit(event->size().width());
    // The viewport takes its new size once the layout has run.
    QMetaObject::invokeMethod(
        this, [this] { followFigure(); }, Qt::QueuedConnection);
}

// --- projection and picking ---

QPointF PoseEditorView::projectedJoint(int joint) const
{
    if (!m_scene->hasPose() || joint < 0)
        return {};
    return m_viewport->projectToWidget(osg::Vec3d(m_scene->pointPosition(joint)));
}

double PoseEditorView::projectedJointRadius(int joint) const
{
    if (!m_scene->hasPose() || joint < 0 || joint >= m_scene->jointCount())
        return 0.0;
    // Through the joint's own depth, not the centre's.
    const osg::Vec3d p(m_scene->pointPosition(joint));
    osg::Vec3d side = m_camera->right();
    side *= m_scene->sphereRadius(joint);
    const QPointF a = m_viewport->projectToWidget(p), b = m_viewport->projectToWidget(p + side);
    return std::hypot(b.x() - a.x(), b.y() - a.y());
}

QPointF PoseEditorView::projectedRingPoint(int axis, double angleRadians) const
{
    if (!m_scene->ringsShown())
        return {};
    return m_viewport->projectToWidget(osg::Vec3d(m_scene->ringPoint(axis, angleRadians)));
}

int PoseEditorView::ringAt(const QPointF& position) const
{
    if (!m_scene->ringsShown())
        return -1;
    int best = -1;
    double bestDistance = kRingPickPixels;
    constexpr int kSamples = 72;
    const osg::Vec3d centre(m_scene->pointPosition(m_ringJoint));
    osg::Vec3d toEye = m_camera->eye() - centre;
    toEye.normalize();
    for (int axis = 0; axis < 3; ++axis) {
        // Where rings cross, the one seen face on wins: an edge-on ring is a
        // line through the others and turns badly from the mouse anyway.
        const double edgeOn = 1.0 - std::abs(osg::Vec3d(m_scene->jointAxis(m_ringJoint, axis)) * toEye);
        QPointF previous = projectedRingPoint(axis, 0.0);
        for (int k = 1; k <= kSamples; ++k) {
            const QPointF p = projectedRingPoint(axis, 2.0 * kPi * k / kSamples);
            const double d = pointSegmentDistance(position, previous, p) + 3.0 * edgeOn;
            if (d < bestDistance) {
                bestDistance = d;
                best = axis;
            }
            previous = p;
        }
    }
    return best;
}

int PoseEditorView::jointAt(const QPointF& position) const
{
    if (!m_scene->hasPose())
        return -1;
    // In device pixels, so the radius is the same reach on any screen.
    const double ratio = m_viewport->devicePixelRatioF();
    const double reach = kJointPickPixels * ratio;
    const osg::Vec3d eye = m_camera->eye();
    int best = -1;
    double bestScore = 0.0, bestSize = 0.0, bestDepth = 0.0;
    for (int j = 0; j < m_scene->jointCount(); ++j) {
        bool visible = false;
        const QPointF p = m_viewport->projectToWidget(osg::Vec3d(m_scene->pointPosition(j)), &visible);
        if (!visible)
            continue;
        const double d = std::hypot(p.x() - position.x(), p.y() - position.y()) * ratio;
        const double size = projectedJointRadius(j) * ratio;
        if (d > std::max(reach, size))
            continue;
        // A drawn sphere pulls clicks by half its radius: next to a finger,
        // the wrist wins unless the click is clearly nearer the finger.
        const double score = d - 0.5 * std::min(size, reach);
        const double depth = (osg::Vec3d(m_scene->pointPosition(j)) - eye).length2();
        const bool tie = best >= 0 && std::abs(score - bestScore) < kPickTiePixels * ratio;
        const bool better =
            best < 0 || (!tie && score < bestScore) ||
            (tie && (size > bestSize + 1e-9 || (std::abs(size - bestSize) <= 1e-9 && depth < bestDepth)));
        if (better) {
            best = j;
            bestScore = score;
            bestSize = size;
            bestDepth = depth;
        }
    }
    if (best >= 0)
        return best;
    // Off every joint but on a bone: the joint the bone hangs from.
    const auto hits = m_viewport->pick(position.toPoint(), kPoseEditorFigureMask);
    for (const auto& hit : hits) {
        const int joint = m_scene->jointOfHit(hit);
        if (joint >= 0)
            return joint;
    }
    return -1;
}

void PoseEditorView::setHover(int joint)
{
    const Motion* shown = shownMotion();
    if (!shown || !m_scene->hasPose() || joint < 0 || joint >= m_scene->jointCount()) {
        if (m_hoverJoint >= 0 || m_scene->hoverJoint() >= 0) {
            m_hoverJoint = -1;
            m_scene->setHover(-1, 0.0f);
            m_hoverLabel->hide();
            m_viewport->requestRedraw();
        }
        return;
    }
    const bool moved = joint != m_hoverJoint;
    m_hoverJoint = joint;
    const double perPixel = m_camera->unitsPerPixel(std::max(1, m_viewport->height()));
    m_scene->setHover(joint, float(std::max(1.6 * m_scene->sphereRadius(joint), kHoverMinPixels * perPixel)));
    if (moved) {
        m_hoverLabel->setText(QString::fromStdString(shown->skeleton().joint(joint).name));
        m_hoverLabel->adjustSize();
    }
    placeHoverLabel();
    m_hoverLabel->show();
    m_hoverLabel->raise();
    m_viewport->requestRedraw();
}

void PoseEditorView::placeHoverLabel()
{
    if (m_hoverJoint < 0)
        return;
    // Beside the joint, up and to the right, kept inside the view.
    const QPointF at = projectedJoint(m_hoverJoint);
    const QSize size = m_hoverLabel->size();
    const int x = std::clamp(int(at.x()) + 12, 2, std::max(2, m_viewport->width() - size.width() - 2));
    const int y =
        std::clamp(int(at.y()) - 12 - size.height(), 2, std::max(2, m_viewport->height() - size.height() - 2));
    m_hoverLabel->move(x, y);
}

// --- mouse ---

bool PoseEditorView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != m_viewport)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
        return mousePress(static_cast<QMouseEvent*>(event));
    case QEvent::MouseMove:
        return mouseMove(static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease:
        return mouseRelease(static_cast<QMouseEvent*>(event));
    case QEvent::Wheel: {
        auto* wheel = static_cast<QWheelEvent*>(event);
        const double steps = wheel->angleDelta().y() / 120.0;
        if (steps != 0.0) {
            // Towards the point under the cursor on the plane through the
            // centre facing the camera: that point stays under the cursor.
            osg::Vec3d towards = m_camera->centre, nearPoint, farPoint;
            if (m_viewport->rayAt(wheel->position(), nearPoint, farPoint)) {
                const osg::Vec3d ray = farPoint - nearPoint;
                const osg::Vec3d normal = m_camera->centre - m_camera->eye();
                const double along = ray * normal;
                if (std::abs(along) > 1e-12) {
                    const double t = ((m_camera->centre - nearPoint) * normal) / along;
                    if (t > 0.0 && t < 1.0)
                        towards = nearPoint + ray * t;
                }
            }
            m_camera->zoom(std::pow(0.88, steps), towards);
            userMovedCamera();
        }
        return true;
    }
    case QEvent::KeyPress: {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_F && key->modifiers() == Qt::NoModifier) {
            frameFigure();
            return true;
        }
        return false;
    }
    case QEvent::Leave:
        if (m_hoverAxis >= 0) {
            m_hoverAxis = -1;
            updateRings();
        }
        setHover(-1);
        return false;
    default:
        return false;
    }
}

bool PoseEditorView::mousePress(QMouseEvent* event)
{
    const QPointF pos = event->position();
    m_pressPos = m_lastPos = pos;
    m_viewport->setFocus(Qt::MouseFocusReason);
    const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && shift)) {
        m_gesture = Gesture::Pan;
        return true;
    }
    if (event->button() != Qt::LeftButton)
        return true;
    const int axis = isEditable() ? ringAt(pos) : -1;
    if (axis >= 0) {
        m_drag = std::make_unique<RingDrag>();
        m_drag->axis = axis;
        m_drag->centre = projectedRingCentre();
        m_drag->lastAngle = std::atan2(-(pos.y() - m_drag->centre.y()), pos.x() - m_drag->centre.x());
        const osg::Vec3 w = m_scene->jointAxis(m_ringJoint, axis);
        const osg::Vec3d toEye = m_camera->eye() - osg::Vec3d(m_scene->pointPosition(m_ringJoint));
        m_drag->sign = osg::Vec3d(w) * toEye >= 0.0 ? 1.0 : -1.0;
        m_drag->dragId = newDragId();
        m_gesture = Gesture::Ring;
        return true;
    }
    // A press on the figure or on empty space: a click picks, a drag orbits.
    m_gesture = Gesture::Click;
    return true;
}

bool PoseEditorView::mouseMove(QMouseEvent* event)
{
    const QPointF pos = event->position();
    const QPointF delta = pos - m_lastPos;
    m_lastPos = pos;
    switch (m_gesture) {
    case Gesture::Click:
        if (std::hypot(pos.x() - m_pressPos.x(), pos.y() - m_pressPos.y()) < kClickSlop)
            return true;
        m_gesture = Gesture::Orbit;
        [[fallthrough]];
    case Gesture::Orbit:
        setHover(-1);
        m_camera->orbit(-kOrbitPerPixel * delta.x(), kOrbitPerPixel * delta.y());
        userMovedCamera();
        return true;
    case Gesture::Pan:
        setHover(-1);
        m_camera->pan(delta.x(), delta.y(), std::max(1, m_viewport->height()));
        userMovedCamera();
        return true;
    case Gesture::Ring: {
        const QPointF d = pos - m_drag->centre;
        // Too close to the centre the angle is noise.
        if (std::hypot(d.x(), d.y()) < 3.0)
            return true;
        const double angle = std::atan2(-d.y(), d.x());
        m_drag->total += std::remainder(angle - m_drag->lastAngle, 2.0 * kPi);
        m_drag->lastAngle = angle;
        const double theta = m_drag->sign * m_drag->total;
        sendOffset(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::Unit(m_drag->axis))), m_drag->dragId);
        return true;
    }
    case Gesture::None:
        break;
    }
    const int hover = isEditable() ? ringAt(pos) : -1;
    if (hover != m_hoverAxis) {
        m_hoverAxis = hover;
        m_viewport->setCursor(hover >= 0 ? Qt::PointingHandCursor : Qt::ArrowCursor);
        updateRings();
    }
    // Over a ring the ring is what a press takes; elsewhere, the joint.
    const int joint = hover >= 0 ? -1 : jointAt(pos);
    if (joint != m_hoverJoint)
        setHover(joint);
    return true;
}

bool PoseEditorView::mouseRelease(QMouseEvent* event)
{
    if (m_gesture == Gesture::Click && event->button() == Qt::LeftButton) {
        const int joint = jointAt(event->position());
        if (joint >= 0)
            pickJoint(joint);
    }
    m_gesture = Gesture::None;
    m_drag.reset();
    return true;
}

// --- state ---

QCborMap PoseEditorView::saveViewState() const
{
    QCborMap state;
    state.insert(QStringLiteral("version"), 2);
    state.insert(QStringLiteral("camera"), m_camera->save());
    // A camera that follows the figure is saved as that, not as numbers that
    // fit one pose of one clip.
    state.insert(QStringLiteral("userMoved"), m_userMovedCamera);
    return state;
}

void PoseEditorView::restoreViewState(const QCborMap& state)
{
    if (state.value(QStringLiteral("version")).toInteger() != 2)
        return;
    if (!m_camera->restore(state.value(QStringLiteral("camera")).toMap()))
        return;
    m_userMovedCamera = state.value(QStringLiteral("userMoved")).toBool();
    applyCamera();
    followFigure();
}

}  // namespace kinema
