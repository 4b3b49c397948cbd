// ControlSpaceView's mouse: picking markers by their place on screen,
// dragging them (one drag id per drag, so each drag is one undo step),
// dragging and recording the cursor, and the cameras.

#include "../controlspaceview.h"
#include "../orbitcamera.h"
#include "../workbench.h"
#include "controlspacecamera.h"
#include "controlspacedrag.h"
#include "controlspacescene.h"

#include <document/document.h>
#include <document/documentcommand.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <cmath>

namespace kinema {

namespace {

constexpr double kPickPixels = 9.0;  // logical pixels from a marker's centre
constexpr double kClickSlop = 3.0;
constexpr double kOrbitPerPixel = 0.006;  // radians
// Recorded keys that a straight line between their neighbours (in time)
// passes within this many pixels of go: what the user cannot see drawn.
constexpr double kThinningPixels = 2.0;
// A mouse still this long holds the cursor where it is.
constexpr double kHoldSeconds = 0.06;

}  // namespace

// --- where things are ---

QPointF ControlSpaceView::projectedPoint(const Eigen::Vector3d& at) const
{
    return projectToWidget(osg::Vec3d(at.x(), at.y(), m_dims == 3 ? at.z() : 0.0));
}

QPointF ControlSpaceView::projectedTarget(int target) const
{
    const PoseTreeNode* n = node();
    if (!n || target < 0 || target >= int(n->targets.size()))
        return {};
    return projectedPoint(n->targets[size_t(target)].at);
}

QPointF ControlSpaceView::projectedMarker(int index) const
{
    if (index < 0 || index >= m_scene->markerCount())
        return {};
    return projectToWidget(osg::Vec3d(m_scene->marker(index)));
}

int ControlSpaceView::targetAt(const QPointF& position) const
{
    const PoseTreeNode* n = node();
    if (!n)
        return -1;
    int best = -1;
    double bestDistance = kPickPixels;
    // The last drawn wins a tie: markers are drawn in target order.
    for (int i = 0; i < int(n->targets.size()); ++i) {
        bool visible = false;
        const osg::Vec3d at(n->targets[size_t(i)].at.x(), n->targets[size_t(i)].at.y(),
                            m_dims == 3 ? n->targets[size_t(i)].at.z() : 0.0);
        const QPointF p = projectToWidget(at, &visible);
        if (!visible)
            continue;
        const double d = std::hypot(p.x() - position.x(), p.y() - position.y());
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

std::optional<Eigen::Vector3d> ControlSpaceView::pointAt(const QPointF& position, const Eigen::Vector3d& depthOf) const
{
    osg::Vec3d nearPoint, farPoint, hit;
    if (!m_dims || !rayAt(position, nearPoint, farPoint))
        return std::nullopt;
    bool ok = false;
    if (m_dims == 2) {
        ok = rayPlane(nearPoint, farPoint, osg::Vec3d(), osg::Vec3d(0, 0, 1), hit);
        hit.z() = 0.0;
    } else {
        const osg::Vec3d normal = m_orbit->eye() - m_orbit->centre;
        ok = rayPlane(nearPoint, farPoint, osg::Vec3d(depthOf.x(), depthOf.y(), depthOf.z()), normal, hit);
    }
    if (!ok)
        return std::nullopt;
    return Eigen::Vector3d(hit.x(), hit.y(), hit.z());
}

// --- mouse ---

void ControlSpaceView::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason);
    event->accept();
    const PoseTreeNode* n = node();
    if (!n || m_drag)
        return;
    const QPointF pos = event->position();
    auto drag = std::make_unique<Drag>();
    drag->press = drag->last = pos;
    const bool alt = event->modifiers().testFlag(Qt::AltModifier);
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && alt)) {
        drag->kind = Drag::Kind::Pan;
    } else if (event->button() == Qt::RightButton) {
        drag->kind = Drag::Kind::RightPress;
    } else if (event->button() == Qt::LeftButton && event->modifiers().testFlag(Qt::ShiftModifier) &&
               beginRangeDrag(pos, *drag)) {
        // Shift on the played path selects frames of it, over its markers too.
    } else if (event->button() == Qt::LeftButton) {
        const int target = targetAt(pos);
        if (target >= 0) {
            drag->kind = Drag::Kind::Marker;
            drag->target = target;
            drag->dragId = newDragId();
            drag->lamp = isLampOn();
            drag->depth = n->targets[size_t(target)].at;
            if (const auto hit = pointAt(pos, drag->depth))
                drag->grabOffset = drag->depth - *hit;
            m_drag = std::move(drag);
            m_workbench.document().selection().setTarget(target);
            return;
        }
        setPlaying(false);
        drag->kind = Drag::Kind::Cursor;
        drag->depth = m_cursor;
        m_drag = std::move(drag);
        if (const auto hit = pointAt(pos, m_cursor))
            moveCursor(*hit, true);
        if (isRecording()) {
            m_recording = std::make_unique<Recording>();
            m_recording->frameTime = tree()->frameTime() > 0.0 ? tree()->frameTime() : 1.0 / 30.0;
            m_recording->clock.start();
            recordSample(true);
            m_recordTimer.start(std::max(5, int(std::lround(1000.0 * m_recording->frameTime))));
        }
        updateStatus();
        return;
    } else {
        return;
    }
    m_drag = std::move(drag);
}

void ControlSpaceView::mouseDoubleClickEvent(QMouseEvent* event)
{
    mousePressEvent(event);
}

void ControlSpaceView::mouseMoveEvent(QMouseEvent* event)
{
    event->accept();
    const QPointF pos = event->position();
    if (!m_drag) {
        const int hovered = targetAt(pos);
        if (hovered != m_hovered)
            updateHover(hovered);
        return;
    }
    Drag& drag = *m_drag;
    const QPointF delta = pos - drag.last;
    drag.last = pos;
    if (!drag.moved && std::hypot(pos.x() - drag.press.x(), pos.y() - drag.press.y()) < kClickSlop &&
        drag.kind != Drag::Kind::Cursor)
        return;
    drag.moved = true;
    switch (drag.kind) {
    case Drag::Kind::RightPress:
        drag.kind = m_dims == 3 ? Drag::Kind::Orbit : Drag::Kind::Pan;
        if (drag.kind == Drag::Kind::Pan)
            m_topDown->pan(delta.x(), delta.y(), viewHeight());
        else
            m_orbit->orbit(-kOrbitPerPixel * delta.x(), kOrbitPerPixel * delta.y());
        userMovedCamera();
        return;
    case Drag::Kind::Orbit:
        m_orbit->orbit(-kOrbitPerPixel * delta.x(), kOrbitPerPixel * delta.y());
        userMovedCamera();
        return;
    case Drag::Kind::Pan:
        if (m_dims == 3)
            m_orbit->pan(delta.x(), delta.y(), viewHeight());
        else
            m_topDown->pan(delta.x(), delta.y(), viewHeight());
        userMovedCamera();
        return;
    case Drag::Kind::Marker:
        dragMarker(pos);
        return;  // the edit may have changed everything: nothing of the drag is read after it
    case Drag::Kind::Cursor:
        dragCursor(pos);
        return;
    case Drag::Kind::Range:
        dragRange(pos);
        return;
    }
}

void ControlSpaceView::mouseReleaseEvent(QMouseEvent* event)
{
    event->accept();
    if (!m_drag)
        return;
    const std::unique_ptr<Drag> drag = std::move(m_drag);
    if (drag->kind == Drag::Kind::RightPress && event->button() == Qt::RightButton)
        showContextMenu(event->position().toPoint());
    else if (drag->kind == Drag::Kind::Cursor && m_recording)
        finishRecording();
    else if (drag->kind == Drag::Kind::Range)
        finishRangeDrag(*drag);
}

void ControlSpaceView::wheelEvent(QWheelEvent* event)
{
    event->accept();
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0 || !node())
        return;
    const double factor = std::pow(0.88, steps);
    if (m_dims == 3) {
        const osg::Vec3d c = m_orbit->centre;
        const auto towards = pointAt(event->position(), Eigen::Vector3d(c.x(), c.y(), c.z()));
        m_orbit->zoom(factor, towards ? osg::Vec3d(towards->x(), towards->y(), towards->z()) : c);
    } else {
        const auto towards = pointAt(event->position(), Eigen::Vector3d::Zero());
        m_topDown->zoom(factor, towards ? osg::Vec2d(towards->x(), towards->y()) : m_topDown->centre);
    }
    userMovedCamera();
}

void ControlSpaceView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Escape && m_suggestion) {
        clearSuggestion();
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Escape && frameRange()) {
        setFrameRange(std::nullopt);
        event->accept();
        return;
    }
    OsgViewport::keyPressEvent(event);
}

void ControlSpaceView::leaveEvent(QEvent* event)
{
    OsgViewport::leaveEvent(event);
    if (!m_drag && m_hovered >= 0)
        updateHover(-1);
}

// --- drags ---

void ControlSpaceView::dragMarker(const QPointF& position)
{
    const Drag& drag = *m_drag;
    const auto hit = pointAt(position, drag.depth);
    if (!hit)
        return;
    const Eigen::Vector3d to = *hit + drag.grabOffset;
    QJsonObject op = operation(drag.lamp ? "relocate" : "move-target");
    op[QStringLiteral("target")] = drag.target;
    op[QStringLiteral("to")] = this->position(to);
    op[QStringLiteral("dragId")] = double(drag.dragId);
    if (drag.lamp)
        op[QStringLiteral("others")] = QStringLiteral("lamp");
    runOperation(op);
}

void ControlSpaceView::dragCursor(const QPointF& position)
{
    const auto hit = pointAt(position, m_drag->depth);
    if (!hit)
        return;
    moveCursor(*hit, true);
    recordSample(true);
}

void ControlSpaceView::recordSample(bool moved)
{
    if (!m_recording)
        return;
    Recording& r = *m_recording;
    RecordedPath& path = r.path;
    // Keys sit on the tree's frame grid, by the clock; a move overwrites a
    // key of its own frame. Between moves the cursor travelled (the mouse
    // reports it only now and then), so no key is added for the frames in
    // between, which would make a staircase of every move; only a mouse
    // that has been still a while holds the cursor, one key per frame.
    const double ft = r.frameTime;
    const double now = r.clock.nsecsElapsed() / 1e9;
    if (!moved && !path.times.empty() && now - r.lastMove < kHoldSeconds)
        return;
    if (moved)
        r.lastMove = now;
    const double time = CursorTrack::frameTime(int(std::llround(now / ft)), ft);
    if (path.times.empty() || time > path.times.back()) {
        path.times.push_back(time);
        path.positions.push_back(m_cursor);
    } else if (moved) {
        path.positions.back() = m_cursor;
    }
}

void ControlSpaceView::finishRecording()
{
    recordSample(true);
    m_recordTimer.stop();
    const std::unique_ptr<Recording> recording = std::move(m_recording);
    const PoseTreeNode* n = node();
    if (!n || recording->path.times.size() < 2) {
        updateStatus();
        return;
    }
    const double perPixel = m_dims == 3 ? m_orbit->unitsPerPixel(viewHeight()) : m_topDown->unitsPerPixel(viewHeight());
    const RecordedPath keys = thinPath(recording->path, kThinningPixels * perPixel);
    QJsonArray rows;
    for (size_t k = 0; k < keys.times.size(); ++k) {
        QJsonArray row{keys.times[k], keys.positions[k].x(), keys.positions[k].y()};
        if (m_dims == 3)
            row.append(keys.positions[k].z());
        rows.append(row);
    }
    QJsonObject op = operation("cursor-path");
    op[QStringLiteral("keys")] = rows;
    // The recording's times are play times: a timing curve the old path had
    // would warp them, so it goes in the same undo step.
    const bool timed = !n->cursor.timingPlayTimes().empty();
    QUndoStack& stack = m_workbench.document().undoStack();
    if (timed)
        stack.beginMacro(tr("Record Cursor Path of \"%1\"").arg(QString::fromStdString(n->name)));
    bool ok = runOperation(op);
    if (ok && timed) {
        QJsonObject identity = operation("cursor-timing");
        identity[QStringLiteral("timing")] = QJsonArray();
        ok = runOperation(identity);
    }
    if (timed) {
        stack.endMacro();
        if (!ok)
            stack.undo();
    }
    updateStatus();
}

}  // namespace kinema
