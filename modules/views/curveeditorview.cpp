#include "curveeditorview.h"

#include "intern/cursortiminglane.h"
#include "intern/curveeditorcache.h"
#include "intern/curveeditorstyle.h"
#include "workbench.h"

#include <document/documentcommand.h>
#include <motion/rotation.h>

#include <QCborArray>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace kinema {

using namespace intern;

// One curve handle drag: the state the drag started from, so every step
// sends the total offset since the press.
struct CurveEditorView::Drag {
    int channel = 0;
    int keyFrame = 0;
    int joint = 0;
    RotationOrder order = RotationOrder::ZYX;
    Eigen::Vector3d startEuler = Eigen::Vector3d::Zero();
    Eigen::Quaterniond startRotation = Eigen::Quaterniond::Identity();
    double pressValue = 0.0;
    quint64 dragId = 0;
};

CurveEditorView::CurveEditorView(Workbench& workbench, QWidget* parent)
    : QWidget(parent), m_workbench(workbench), m_cache(std::make_unique<CurveEditorCache>())
{
    setObjectName(QStringLiteral("curveEditorView"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    // Small enough for two windows side by side on a 1600 px screen.
    setMinimumSize(200, 150);
    setAttribute(Qt::WA_OpaquePaintEvent);

    Document& document = workbench.document();
    SelectionModel& selection = document.selection();
    connect(&document, &Document::changed, this, &CurveEditorView::onDocumentChanged);
    // Whichever was selected last, a clip or joint or a node, is shown.
    auto followJoint = [this] {
        m_followNode = false;
        showSelection();
    };
    connect(&selection, &SelectionModel::clipChanged, this, followJoint);
    connect(&selection, &SelectionModel::jointChanged, this, followJoint);
    connect(&selection, &SelectionModel::nodeSelectionChanged, this, [this] {
        m_followNode = true;
        showSelection();
    });
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, qOverload<>(&QWidget::update));
    connect(&selection, &SelectionModel::currentFrameChanged, this, [this](int frame) {
        // Playback runs off the visible range: page along with it.
        if (m_gesture == Gesture::None && playheadShown() && (frame < m_firstFrame || frame > m_lastFrame)) {
            const double span = m_lastFrame - m_firstFrame;
            setVisibleFrames(frame - 0.1 * span, frame + 0.9 * span);
        }
        update();
    });
    connect(&workbench, &Workbench::gestureRoutesChanged, this, qOverload<>(&QWidget::update));
    showSelection();
}

CurveEditorView::~CurveEditorView() = default;

const Clip* CurveEditorView::clip() const
{
    return m_workbench.document().clip(m_clip);
}

int CurveEditorView::shownJoint() const
{
    return m_cache->joint();
}

bool CurveEditorView::hasChannel(Channel channel) const
{
    return m_cache->hasChannel(channel);
}

bool CurveEditorView::nothingShown() const
{
    return m_cache->isEmpty() && !m_timing;
}

double CurveEditorView::contentLastFrame() const
{
    return m_timing ? m_timing->lastPlayFrame() : std::max(1, m_cache->frameCount() - 1);
}

bool CurveEditorView::playheadShown() const
{
    // A tree plays at the shared current frame whatever clip is selected.
    return m_timing || m_clip == m_workbench.document().selection().clip();
}

void CurveEditorView::setChannelVisible(Channel channel, bool visible)
{
    if (channel < 0 || channel >= ChannelCount)
        return;
    m_visible[channel] = visible;
    update();
}

double CurveEditorView::sample(Channel channel, int frame) const
{
    if (!m_cache->hasChannel(channel) || frame < 0 || frame >= m_cache->frameCount())
        return 0.0;
    return m_cache->value(channel, frame);
}

int CurveEditorView::sampleCount() const
{
    return m_cache->frameCount();
}

void CurveEditorView::showSelection()
{
    if (showNodeTiming(false))
        return;
    const Document& document = m_workbench.document();
    ClipId id = document.selection().clip();
    if (!document.clip(id))
        id = document.firstClip();
    const Clip* shown = document.clip(id);
    if (!shown) {
        m_clip = kNoClip;
        m_cache->clear();
        m_drag.reset();
        update();
        return;
    }
    int joint = id == document.selection().clip() ? document.selection().joint() : -1;
    if (joint < 0 || joint >= shown->motion.jointCount())
        joint = 0;
    const bool clipChanged = id != m_clip;
    if (!clipChanged && joint == m_cache->joint())
        return;
    m_drag.reset();
    if (m_gesture == Gesture::Key)
        m_gesture = Gesture::None;
    m_clip = id;
    m_cache->rebuild(shown->motion, joint);
    m_valuesZoomed = {false, false};
    if (clipChanged)
        frameAll();
    else
        fitUnzoomedValues();
    update();
}

void CurveEditorView::dropJointChannels()
{
    m_drag.reset();
    if (m_gesture == Gesture::Key)
        m_gesture = Gesture::None;
    m_hover = {-1, -1};
    m_cache->clear();
    m_clip = kNoClip;
}

void CurveEditorView::onDocumentChanged(const DocumentChange& change)
{
    if (change.has(DocumentChange::Reset)) {
        leaveTiming();
        m_clip = kNoClip;
        showSelection();
        return;
    }
    if (onTreeChanged(change))
        return;
    // While a timing is shown, clips come and go unseen.
    if (m_timing)
        return;
    if (change.has(DocumentChange::ClipAdded)) {
        if (m_clip == kNoClip)
            showSelection();
        return;
    }
    if (change.has(DocumentChange::ClipAboutToBeRemoved)) {
        if (change.clip == m_clip) {
            m_drag.reset();
            m_gesture = Gesture::None;
            m_cache->clear();
            m_clip = kNoClip;
        }
        return;
    }
    if (change.has(DocumentChange::ClipRemoved)) {
        showSelection();
        return;
    }
    if (change.clip != m_clip)
        return;
    // Key poses are drawn as markers over the curves: a repaint, no resampling.
    if (change.has(DocumentChange::KeyPoses))
        update();
    if (!change.has(DocumentChange::Frames) || m_cache->isEmpty())
        return;
    if (change.joints.size() > 0 && !change.joints.contains(m_cache->joint()))
        return;
    const Clip* shown = clip();
    if (!shown)
        return;
    m_lastRecomputed = m_cache->update(shown->motion, change.spans);
    fitUnzoomedValues();
    update();
}

// --- view range ---

void CurveEditorView::setVisibleFrames(double first, double last)
{
    if (!std::isfinite(first) || !std::isfinite(last))
        return;
    if (last < first)
        std::swap(first, last);
    // The view stays within the clip (and the small margin frameAll leaves):
    // zooming out stops at the whole clip, panning at its ends.
    const double lastFrame = contentLastFrame();
    const double pad = std::max(0.5, 0.01 * lastFrame);
    const double maxSpan = lastFrame + 2.0 * pad;
    double span = std::clamp(last - first, std::min(kMinFrameSpan, maxSpan), maxSpan);
    const double centre = 0.5 * (first + last);
    first = std::clamp(centre - 0.5 * span, -pad, lastFrame + pad - span);
    m_firstFrame = first;
    m_lastFrame = first + span;
    emit visibleRangeChanged();
    update();
}

void CurveEditorView::setValueRange(Lane lane, double min, double max)
{
    if (!std::isfinite(min) || !std::isfinite(max) || std::abs(max - min) > 1e9)
        return;
    m_valuesZoomed[laneIndex(lane)] = true;
    applyValueRange(lane, min, max);
}

void CurveEditorView::applyValueRange(Lane lane, double min, double max)
{
    if (!std::isfinite(min) || !std::isfinite(max))
        return;
    if (max < min)
        std::swap(min, max);
    if (max - min < 1e-6) {
        const double centre = 0.5 * (min + max);
        min = centre - 5e-7;
        max = centre + 5e-7;
    }
    if (max - min > 1e9)
        return;
    m_valueRange[laneIndex(lane)] = {min, max};
    update();
}

void CurveEditorView::fitValues(Lane lane)
{
    auto [lo, hi] = m_timing ? m_timing->pathExtent(std::min(0.0, m_firstFrame), contentLastFrame())
                             : m_cache->extent(lane == Lane::Translation, m_visible.data());
    if (hi - lo < 1e-9) {
        const double half = lane == Lane::Rotation && !m_timing ? 10.0 : 1.0;
        lo -= half;
        hi += half;
    }
    const double pad = 0.08 * (hi - lo);
    // Keep the strip under the lane's title and legend free of curves.
    const double height = std::max(1.0, laneRect(lane).height());
    const double legendShare = std::clamp(26.0 / height, 0.0, 0.4);
    const double span = (hi - lo + 2.0 * pad) / (1.0 - legendShare);
    applyValueRange(lane, lo - pad, lo - pad + span);
}

void CurveEditorView::fitUnzoomedValues()
{
    if (nothingShown())
        return;
    if (!m_valuesZoomed[0])
        fitValues(Lane::Rotation);
    if (!m_valuesZoomed[1] && !m_timing)
        fitValues(Lane::Translation);
}

void CurveEditorView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    // The legend's share of a lane depends on its height.
    fitUnzoomedValues();
}

void CurveEditorView::frameAll()
{
    const double last = contentLastFrame();
    const double pad = std::max(0.5, 0.01 * last);
    setVisibleFrames(-pad, last + pad);
    m_valuesZoomed = {false, false};
    fitUnzoomedValues();
}

void CurveEditorView::zoomTime(double factor, double aroundFrame)
{
    setVisibleFrames(aroundFrame + (m_firstFrame - aroundFrame) * factor,
                     aroundFrame + (m_lastFrame - aroundFrame) * factor);
}

void CurveEditorView::zoomValue(Lane lane, double factor, double aroundValue)
{
    const auto& range = m_valueRange[laneIndex(lane)];
    setValueRange(lane, aroundValue + (range[0] - aroundValue) * factor,
                  aroundValue + (range[1] - aroundValue) * factor);
}

// --- geometry ---

CurveEditorView::Layout CurveEditorView::layout() const
{
    Layout l;
    const double left = kLeftMargin;
    const double right = std::max(left + 10.0, width() - kRightMargin);
    l.ruler = QRectF(QPointF(left, 0.0), QPointF(right, kRulerHeight));
    l.bars = QRectF(QPointF(left, kRulerHeight), QPointF(right, kRulerHeight + kBarStripHeight));
    const double top = l.bars.bottom() + 4.0;
    const double bottom = std::max(top + 20.0, height() - kBottomMargin);
    if (m_cache->hasTranslation()) {
        const double split = top + 0.6 * (bottom - top - kLaneGap);
        l.rotation = QRectF(QPointF(left, top), QPointF(right, split));
        l.translation = QRectF(QPointF(left, split + kLaneGap), QPointF(right, bottom));
    } else {
        l.rotation = QRectF(QPointF(left, top), QPointF(right, bottom));
    }
    return l;
}

QRectF CurveEditorView::rulerRect() const
{
    return layout().ruler;
}

QRectF CurveEditorView::laneRect(Lane lane) const
{
    const Layout l = layout();
    return lane == Lane::Rotation ? l.rotation : l.translation;
}

double CurveEditorView::xOfFrame(double frame) const
{
    const QRectF r = layout().ruler;
    return r.left() + (frame - m_firstFrame) / (m_lastFrame - m_firstFrame) * r.width();
}

double CurveEditorView::frameAtX(double x) const
{
    const QRectF r = layout().ruler;
    return m_firstFrame + (x - r.left()) / std::max(1.0, r.width()) * (m_lastFrame - m_firstFrame);
}

double CurveEditorView::yOfValue(Lane lane, double value) const
{
    const QRectF r = laneRect(lane);
    const auto& range = m_valueRange[laneIndex(lane)];
    return r.bottom() - (value - range[0]) / (range[1] - range[0]) * r.height();
}

double CurveEditorView::valueAtY(Lane lane, double y) const
{
    const QRectF r = laneRect(lane);
    const auto& range = m_valueRange[laneIndex(lane)];
    return range[0] + (r.bottom() - y) / std::max(1.0, r.height()) * (range[1] - range[0]);
}

QPointF CurveEditorView::pointAt(Channel channel, double frame, double value) const
{
    return {xOfFrame(frame), yOfValue(laneOf(channel), value)};
}

int CurveEditorView::laneAt(const QPointF& point) const
{
    const Layout l = layout();
    // The value axis labels belong to their lane too.
    auto within = [&](const QRectF& lane) {
        return !lane.isEmpty() && point.y() >= lane.top() && point.y() <= lane.bottom() && point.x() <= lane.right();
    };
    if (within(l.rotation))
        return laneIndex(Lane::Rotation);
    if (within(l.translation))
        return laneIndex(Lane::Translation);
    return -1;
}

std::pair<int, int> CurveEditorView::handleAt(const QPointF& point) const
{
    const SelectionModel& selection = m_workbench.document().selection();
    if (m_cache->isEmpty() || selection.clip() != m_clip)
        return {-1, -1};
    std::pair<int, int> best{-1, -1};
    double bestDistance = kHandlePickRadius;
    for (int key : selection.keyFrames()) {
        if (key < 0 || key >= m_cache->frameCount() || key < m_firstFrame || key > m_lastFrame)
            continue;
        for (int c = RotationX; c <= RotationZ; ++c) {
            if (!m_visible[c])
                continue;
            const QPointF p = samplePoint(static_cast<Channel>(c), key);
            const double d = std::hypot(p.x() - point.x(), p.y() - point.y());
            if (d < bestDistance) {
                bestDistance = d;
                best = {c, key};
            }
        }
    }
    return best;
}

// --- interaction ---

void CurveEditorView::setCurrentFrameAt(double x)
{
    if (nothingShown())
        return;
    SelectionModel& selection = m_workbench.document().selection();
    if (!m_timing && selection.clip() != m_clip)
        selection.setClip(m_clip);
    selection.setCurrentFrame(static_cast<int>(std::lround(std::clamp(frameAtX(x), -1e9, 1e9))));
}

void CurveEditorView::sendDragStep(double value)
{
    if (!m_drag || !m_workbench.handlesGesture(GestureKind::PoseEdit) || !std::isfinite(value))
        return;
    Eigen::Vector3d euler = m_drag->startEuler;
    euler[m_drag->channel] = value;
    const Eigen::Quaterniond wanted = quaternionFromEuler(euler, m_drag->order);
    kinema::Gesture gesture;
    gesture.kind = GestureKind::PoseEdit;
    gesture.clip = m_clip;
    gesture.keyFrame = m_drag->keyFrame;
    gesture.joint = m_drag->joint;
    gesture.offset = (m_drag->startRotation.conjugate() * wanted).normalized();
    gesture.dragId = m_drag->dragId;
    const RunResult result = m_workbench.runGesture(gesture);
    if (!result.ok)
        emit m_workbench.operationFailed(result.message);
}

void CurveEditorView::mousePressEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    m_pressPos = pos;
    if (nothingShown())
        return;
    const Layout l = layout();
    if (event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && event->modifiers().testFlag(Qt::AltModifier))) {
        m_gesture = Gesture::Pan;
        m_panFirstFrame = m_firstFrame;
        m_panLastFrame = m_lastFrame;
        m_panLane = laneAt(pos);
        if (m_panLane >= 0)
            m_panValues = m_valueRange[m_panLane];
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (pos.y() <= l.bars.bottom() && pos.x() >= l.ruler.left() - 4.0) {
        m_gesture = Gesture::Playhead;
        setCurrentFrameAt(pos.x());
        return;
    }
    const int legend = legendEntryAt(pos);
    if (legend >= 0) {
        setChannelVisible(static_cast<Channel>(legend), !m_visible[legend]);
        return;
    }
    if (m_timing) {
        if (const int key = timingHandleAt(pos); key >= 0)
            beginTimingDrag(key, pos);
        return;
    }
    const auto [channel, key] = handleAt(pos);
    if (channel >= 0) {
        if (!m_workbench.handlesGesture(GestureKind::PoseEdit)) {
            QToolTip::showText(event->globalPosition().toPoint(),
                               tr("Rotation editing needs the pose propagation "
                                  "plugin, which is not loaded."),
                               this);
            return;
        }
        const Clip* shown = clip();
        m_drag = std::make_unique<Drag>();
        m_drag->channel = channel;
        m_drag->keyFrame = key;
        m_drag->joint = m_cache->joint();
        m_drag->order = m_cache->order();
        m_drag->startEuler = m_cache->euler(key);
        m_drag->startRotation = shown->motion.rotation(key, m_drag->joint);
        m_drag->pressValue = valueAtY(Lane::Rotation, pos.y());
        m_drag->dragId = newDragId();
        m_hover = {channel, key};
        m_gesture = Gesture::Key;
        update();
    }
}

void CurveEditorView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    switch (m_gesture) {
    case Gesture::Playhead:
        setCurrentFrameAt(pos.x());
        return;
    case Gesture::Pan: {
        const double framesPerPixel = (m_panLastFrame - m_panFirstFrame) / std::max(1.0, rulerRect().width());
        const double df = (pos.x() - m_pressPos.x()) * framesPerPixel;
        setVisibleFrames(m_panFirstFrame - df, m_panLastFrame - df);
        if (m_panLane >= 0) {
            const Lane lane = m_panLane == 0 ? Lane::Rotation : Lane::Translation;
            const double valuesPerPixel = (m_panValues[1] - m_panValues[0]) / std::max(1.0, laneRect(lane).height());
            const double dv = (pos.y() - m_pressPos.y()) * valuesPerPixel;
            setValueRange(lane, m_panValues[0] + dv, m_panValues[1] + dv);
        }
        return;
    }
    case Gesture::Key: {
        // Shift drags finely, for the last degree.
        const double scale = event->modifiers().testFlag(Qt::ShiftModifier) ? 0.1 : 1.0;
        const double value =
            m_drag->startEuler[m_drag->channel] + scale * (valueAtY(Lane::Rotation, pos.y()) - m_drag->pressValue);
        sendDragStep(value);
        return;
    }
    case Gesture::TimingKey:
        // Shift leaves the frame grid.
        sendTimingStep(pos, event->modifiers().testFlag(Qt::ShiftModifier));
        return;
    case Gesture::None:
        break;
    }
    if (m_timing) {
        showTimingHover(timingHandleAt(pos));
        return;
    }
    const auto hover = handleAt(pos);
    if (hover != m_hover) {
        m_hover = hover;
        if (hover.first >= 0) {
            const bool editable = m_workbench.handlesGesture(GestureKind::PoseEdit);
            setCursor(editable ? Qt::SizeVerCursor : Qt::ForbiddenCursor);
            setToolTip(editable ? tr("%1 at key frame %2: drag to change it (shift: finely)")
                                      .arg(channelName(hover.first))
                                      .arg(hover.second)
                                : tr("Rotation editing needs the pose propagation plugin, "
                                     "which is not loaded."));
        } else {
            unsetCursor();
            setToolTip(QString());
        }
        update();
    }
}

void CurveEditorView::mouseReleaseEvent(QMouseEvent* event)
{
    Q_UNUSED(event);
    if (m_gesture == Gesture::Pan)
        unsetCursor();
    // The value range stood still under the dragged handle; now it may fit.
    const bool retimed = m_gesture == Gesture::TimingKey;
    m_gesture = Gesture::None;
    m_drag.reset();
    m_timingDrag.reset();
    if (retimed)
        fitUnzoomedValues();
    update();
}

void CurveEditorView::leaveEvent(QEvent*)
{
    if (m_hover.first >= 0) {
        m_hover = {-1, -1};
        update();
    }
}

void CurveEditorView::wheelEvent(QWheelEvent* event)
{
    // Some platforms turn shift+wheel into a horizontal wheel.
    const QPoint angle = event->angleDelta();
    const double steps = (angle.y() != 0 ? angle.y() : angle.x()) / 120.0;
    if (steps == 0.0 || nothingShown())
        return;
    const QPointF pos = event->position();
    const Qt::KeyboardModifiers mods = event->modifiers();
    if (mods.testFlag(Qt::ShiftModifier)) {
        const double shift = -0.1 * steps * (m_lastFrame - m_firstFrame);
        setVisibleFrames(m_firstFrame + shift, m_lastFrame + shift);
    } else if (mods.testFlag(Qt::ControlModifier)) {
        const int lane = laneAt(pos);
        if (lane >= 0) {
            const Lane l = lane == 0 ? Lane::Rotation : Lane::Translation;
            zoomValue(l, std::pow(0.85, steps), valueAtY(l, pos.y()));
        }
    } else {
        zoomTime(std::pow(0.85, steps), frameAtX(pos.x()));
    }
    event->accept();
}

void CurveEditorView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_F && event->modifiers() == Qt::NoModifier) {
        frameAll();
        return;
    }
    QWidget::keyPressEvent(event);
}

// --- state ---

QCborMap CurveEditorView::saveViewState() const
{
    QCborMap state;
    state.insert(QStringLiteral("version"), 1);
    state.insert(QStringLiteral("firstFrame"), m_firstFrame);
    state.insert(QStringLiteral("lastFrame"), m_lastFrame);
    QCborArray hidden;
    for (int c = 0; c < ChannelCount; ++c)
        if (!m_visible[c])
            hidden.append(c);
    state.insert(QStringLiteral("hiddenChannels"), hidden);
    return state;
}

void CurveEditorView::restoreViewState(const QCborMap& state)
{
    // A state from a newer Kinema, or none: keep the defaults.
    if (state.value(QStringLiteral("version")).toInteger() != 1)
        return;
    auto number = [&](const char* key) { return state.value(QLatin1String(key)).toDouble(qQNaN()); };
    m_visible.fill(true);
    for (const QCborValue& c : state.value(QStringLiteral("hiddenChannels")).toArray()) {
        const qint64 index = c.toInteger(-1);
        if (index >= 0 && index < ChannelCount)
            m_visible[index] = false;
    }
    setVisibleFrames(number("firstFrame"), number("lastFrame"));
    // Value ranges are not restored: they belong to the joint and motion
    // shown when saving, and a stale range drew a -30..40 channel as -1..2.
    // The lanes fit whatever is shown now.
    fitUnzoomedValues();
    update();
}

}  // namespace kinema
