#include "timelineview.h"

#include "figuregeometry.h"
#include "intern/timelinescene.h"
#include "orbitcamera.h"
#include "osgviewport.h"
#include "timelineoverview.h"
#include "workbench.h"

#include <analysis/movementspan.h>
#include <document/documentcommand.h>

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinema {

namespace {

constexpr double kOrbitPerPixel = 0.006;  // radians
constexpr double kHandleRadius = 9.0;     // logical pixels

}  // namespace

struct TimelineView::Drag {
    enum class Kind { Orbit, Pan, BarEnd };
    Kind kind = Kind::Orbit;
    QPointF last;
    int keyFrame = -1;
    bool end = false;
    quint64 dragId = 0;
    double grabOffset = 0.0;  // frames from the mouse to the grabbed end
};

TimelineView::TimelineView(Workbench& workbench, QWidget* parent)
    : QWidget(parent), m_workbench(workbench), m_scene(std::make_unique<TimelineScene>()),
      m_camera(std::make_unique<OrbitCamera>())
{
    setObjectName(QStringLiteral("timelineView"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    auto* bar = new QWidget(this);
    auto* barLayout = new QHBoxLayout(bar);
    barLayout->setContentsMargins(6, 3, 6, 3);
    barLayout->setSpacing(4);
    auto* back = new QToolButton(bar);
    back->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    back->setToolTip(tr("Previous frame (Left)"));
    back->setAutoRaise(true);
    m_playButton = new QToolButton(bar);
    m_playButton->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_playButton->setToolTip(tr("Play / pause at the clip's frame rate (Space)"));
    m_playButton->setAutoRaise(true);
    auto* forward = new QToolButton(bar);
    forward->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    forward->setToolTip(tr("Next frame (Right)"));
    forward->setAutoRaise(true);
    auto* previousKey = new QToolButton(bar);
    previousKey->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
    previousKey->setToolTip(tr("Previous key pose (Page Up)"));
    previousKey->setAutoRaise(true);
    previousKey->setObjectName(QStringLiteral("previousKeyPose"));
    auto* nextKey = new QToolButton(bar);
    nextKey->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
    nextKey->setToolTip(tr("Next key pose (Page Down)"));
    nextKey->setAutoRaise(true);
    nextKey->setObjectName(QStringLiteral("nextKeyPose"));
    auto* frameLabel = new QLabel(tr("Frame"), bar);
    m_frameField = new QSpinBox(bar);
    m_frameField->setKeyboardTracking(false);
    m_frameField->setAccelerated(true);
    m_frameField->setToolTip(tr("Current frame (Home / End: first / last)"));
    frameLabel->setBuddy(m_frameField);
    m_frameCountLabel = new QLabel(bar);
    m_clipLabel = new QLabel(bar);
    m_clipLabel->setTextInteractionFlags(Qt::NoTextInteraction);
    // Its text (the clip's name, key poses, rate) must not set the dock's
    // minimum width: a long name made the window too wide for two side by
    // side, and the minimum jumping when a clip opened re-shared the docks.
    m_clipLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_clipLabel->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto* frameAllButton = new QToolButton(bar);
    frameAllButton->setText(tr("Frame All"));
    frameAllButton->setToolTip(tr("Show the whole clip (F)"));
    frameAllButton->setAutoRaise(true);
    auto* resetButton = new QToolButton(bar);
    resetButton->setText(tr("Reset View"));
    resetButton->setToolTip(tr("The default angle, showing the key poses around the playhead (R)"));
    resetButton->setAutoRaise(true);
    barLayout->addWidget(previousKey);
    barLayout->addWidget(back);
    barLayout->addWidget(m_playButton);
    barLayout->addWidget(forward);
    barLayout->addWidget(nextKey);
    barLayout->addSpacing(8);
    barLayout->addWidget(frameLabel);
    barLayout->addWidget(m_frameField);
    barLayout->addWidget(m_frameCountLabel);
    barLayout->addWidget(m_clipLabel, 1);  // takes the free space, right-aligned
    barLayout->addSpacing(8);
    barLayout->addWidget(frameAllButton);
    barLayout->addWidget(resetButton);
    layout->addWidget(bar);

    m_viewport = new OsgViewport(this);
    m_viewport->setToolTip(tr("Click an icon to choose a key pose (similar ones are selected too), shift-click to "
                              "add or remove one; drag a bar's red end to change its interval"));
    m_viewport->viewer()->getCamera()->setClearColor(figure::colour::kBackground);
    m_viewport->sceneRoot()->addChild(m_scene->root());
    m_viewport->installEventFilter(this);
    layout->addWidget(m_viewport, 1);
    m_overview = new TimelineOverview(this);
    layout->addWidget(m_overview);
    connect(m_overview, &TimelineOverview::frameRequested, this, [this](int frame) {
        setPlaying(false);
        setCurrentFrame(frame);
    });
    resetCameraAngle();

    m_playTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_playTimer, &QTimer::timeout, this, &TimelineView::stepPlayback);
    connect(m_playButton, &QToolButton::clicked, this, [this] { setPlaying(!isPlaying()); });
    connect(back, &QToolButton::clicked, this, [this] {
        setPlaying(false);
        setCurrentFrame(m_scene->playheadFrame() - 1);
    });
    connect(forward, &QToolButton::clicked, this, [this] {
        setPlaying(false);
        setCurrentFrame(m_scene->playheadFrame() + 1);
    });
    connect(m_frameField, &QSpinBox::valueChanged, this, [this](int frame) { setCurrentFrame(frame); });
    connect(frameAllButton, &QToolButton::clicked, this, &TimelineView::frameAll);
    connect(resetButton, &QToolButton::clicked, this, &TimelineView::resetView);
    connect(previousKey, &QToolButton::clicked, this, [this] { stepKeyPose(-1); });
    connect(nextKey, &QToolButton::clicked, this, [this] { stepKeyPose(+1); });

    Document& document = m_workbench.document();
    connect(&document, &Document::changed, this, &TimelineView::onDocumentChanged);
    SelectionModel& selection = document.selection();
    connect(&selection, &SelectionModel::clipChanged, this, [this] { followSelection(); });
    connect(&selection, &SelectionModel::keyPoseSelectionChanged, this, &TimelineView::applySelection);
    connect(&selection, &SelectionModel::jointChanged, this, &TimelineView::updateBars);
    connect(&selection, &SelectionModel::currentFrameChanged, this, &TimelineView::onCurrentFrameChanged);
    followSelection();
}

TimelineView::~TimelineView()
{
    m_playTimer.stop();
    // The viewport (a child) would outlive the scene: let it go first, so it
    // releases the GL objects of the whole graph with its context current.
    m_viewport->removeEventFilter(this);
    delete m_viewport;
    m_viewport = nullptr;
}

const Clip* TimelineView::clip() const
{
    return m_workbench.document().clip(m_clip);
}

int TimelineView::figureCount() const
{
    return m_scene->keyCount();
}

void TimelineView::followSelection()
{
    const Document& document = m_workbench.document();
    ClipId wanted = document.selection().clip();
    if (wanted == kNoClip || !document.clip(wanted))
        wanted = document.firstClip();
    if (wanted == m_clip && (wanted == kNoClip || !m_scene->isEmpty()))
        return;
    m_clip = wanted;
    setPlaying(false);
    rebuild();
    showClipCamera();
}

void TimelineView::rebuild()
{
    const Clip* c = clip();
    m_scene->build(c);
    ++m_rebuilds;
    m_shownKeyFrames = c ? c->keyPoses.frames : std::vector<int>{};
    m_staleBars.assign(m_scene->keyCount(), true);
    m_overview->setClip(c ? c->motion.frameCount() : 0, m_scene->keyFrames());
    m_lastRewritten.clear();
    applySelection();
    updatePlayhead();
    updateToolBar();
    m_viewport->requestRedraw();
}

void TimelineView::applySelection()
{
    const SelectionModel& selection = m_workbench.document().selection();
    if (selection.clip() == m_clip && m_clip != kNoClip) {
        m_scene->setSelection(selection.chosenKeyFrame(), selection.keyFrames());
        m_overview->setSelection(selection.chosenKeyFrame(), selection.keyFrames());
    } else {
        m_scene->setSelection(-1, {});
        m_overview->setSelection(-1, {});
    }
    updateBars();
}

void TimelineView::updateBars()
{
    const Clip* c = clip();
    if (!c || m_scene->keyCount() == 0)
        return;
    const SelectionModel& selection = m_workbench.document().selection();
    const bool ours = selection.clip() == m_clip;
    const int joint = ours ? selection.joint() : -1;
    // Every key pose's own bar depends on the motion and the joint only: a
    // click (a new selection) recomputes just the selected ones, an edit just
    // the key poses near the frames it changed. On a 49,000 frame clip all of
    // them cost a measurable pause.
    const std::vector<int>& frames = m_scene->keyFrames();
    if (joint != m_ownBarsJoint || m_ownBars.size() != frames.size()) {
        m_ownBars.resize(frames.size());
        m_staleBars.assign(frames.size(), true);
        m_ownBarsJoint = joint;
    }
    m_staleBars.resize(frames.size(), true);
    for (size_t i = 0; i < frames.size(); ++i)
        if (m_staleBars[i]) {
            m_ownBars[i] = c->keyPoses.resolvedBar(frames[i], c->motion, joint);
            m_staleBars[i] = false;
        }
    std::vector<DisplacementKey> bars = m_ownBars;
    if (ours)
        c->keyPoses.overlayEditBars(frames, bars, selection.keyFrames(), c->motion, joint);
    m_scene->setBars(std::move(bars));
    m_viewport->requestRedraw();
}

void TimelineView::updatePlayhead()
{
    const Clip* c = clip();
    if (!c)
        return;
    const SelectionModel& selection = m_workbench.document().selection();
    const int frame = selection.clip() == m_clip ? selection.currentFrame() : 0;
    m_scene->setPlayhead(*c, frame);
    m_overview->setPlayhead(frame);
    {
        const QSignalBlocker blocker(m_frameField);
        m_frameField->setValue(frame);
    }
    keepFrameInView(frame);
    m_viewport->requestRedraw();
}

void TimelineView::updateToolBar()
{
    const Clip* c = clip();
    const int last = c ? std::max(0, c->motion.frameCount() - 1) : 0;
    {
        const QSignalBlocker blocker(m_frameField);
        m_frameField->setRange(0, last);
    }
    m_frameField->setEnabled(c != nullptr);
    m_playButton->setEnabled(c != nullptr);
    m_frameCountLabel->setText(tr("/ %1").arg(last));
    if (c) {
        const double fps = c->motion.frameTime() > 0.0 ? 1.0 / c->motion.frameTime() : 0.0;
        m_clipLabel->setText(tr("%1 · %n key poses · %2 fps", nullptr, m_scene->keyCount())
                                 .arg(c->name)
                                 .arg(QString::number(fps, 'g', 4)));
    } else {
        m_clipLabel->setText(tr("No clip"));
    }
}

void TimelineView::onDocumentChanged(const DocumentChange& change)
{
    if (change.has(DocumentChange::Reset)) {
        m_clip = kNoClip;
        followSelection();
        return;
    }
    if (change.has(DocumentChange::ClipAdded) || change.has(DocumentChange::ClipRemoved)) {
        followSelection();
        return;
    }
    if (change.clip != m_clip || !clip())
        return;
    if (change.has(DocumentChange::KeyPoses))
        onKeyPosesChanged(change.keyFrames);
    if (change.has(DocumentChange::Frames))
        onFramesChanged(change);
}

void TimelineView::onFramesChanged(const DocumentChange& change)
{
    const Clip* c = clip();
    if (!c)
        return;
    if (c->motion.frameCount() - 1 != m_frameField->maximum()) {
        rebuild();  // a retime changed the frame count: positions move
        return;
    }
    const SelectionModel& selection = m_workbench.document().selection();
    const int playhead = selection.clip() == m_clip ? selection.currentFrame() : m_scene->playheadFrame();
    m_lastRewritten = m_scene->updateFrames(*c, change, playhead);
    // Automatic ends follow the joint's movement, which the edit changed: a
    // key pose's own bar reads frames as far as MovementSpanFinder looks.
    const double frameTime = c->motion.frameTime() > 0.0 ? c->motion.frameTime() : 1.0 / 30.0;
    const int reach = int(std::ceil(1.5 * MovementSpanOptions{}.ceilingSeconds / frameTime)) + 1;
    const std::vector<int>& keys = m_scene->keyFrames();
    if (change.spans.empty())
        std::fill(m_staleBars.begin(), m_staleBars.end(), true);
    for (const FrameSpan& span : change.spans) {
        const auto first = std::lower_bound(keys.begin(), keys.end(), span.first - reach);
        const auto last = std::upper_bound(keys.begin(), keys.end(), span.end() + reach);
        for (auto it = first; it != last; ++it)
            if (size_t(it - keys.begin()) < m_staleBars.size())
                m_staleBars[it - keys.begin()] = true;
    }
    updateBars();
}

void TimelineView::onKeyPosesChanged(const std::vector<int>& changedKeys)
{
    const Clip* c = clip();
    if (!c)
        return;
    if (c->keyPoses.frames != m_shownKeyFrames) {
        rebuild();  // the camera stays where the user put it
        return;
    }
    // Only bars moved: those of the changed key poses, and their neighbours',
    // whose automatic ends may reach them.
    const std::vector<int>& keys = m_scene->keyFrames();
    if (changedKeys.empty())
        std::fill(m_staleBars.begin(), m_staleBars.end(), true);
    for (int key : changedKeys) {
        const auto at = std::lower_bound(keys.begin(), keys.end(), key) - keys.begin();
        for (auto i = std::max<std::ptrdiff_t>(0, at - 1); i <= at + 1 && size_t(i) < m_staleBars.size(); ++i)
            m_staleBars[size_t(i)] = true;
    }
    updateBars();
}

void TimelineView::onCurrentFrameChanged(int)
{
    if (m_workbench.document().selection().clip() == m_clip)
        updatePlayhead();
}

void TimelineView::stepKeyPose(int direction)
{
    const std::vector<int>& keys = m_scene->keyFrames();
    if (keys.empty())
        return;
    setPlaying(false);
    const int current = m_scene->playheadFrame();
    int target = -1;
    if (direction > 0) {
        const auto it = std::upper_bound(keys.begin(), keys.end(), current);
        target = it != keys.end() ? *it : keys.back();
    } else {
        const auto it = std::lower_bound(keys.begin(), keys.end(), current);
        target = it != keys.begin() ? *std::prev(it) : keys.front();
    }
    setCurrentFrame(target);
}

void TimelineView::claimClip()
{
    SelectionModel& selection = m_workbench.document().selection();
    if (m_clip != kNoClip && selection.clip() != m_clip)
        selection.setClip(m_clip);
}

void TimelineView::setCurrentFrame(int frame)
{
    if (!clip())
        return;
    claimClip();
    m_workbench.document().selection().setCurrentFrame(frame);
}

void TimelineView::setPlaying(bool playing)
{
    const Clip* c = clip();
    if (playing && (!c || c->motion.frameCount() < 2))
        playing = false;
    if (playing == isPlaying())
        return;
    if (playing) {
        claimClip();
        int start = m_workbench.document().selection().currentFrame();
        if (start >= c->motion.frameCount() - 1)
            start = 0;
        m_playStartFrame = start;
        m_playClock.start();
        const double frameTime = c->motion.frameTime() > 0.0 ? c->motion.frameTime() : 1.0 / 30.0;
        // Frames come from the wall clock (stepPlayback); ticking faster than
        // a display refreshes would only burn the CPU on 120 fps clips.
        m_playTimer.start(std::max(16, int(std::lround(frameTime * 1000.0))));
        m_playButton->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    } else {
        m_playTimer.stop();
        m_playButton->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    }
}

void TimelineView::stepPlayback()
{
    const Clip* c = clip();
    if (!c) {
        setPlaying(false);
        return;
    }
    // From the wall clock, not by counting ticks: a slow frame skips poses
    // instead of slowing the clip down.
    const double frameTime = c->motion.frameTime() > 0.0 ? c->motion.frameTime() : 1.0 / 30.0;
    const qint64 advanced = qint64(m_playClock.nsecsElapsed() / 1e9 / frameTime);
    const int frame = int((m_playStartFrame + advanced) % c->motion.frameCount());
    setCurrentFrame(frame);
}

void TimelineView::chooseAt(int keyFrame, bool toggle)
{
    claimClip();
    SelectionModel& selection = m_workbench.document().selection();
    if (toggle)
        selection.toggleKeyPose(keyFrame);
    else
        selection.chooseKeyPose(keyFrame);
}

// ------------------------------------------------------------------ picking

QPointF TimelineView::iconPosition(int keyFrame) const
{
    const int index = m_scene->indexOf(keyFrame);
    return index < 0 ? QPointF() : m_viewport->projectToWidget(osg::Vec3d(m_scene->iconAnchor(index)));
}

QPointF TimelineView::barEndPosition(int keyFrame, bool end) const
{
    const int index = m_scene->indexOf(keyFrame);
    return index < 0 ? QPointF() : m_viewport->projectToWidget(osg::Vec3d(m_scene->barHandle(index, end)));
}

int TimelineView::iconAt(const QPointF& position) const
{
    // Icons face the camera (labelbatch.h), so their corners are the anchor
    // plus the camera's right and up: project those, test the rectangle, and
    // prefer the icon nearest the eye where icons overlap.
    const osg::Vec3d right = m_camera->right(), up = m_camera->up(), eye = m_camera->eye();
    int best = -1;
    double bestDistance = std::numeric_limits<double>::max();
    for (int i = 0; i < m_scene->keyCount(); ++i) {
        const osg::Vec3d anchor(m_scene->iconAnchor(i));
        const osg::Vec2 half = m_scene->iconHalfExtent(i);
        double left = std::numeric_limits<double>::max(), top = left;
        double right_ = -left, bottom = -left;
        bool inFront = true;
        for (int corner = 0; corner < 4; ++corner) {
            const osg::Vec3d p =
                anchor + right * ((corner & 1) ? half.x() : -half.x()) + up * ((corner & 2) ? half.y() : -half.y());
            const QPointF q = m_viewport->projectToWidget(p);
            const osg::Vec3d toPoint = p - eye;
            if (toPoint * (m_camera->centre - eye) <= 0.0)
                inFront = false;
            left = std::min(left, q.x());
            right_ = std::max(right_, q.x());
            top = std::min(top, q.y());
            bottom = std::max(bottom, q.y());
        }
        if (!inFront || position.x() < left || position.x() > right_ || position.y() < top || position.y() > bottom)
            continue;
        const double distance = (anchor - eye).length2();
        if (distance < bestDistance) {
            bestDistance = distance;
            best = m_scene->keyFrames()[i];
        }
    }
    return best;
}

bool TimelineView::barEndAt(const QPointF& position, int* keyFrame, bool* end) const
{
    double bestDistance = kHandleRadius * kHandleRadius;
    int best = -1;
    bool bestEnd = false;
    for (int i = 0; i < m_scene->keyCount(); ++i) {
        // A highlighted bar wins over an idle neighbour whose end abuts it,
        // and the chosen key pose's over a selected one whose blend meets it
        // at the same frame.
        const TimelineScene::KeyState state = m_scene->stateOf(i);
        const bool highlighted = state != TimelineScene::KeyState::Normal;
        const bool chosen = state == TimelineScene::KeyState::Chosen;
        for (bool e : {false, true}) {
            bool visible = false;
            const QPointF q = m_viewport->projectToWidget(osg::Vec3d(m_scene->barHandle(i, e)), &visible);
            if (!visible)
                continue;
            double d = QPointF::dotProduct(q - position, q - position);
            if (highlighted)
                d *= chosen ? 0.25 : 0.5;
            if (d < bestDistance) {
                bestDistance = d;
                best = i;
                bestEnd = e;
            }
        }
    }
    if (best < 0)
        return false;
    if (keyFrame)
        *keyFrame = m_scene->keyFrames()[best];
    if (end)
        *end = bestEnd;
    return true;
}

double TimelineView::frameAlongBar(const QPointF& position, int index) const
{
    // The point of the bar's line nearest the mouse ray (robust from any
    // camera angle, unlike a floor hit), as a frame.
    osg::Vec3d nearPoint, farPoint;
    if (!m_viewport->rayAt(position, nearPoint, farPoint))
        return std::numeric_limits<double>::quiet_NaN();
    osg::Vec3d ray = farPoint - nearPoint;
    ray.normalize();
    const osg::Vec3d linePoint(m_scene->barPoint(index, 0.0));
    const osg::Vec3d lineDirection(1, 0, 0);
    const double b = lineDirection * ray;
    const double denominator = 1.0 - b * b;
    if (denominator < 1e-6)
        return std::numeric_limits<double>::quiet_NaN();
    const osg::Vec3d w = linePoint - nearPoint;
    const double s = (b * (ray * w) - (lineDirection * w)) / denominator;
    return m_scene->frameAt(linePoint.x() + s);
}

void TimelineView::dragBarEnd(const QPointF& position)
{
    const Clip* c = clip();
    const int index = m_scene->indexOf(m_drag->keyFrame);
    if (!c || index < 0)
        return;
    const int key = m_drag->keyFrame;
    const int last = c->motion.frameCount() - 1;
    // Relative to where the handle was grabbed: a press that lands a little
    // off the end's frame does not move the end.
    const double frame = std::round(frameAlongBar(position, index) + m_drag->grabOffset);
    if (!std::isfinite(frame))
        return;

    KeyPoseSet keyPoses = c->keyPoses;
    IntervalBar bar;
    if (const auto it = keyPoses.bars.find(key); it != keyPoses.bars.end())
        bar = it->second;
    if (m_drag->end)
        bar.after = std::clamp(frame, double(key), double(last)) - key;
    else
        bar.before = key - std::clamp(frame, 0.0, double(key));
    // An end dragged back onto its automatic place is automatic again, so a
    // drag that ends where it began changes nothing (and its merged command
    // becomes obsolete).
    KeyPoseSet automatic = keyPoses;
    automatic.bars.erase(key);
    const SelectionModel& selection = m_workbench.document().selection();
    const bool ours = selection.clip() == m_clip;
    const int joint = ours ? selection.joint() : -1;
    DisplacementKey autoBar = automatic.resolvedBar(key, c->motion, joint);
    if (ours && selection.isSelected(key)) {
        // As drawn: a selected key pose's ends may hold or meet a neighbour's.
        const std::vector<int>& selected = selection.keyFrames();
        const auto at = std::lower_bound(selected.begin(), selected.end(), key) - selected.begin();
        autoBar = automatic.editBars(selected, c->motion, joint)[size_t(at)];
    }
    if (bar.before >= 0.0 && key - bar.before == autoBar.start)
        bar.before = -1.0;
    if (bar.after >= 0.0 && key + bar.after == autoBar.end)
        bar.after = -1.0;
    if (bar.isAuto())
        keyPoses.bars.erase(key);
    else
        keyPoses.bars[key] = bar;
    // Grabbing a handle without moving it off its frame is no edit; the steps
    // of one drag merge into one command. The drag is a gesture: the
    // technique that takes bar drags (the built-in "interval-bars") makes it
    // an operation, which edit scripts record.
    if (keyPoses == c->keyPoses)
        return;
    const IntervalBar moved = keyPoses.bars.count(key) ? keyPoses.bars.at(key) : IntervalBar();
    kinema::Gesture gesture;
    gesture.kind = GestureKind::BarDrag;
    gesture.clip = m_clip;
    gesture.keyFrame = key;
    gesture.before = moved.before;
    gesture.after = moved.after;
    gesture.dragId = m_drag->dragId;
    const RunResult result = m_workbench.runGesture(gesture);
    if (!result.ok)
        emit m_workbench.operationFailed(result.message);
}

// ------------------------------------------------------------------- input

bool TimelineView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != m_viewport)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::MouseButtonRelease:
    case QEvent::Wheel:
        return handleMouse(event);
    case QEvent::KeyPress:
        return handleKey(static_cast<QKeyEvent*>(event));
    case QEvent::Resize:
        // Until the user moves the camera, the timeline stays framed as the
        // view is laid out and resized.
        if (!m_userMovedCamera)
            QMetaObject::invokeMethod(
                this,
                [this] {
                    if (!m_userMovedCamera)
                        reframe();
                },
                Qt::QueuedConnection);
        return false;
    default:
        return false;
    }
}

bool TimelineView::handleMouse(QEvent* event)
{
    if (event->type() == QEvent::Wheel) {
        auto* wheel = static_cast<QWheelEvent*>(event);
        const double steps = wheel->angleDelta().y() / 120.0;
        if (steps == 0.0)
            return true;
        // Towards the point under the cursor in the figures' plane (y = 0).
        osg::Vec3d towards = m_camera->centre, nearPoint, farPoint;
        if (m_viewport->rayAt(wheel->position(), nearPoint, farPoint)) {
            const osg::Vec3d d = farPoint - nearPoint;
            if (std::abs(d.y()) > 1e-9) {
                const double t = -nearPoint.y() / d.y();
                if (t > 0.0 && t < 1.0)
                    towards = nearPoint + d * t;
            }
        }
        m_camera->zoom(std::pow(0.85, steps), towards);
        m_userMovedCamera = true;
        applyCamera();
        return true;
    }
    auto* mouse = static_cast<QMouseEvent*>(event);
    const QPointF position = mouse->position();
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonDblClick) {
        m_viewport->setFocus(Qt::MouseFocusReason);
        m_drag = std::make_unique<Drag>();
        m_drag->last = position;
        const bool shift = mouse->modifiers() & Qt::ShiftModifier;
        if (mouse->button() == Qt::LeftButton) {
            int keyFrame = -1;
            bool end = false;
            if (barEndAt(position, &keyFrame, &end)) {
                claimClip();
                m_drag->kind = Drag::Kind::BarEnd;
                m_drag->keyFrame = keyFrame;
                m_drag->end = end;
                m_drag->dragId = newDragId();
                const int index = m_scene->indexOf(keyFrame);
                const DisplacementKey bar = m_scene->bar(index);
                const double grabbed = frameAlongBar(position, index);
                m_drag->grabOffset = std::isfinite(grabbed) ? (end ? bar.end : bar.start) - grabbed : 0.0;
                return true;
            }
            if (const int key = iconAt(position); key >= 0) {
                m_drag.reset();
                chooseAt(key, shift);
                return true;
            }
            m_drag->kind = shift ? Drag::Kind::Pan : Drag::Kind::Orbit;
        } else if (mouse->button() == Qt::MiddleButton) {
            m_drag->kind = Drag::Kind::Pan;
        } else if (mouse->button() == Qt::RightButton) {
            m_drag->kind = Drag::Kind::Orbit;
        } else {
            m_drag.reset();
        }
        return true;
    }
    if (event->type() == QEvent::MouseMove) {
        if (!m_drag)
            return true;
        const QPointF delta = position - m_drag->last;
        m_drag->last = position;
        switch (m_drag->kind) {
        case Drag::Kind::Orbit:
            m_camera->orbit(-delta.x() * kOrbitPerPixel, delta.y() * kOrbitPerPixel);
            m_userMovedCamera = true;
            applyCamera();
            break;
        case Drag::Kind::Pan:
            m_camera->pan(delta.x(), delta.y(), m_viewport->height());
            m_userMovedCamera = true;
            applyCamera();
            break;
        case Drag::Kind::BarEnd:
            dragBarEnd(position);
            break;
        }
        return true;
    }
    if (event->type() == QEvent::MouseButtonRelease) {
        if (m_drag && m_drag->kind == Drag::Kind::BarEnd)
            dragBarEnd(position);
        m_drag.reset();
        return true;
    }
    return false;
}

bool TimelineView::handleKey(QKeyEvent* event)
{
    const Clip* c = clip();
    switch (event->key()) {
    case Qt::Key_Space:
        setPlaying(!isPlaying());
        return true;
    case Qt::Key_Left:
    case Qt::Key_Right:
        setPlaying(false);
        setCurrentFrame(m_scene->playheadFrame() + (event->key() == Qt::Key_Left ? -1 : 1));
        return true;
    case Qt::Key_Home:
        setPlaying(false);
        setCurrentFrame(0);
        return true;
    case Qt::Key_End:
        setPlaying(false);
        if (c)
            setCurrentFrame(c->motion.frameCount() - 1);
        return true;
    case Qt::Key_F:
        frameAll();
        return true;
    case Qt::Key_R:
        resetView();
        return true;
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
        stepKeyPose(event->key() == Qt::Key_PageUp ? -1 : 1);
        return true;
    default:
        return false;
    }
}

void TimelineView::keyPressEvent(QKeyEvent* event)
{
    if (!handleKey(event))
        QWidget::keyPressEvent(event);
}

}  // namespace kinema
