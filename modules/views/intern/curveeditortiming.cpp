// CurveEditorView's cursor timing mode: which node's timing is shown, its
// painting, and the drag of a cursor key along play time, sent as
// "cursor-timing" operations of the posetree technique (so edit scripts
// record it and replay it headless).

#include "cursortiminglane.h"
#include "curveeditorstyle.h"

#include "../curveeditorview.h"
#include "../workbench.h"

#include <document/documentchange.h>
#include <document/documentcommand.h>

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace kinema {

using namespace intern;

PoseTreeId CurveEditorView::timingTree() const
{
    return m_timing ? m_timing->tree() : kNoPoseTree;
}

PoseTreeNodeId CurveEditorView::timingNode() const
{
    return m_timing ? m_timing->node() : kNoPoseTreeNode;
}

int CurveEditorView::timingKeyCount() const
{
    return m_timing ? m_timing->keyCount() : 0;
}

QPointF CurveEditorView::timingKeyPoint(int key) const
{
    if (!m_timing || key < 0 || key >= m_timing->keyCount())
        return {};
    return {xOfFrame(m_timing->keyPlayFrame(key)), yOfValue(Lane::Rotation, m_timing->keyPathFrame(key))};
}

double CurveEditorView::timingPathFrame(double playFrame) const
{
    return m_timing ? m_timing->pathFrameAt(playFrame) : 0.0;
}

// --- what is shown ---

bool CurveEditorView::showNodeTiming(bool reload)
{
    const Document& document = m_workbench.document();
    const SelectionModel& selection = document.selection();
    if (!m_followNode || !CursorTimingLane::hasKeys(document, selection.tree(), selection.node())) {
        leaveTiming();
        return false;
    }
    const bool fresh = !m_timing || m_timing->tree() != selection.tree() || m_timing->node() != selection.node();
    if (!fresh && !reload)
        return true;
    if (fresh) {
        leaveTiming();
        dropJointChannels();
        m_timing = std::make_unique<CursorTimingLane>();
    }
    m_timing->load(document, selection.tree(), selection.node());
    ++m_timingLoads;
    // An undo under the drag can take the dragged key away.
    if (m_timingDrag && m_timingDrag->key >= m_timing->keyCount()) {
        m_timingDrag.reset();
        m_gesture = Gesture::None;
    }
    if (fresh) {
        m_valuesZoomed = {false, false};
        frameAll();
    } else if (m_gesture != Gesture::TimingKey) {
        // Not under a dragged handle: the lane would slide away from the mouse.
        fitUnzoomedValues();
    }
    update();
    return true;
}

void CurveEditorView::leaveTiming()
{
    if (!m_timing)
        return;
    m_timing.reset();
    m_timingDrag.reset();
    if (m_gesture == Gesture::TimingKey)
        m_gesture = Gesture::None;
    m_hover = {-1, -1};
    unsetCursor();
    setToolTip(QString());
    // The joint's channels come back framed.
    m_clip = kNoClip;
    update();
}

bool CurveEditorView::onTreeChanged(const DocumentChange& change)
{
    constexpr unsigned treeKinds = DocumentChange::Tree | DocumentChange::TreeAdded |
                                   DocumentChange::TreeAboutToBeRemoved | DocumentChange::TreeRemoved;
    if ((change.kinds & treeKinds) == 0)
        return false;
    if (change.has(DocumentChange::TreeAboutToBeRemoved)) {
        if (m_timing && change.tree == m_timing->tree()) {
            m_timingDrag.reset();
            if (m_gesture == Gesture::TimingKey)
                m_gesture = Gesture::None;
        }
        return true;
    }
    if (!change.has(DocumentChange::Tree)) {
        showSelection();
        return true;
    }
    // Only the followed node's own changes are read: its cursor (or its
    // keys arriving), its name, or its removal.
    const SelectionModel& selection = m_workbench.document().selection();
    if (!m_followNode || change.tree != selection.tree())
        return true;
    const PoseTreeNodeId node = selection.node();
    if (change.touchesNode(node, PoseTreeChange::Kind::CursorChanged) ||
        change.touchesNode(node, PoseTreeChange::Kind::NodeChanged) ||
        change.touchesNode(node, PoseTreeChange::Kind::NodeRemoved)) {
        if (!showNodeTiming(true))
            showSelection();
    }
    return true;
}

// --- interaction ---

int CurveEditorView::timingHandleAt(const QPointF& point) const
{
    if (!m_timing)
        return -1;
    const QRectF ruler = layout().ruler;
    int best = -1;
    double bestDistance = kHandlePickRadius;
    for (int k = 0; k < m_timing->keyCount(); ++k) {
        const QPointF p = timingKeyPoint(k);
        if (p.x() < ruler.left() - kHandleRadius || p.x() > ruler.right() + kHandleRadius)
            continue;
        const double d = std::hypot(p.x() - point.x(), p.y() - point.y());
        if (d < bestDistance) {
            bestDistance = d;
            best = k;
        }
    }
    return best;
}

void CurveEditorView::showTimingHover(int key)
{
    const std::pair<int, int> hover = key >= 0 ? std::pair<int, int>{kTimingHandle, key} : std::pair<int, int>{-1, -1};
    if (hover == m_hover)
        return;
    m_hover = hover;
    if (key >= 0) {
        setCursor(Qt::SizeHorCursor);
        setToolTip(tr("Cursor key %1 (path frame %2) at play frame %3: drag along time to re-time it "
                      "(shift: off the frame grid)")
                       .arg(key + 1)
                       .arg(m_timing->keyPathFrame(key), 0, 'f', 1)
                       .arg(m_timing->keyPlayFrame(key), 0, 'f', 1));
    } else {
        unsetCursor();
        setToolTip(QString());
    }
    update();
}

void CurveEditorView::beginTimingDrag(int key, const QPointF& pos)
{
    m_timingDrag = std::make_unique<CursorTimingDrag>(m_timing->beginDrag(key, newDragId()));
    m_timingDrag->grabFrames = m_timing->keyPlayFrame(key) - frameAtX(pos.x());
    m_hover = {kTimingHandle, key};
    m_gesture = Gesture::TimingKey;
    update();
}

void CurveEditorView::sendTimingStep(const QPointF& pos, bool free)
{
    if (!m_timing || !m_timingDrag)
        return;
    const double playTime = m_timing->dragPlayTime(*m_timingDrag, frameAtX(pos.x()) + m_timingDrag->grabFrames, free);
    if (playTime == m_timingDrag->lastSent)
        return;
    const QJsonObject operation = m_timing->timingOperation(*m_timingDrag, playTime);
    const RunResult result = m_workbench.registry().runOperation(m_workbench.document(), kNoClip, operation);
    if (!result.ok) {
        emit m_workbench.operationFailed(result.message);
        return;
    }
    // The change that came back may have ended the drag (the node went).
    if (m_timingDrag)
        m_timingDrag->lastSent = playTime;
}

// --- painting ---

void CurveEditorView::paintTiming(QPainter& painter, const Layout& l) const
{
    const QRectF r = l.rotation;
    paintGrid(painter, r, Lane::Rotation, false);

    // Where the keys are reached, on the ruler as key poses are.
    painter.setPen(QPen(kTimingCurve.darker(130), 1.0));
    for (int k = 0; k < m_timing->keyCount(); ++k) {
        const double x = xOfFrame(m_timing->keyPlayFrame(k));
        if (x >= l.ruler.left() && x <= l.ruler.right())
            painter.drawLine(QPointF(x, l.ruler.bottom() - 5.0), QPointF(x, l.ruler.bottom()));
    }

    painter.save();
    painter.setClipRect(r);
    // The path played as recorded, for comparison: path time = play time.
    QPen identity(kZeroLine, 1.0, Qt::DashLine);
    identity.setCosmetic(true);
    painter.setPen(identity);
    painter.drawLine(QPointF(xOfFrame(m_firstFrame), yOfValue(Lane::Rotation, m_firstFrame)),
                     QPointF(xOfFrame(m_lastFrame), yOfValue(Lane::Rotation, m_lastFrame)));
    // The timing itself, a sample per pixel column: the monotone cubic
    // between keys and its end tangents beyond them, as the cursor plays it.
    QPolygonF curve;
    const int columns = static_cast<int>(std::ceil(r.width()));
    curve.reserve(columns + 1);
    for (int px = 0; px <= columns; ++px) {
        const double x = r.left() + px;
        curve << QPointF(x, yOfValue(Lane::Rotation, m_timing->pathFrameAt(frameAtX(x))));
    }
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(QPen(kTimingCurve, 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(curve);

    // While dragging, where the key was: how far it has been re-timed.
    if (m_timingDrag) {
        const int k = m_timingDrag->key;
        const QPointF from(xOfFrame(m_timingDrag->play[size_t(k)] / m_timing->frameTime()),
                           yOfValue(Lane::Rotation, m_timing->keyPathFrame(k)));
        painter.setPen(QPen(kTextDim, 1.2));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(from, kHandleRadius, kHandleRadius);
        painter.drawLine(from, timingKeyPoint(k));
    }
    painter.restore();

    painter.save();
    painter.setClipRect(r.adjusted(-6.0, -6.0, 6.0, 6.0));
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (int k = 0; k < m_timing->keyCount(); ++k) {
        const QPointF p = timingKeyPoint(k);
        if (p.x() < l.ruler.left() - kHandleRadius || p.x() > l.ruler.right() + kHandleRadius)
            continue;
        // m_hover holds the dragged handle during a drag too.
        const bool hovered = m_hover == std::pair<int, int>{kTimingHandle, k};
        const double radius = kHandleRadius + (hovered ? 1.5 : 0.0);
        painter.setPen(QPen(hovered ? QColor(Qt::white) : kBackground, 1.5));
        painter.setBrush(kTimingCurve);
        painter.drawEllipse(p, radius, radius);
    }
    painter.restore();

    paintLaneFrame(painter, r, tr("Path time (frames)"));
    paintPlayhead(painter, l, r.bottom());
}

}  // namespace kinema
