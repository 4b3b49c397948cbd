#include "poseeditorview.h"

#include "intern/poseeditorscene.h"
#include "jointlimitseditor.h"
#include "osgviewport.h"
#include "workbench.h"

#include <document/documentcommand.h>
#include <motion/rotation.h>

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QScrollArea>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kinema {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRingPickPixels = 7.0;
constexpr double kJointPickPixels = 12.0;
constexpr double kClickSlop = 4.0;
// Vertical field of view of OsgViewport's camera: the visible height at
// distance d is 2 d tan(15 degrees).
constexpr double kViewHeightPerDistance = 0.5359;

const char* const kAxisColourNames[3] = {"#e85555", "#5fcf5f", "#5c94ff"};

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

// One ring drag: where it started, so each step sends the whole offset since
// the press.
struct PoseEditorView::RingDrag {
    int axis = 0;
    QPointF centre;
    double lastAngle = 0.0;
    double total = 0.0;  // screen angle swept, radians, counter-clockwise positive
    double sign = 1.0;   // +1 when the axis points at the viewer
    quint64 dragId = 0;
};

PoseEditorView::PoseEditorView(Workbench& workbench, QWidget* parent)
    : QWidget(parent), m_workbench(workbench), m_scene(std::make_unique<PoseEditorScene>()),
      m_camera(std::make_unique<PoseEditorCamera>())
{
    setObjectName(QStringLiteral("poseEditorView"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    m_viewport = new OsgViewport(this);
    m_viewport->setObjectName(QStringLiteral("poseEditorViewport"));
    m_viewport->setMouseTracking(true);
    m_viewport->installEventFilter(this);
    m_viewport->viewer()->getCamera()->setClearColor(figure::colour::kBackground);
    m_viewport->sceneRoot()->addChild(m_scene->root());
    layout->addWidget(m_viewport, 1);

    // The side panel: what is shown, the angles, the limits.
    auto* panel = new QWidget(this);
    panel->setObjectName(QStringLiteral("poseEditorPanel"));
    auto* side = new QVBoxLayout(panel);
    side->setContentsMargins(10, 8, 10, 8);
    m_title = new QLabel(panel);
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_title->setWordWrap(true);
    side->addWidget(m_title);
    m_jointName = new QLabel(panel);
    m_jointName->setWordWrap(true);
    side->addWidget(m_jointName);

    m_rotationBox = new QGroupBox(tr("Rotation"), panel);
    auto* grid = new QGridLayout(m_rotationBox);
    grid->setColumnStretch(1, 1);
    for (int a = 0; a < 3; ++a) {
        m_axisNames[a] = new QLabel(
            QStringLiteral("<b style='color:%1'>%2</b>").arg(QLatin1String(kAxisColourNames[a]), QChar('X' + a)),
            m_rotationBox);
        auto* field = new QDoubleSpinBox(m_rotationBox);
        field->setObjectName(QStringLiteral("angleField%1").arg(QChar('X' + a)));
        field->setRange(-1080.0, 1080.0);
        field->setDecimals(2);
        field->setSingleStep(1.0);
        field->setSuffix(QString(QChar(0x00B0)));
        // One edit when the user is done typing, not one per keystroke.
        field->setKeyboardTracking(false);
        field->setAccelerated(true);
        m_fields[a] = field;
        m_ranges[a] = new QLabel(m_rotationBox);
        m_ranges[a]->setMinimumWidth(m_ranges[a]->fontMetrics().horizontalAdvance(QStringLiteral("-180.0° … -180.0°")));
        grid->addWidget(m_axisNames[a], a, 0);
        grid->addWidget(field, a, 1);
        grid->addWidget(m_ranges[a], a, 2);
        connect(field, &QDoubleSpinBox::valueChanged, this, [this, a] { fieldEdited(a); });
    }
    side->addWidget(m_rotationBox);
    m_hint = new QLabel(panel);
    m_hint->setWordWrap(true);
    m_hint->setObjectName(QStringLiteral("poseEditorHint"));
    QFont hintFont = m_hint->font();
    hintFont.setPointSizeF(hintFont.pointSizeF() * 0.92);
    m_hint->setFont(hintFont);
    side->addWidget(m_hint);

    auto* limitsBox = new QGroupBox(tr("Joint Limits"), panel);
    auto* limitsLayout = new QVBoxLayout(limitsBox);
    m_limits = new JointLimitsEditor(workbench, limitsBox);
    limitsLayout->addWidget(m_limits);
    side->addWidget(limitsBox);
    side->addStretch(1);
    panel->setMinimumWidth(250);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFixedWidth(panel->sizeHint().width() + 16);
    layout->addWidget(scroll);

    Document& document = workbench.document();
    SelectionModel& selection = document.selection();
    connect(&document, &Document::framesChanged, this, &PoseEditorView::onFramesChanged);
    connect(&document, &Document::keyPosesChanged, this, [this] { showSelection(); });
    connect(&document, &Document::jointLimitsChanged, this, [this](ClipId id) {
        if (id == m_clip) {
            updateRings();
            updateFields();
        }
    });
    connect(&document, &Document::documentReset, this, [this] {
        m_clip = kNoClip;
        showSelection();
    });
    connect(&document, &Document::clipAdded, this, [this] { showSelection(); });
    connect(&document, &Document::clipAboutToBeRemoved, this, [this](ClipId id) {
        if (id == m_clip) {
            m_drag.reset();
            m_gesture = Gesture::None;
            m_clip = kNoClip;
            m_frame = -1;
            m_scene->clearPose();
        }
    });
    connect(&document, &Document::clipRemoved, this, [this] { showSelection(); });
    connect(&selection, &SelectionModel::clipChanged, this, [this] { showSelection(); });
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, [this] { showSelection(); });
    connect(&selection, &SelectionModel::jointChanged, this, [this] { showSelection(); });
    connect(&selection, &SelectionModel::currentFrameChanged, this, [this] {
        if (!m_isKeyPose)
            showSelection();
    });
    connect(&workbench, &Workbench::poseEditHandlerChanged, this, [this] {
        updateEnabled();
        updateRings();
    });
    applyCamera();
    showSelection();
}

PoseEditorView::~PoseEditorView() = default;

const Clip* PoseEditorView::clip() const
{
    return m_workbench.document().clip(m_clip);
}

bool PoseEditorView::isEditable() const
{
    return clip() && m_isKeyPose && m_workbench.poseEditHandler() != nullptr;
}

QString PoseEditorView::disabledReason() const
{
    if (!clip())
        return tr("No clip to edit.");
    if (!m_workbench.poseEditHandler())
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
    if (changed)
        rebuildScene();
    if (shown && !m_cameraPlaced) {
        m_cameraPlaced = true;
        frameFigure();
    }
    updateFields();
    updateEnabled();
}

void PoseEditorView::onFramesChanged(const FramesChange& change)
{
    if (change.clip != m_clip || m_frame < 0)
        return;
    const bool hit =
        std::any_of(change.spans.begin(), change.spans.end(), [&](const FrameSpan& s) { return s.contains(m_frame); });
    if (!hit)
        return;
    rebuildScene();
    updateFields();
}

void PoseEditorView::rebuildScene()
{
    const Clip* shown = clip();
    if (!shown || m_frame < 0)
        m_scene->clearPose();
    else
        m_scene->setPose(shown->motion, shown->ground, m_frame, m_ringJoint);
    updateRings();
}

float PoseEditorView::ringRadius() const
{
    // A constant size on screen, whatever the zoom.
    return float(m_camera->distance * 0.055);
}

void PoseEditorView::updateRings()
{
    const Clip* shown = clip();
    if (!shown || m_ringJoint < 0 || !m_scene->hasPose() || m_frame < 0) {
        m_scene->hideRings();
        m_viewport->requestRedraw();
        return;
    }
    // Shade the arcs a turn from the current pose would take outside the limits.
    PoseEditorScene::RingLimits outside;
    const Skeleton& skeleton = shown->motion.skeleton();
    const bool limited = m_ringJoint < shown->limits.jointCount() && shown->limits.limit(m_ringJoint).enabled;
    if (limited) {
        const Eigen::Quaterniond current = shown->motion.rotation(m_frame, m_ringJoint);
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
    const bool valid = shown && m_ringJoint >= 0 && m_frame >= 0;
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
    const Skeleton& skeleton = shown->motion.skeleton();
    const RotationOrder order = skeleton.joint(m_ringJoint).rotationOrder;
    const Eigen::Quaterniond& current = shown->motion.rotation(m_frame, m_ringJoint);
    const bool limited = m_ringJoint < shown->limits.jointCount() && shown->limits.limit(m_ringJoint).enabled;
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
    PoseEditHandler* handler = m_workbench.poseEditHandler();
    if (!handler || !isEditable() || m_ringJoint < 0 || !offset.coeffs().allFinite())
        return;
    PoseEditRequest request;
    request.clip = m_clip;
    request.keyFrame = m_frame;
    request.joint = m_ringJoint;
    request.offset = offset.normalized();
    request.dragId = dragId;
    const RunResult result = handler->editPose(request);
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
    m_viewport->requestRedraw();
}

void PoseEditorView::setCamera(double yaw, double pitch, double distance)
{
    m_camera->yaw = yaw;
    m_camera->pitch = pitch;
    m_camera->distance = distance;
    m_camera->orbit(0.0, 0.0);
    m_camera->zoom(1.0);
    m_cameraPlaced = true;
    applyCamera();
}

void PoseEditorView::frameFigure()
{
    const float top = m_scene->hasPose() ? std::max(0.3f, m_scene->figureTop()) : figure::kFigureHeight;
    m_camera->centre = osg::Vec3d(0.0, 0.0, 0.5 * top);
    m_camera->distance = 1.35 * top / kViewHeightPerDistance;
    // A three-quarter view from in front of the figure.
    const osg::Vec3 forward = m_scene->hasPose() ? m_scene->facing() : osg::Vec3(0.0f, -1.0f, 0.0f);
    m_camera->yaw = std::atan2(forward.y(), forward.x()) * 180.0 / kPi + 30.0;
    m_camera->pitch = 10.0;
    applyCamera();
}

// --- projection and picking ---

QPointF PoseEditorView::projectedJoint(int joint) const
{
    if (!m_scene->hasPose() || joint < 0)
        return {};
    return m_viewport->projectToWidget(osg::Vec3d(m_scene->pointPosition(joint)));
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
    const auto hits = m_viewport->pick(position.toPoint(), kPoseEditorFigureMask);
    for (const auto& hit : hits) {
        const int joint = m_scene->jointOfHit(hit);
        if (joint >= 0)
            return joint;
    }
    // Thin limbs are hard to hit: the nearest joint centre on screen will do.
    int best = -1;
    double bestDistance = kJointPickPixels;
    for (int j = 0; j < m_scene->jointCount(); ++j) {
        const QPointF p = projectedJoint(j);
        const double d = std::hypot(p.x() - position.x(), p.y() - position.y());
        if (d < bestDistance) {
            bestDistance = d;
            best = j;
        }
    }
    return best;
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
            m_camera->zoom(std::pow(0.88, steps));
            applyCamera();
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
        m_camera->orbit(-0.4 * delta.x(), 0.4 * delta.y());
        applyCamera();
        return true;
    case Gesture::Pan: {
        const double perPixel = kViewHeightPerDistance / std::max(1, m_viewport->height());
        m_camera->pan(-delta.x() * perPixel, delta.y() * perPixel);
        applyCamera();
        return true;
    }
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
    return true;
}

bool PoseEditorView::mouseRelease(QMouseEvent* event)
{
    if (m_gesture == Gesture::Click && event->button() == Qt::LeftButton) {
        const int joint = jointAt(event->position());
        if (joint >= 0) {
            SelectionModel& selection = m_workbench.document().selection();
            if (selection.clip() != m_clip)
                selection.setClip(m_clip);
            selection.setJoint(joint);
        }
    }
    m_gesture = Gesture::None;
    m_drag.reset();
    return true;
}

// --- state ---

QCborMap PoseEditorView::saveViewState() const
{
    QCborMap state;
    state.insert(QStringLiteral("version"), 1);
    state.insert(QStringLiteral("yaw"), m_camera->yaw);
    state.insert(QStringLiteral("pitch"), m_camera->pitch);
    state.insert(QStringLiteral("distance"), m_camera->distance);
    state.insert(QStringLiteral("centreX"), m_camera->centre.x());
    state.insert(QStringLiteral("centreY"), m_camera->centre.y());
    state.insert(QStringLiteral("centreZ"), m_camera->centre.z());
    return state;
}

void PoseEditorView::restoreViewState(const QCborMap& state)
{
    if (state.value(QStringLiteral("version")).toInteger() != 1)
        return;
    auto number = [&](const char* key, double fallback) {
        const double v = state.value(QLatin1String(key)).toDouble(fallback);
        return std::isfinite(v) && std::abs(v) < 1e6 ? v : fallback;
    };
    m_camera->yaw = number("yaw", m_camera->yaw);
    m_camera->pitch = number("pitch", m_camera->pitch);
    m_camera->distance = number("distance", m_camera->distance);
    m_camera->centre = osg::Vec3d(number("centreX", m_camera->centre.x()), number("centreY", m_camera->centre.y()),
                                  number("centreZ", m_camera->centre.z()));
    m_camera->orbit(0.0, 0.0);
    m_camera->zoom(1.0);
    m_cameraPlaced = true;
    applyCamera();
}

}  // namespace kinema
