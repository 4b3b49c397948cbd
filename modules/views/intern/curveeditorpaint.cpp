// CurveEditorView's painting: ruler, lanes, curves (decimated to pixel
// columns), key poses, interval bars, playhead and legend.

#include "cursortiminglane.h"
#include "curveeditorcache.h"
#include "curveeditorstyle.h"

#include "../curveeditorview.h"
#include "../workbench.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace kinema {

using namespace intern;

// --- painting ---

void CurveEditorView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), kBackground);
    painter.setFont(tickFont(font()));
    if (nothingShown() || (!m_timing && !clip())) {
        painter.setPen(kTextDim);
        painter.drawText(rect(), Qt::AlignCenter, tr("No clip to show.\nImport a clip or open a project."));
        return;
    }
    const Layout l = layout();
    paintRuler(painter, l);
    if (m_timing) {
        paintTiming(painter, l);
        paintLegend(painter, l);
        return;
    }
    paintLane(painter, l, Lane::Rotation);
    if (!l.translation.isEmpty())
        paintLane(painter, l, Lane::Translation);
    paintKeys(painter, l);
    paintLegend(painter, l);
}

std::pair<std::vector<int>::const_iterator, std::vector<int>::const_iterator> CurveEditorView::visibleKeys() const
{
    static const std::vector<int> none;
    const Clip* shown = clip();
    const std::vector<int>& keys = shown ? shown->keyPoses.frames : none;
    const auto first = std::lower_bound(keys.begin(), keys.end(), int(std::ceil(m_firstFrame)));
    const auto last = std::upper_bound(first, keys.end(), int(std::floor(m_lastFrame)));
    return {first, last};
}

void CurveEditorView::paintRuler(QPainter& painter, const Layout& l) const
{
    painter.fillRect(QRectF(0.0, 0.0, width(), l.bars.bottom()), QColor(0x2a, 0x2d, 0x33));
    painter.setPen(kGridMajor);
    painter.drawLine(QPointF(0.0, l.ruler.bottom()), QPointF(width(), l.ruler.bottom()));
    const double framesPerPixel = (m_lastFrame - m_firstFrame) / std::max(1.0, l.ruler.width());
    const double step = std::max(1.0, niceStep(90.0 * framesPerPixel));
    const double minor = step >= 5.0 ? step / 5.0 : 1.0;
    // Labels under the playhead's tag would be hidden by it: leave them out.
    const SelectionModel& selection = m_workbench.document().selection();
    const double playheadX = playheadShown() ? xOfFrame(selection.currentFrame()) : -1e9;
    const double tagHalf =
        0.5 * painter.fontMetrics().horizontalAdvance(QString::number(selection.currentFrame())) + 5.0;
    painter.save();
    painter.setClipRect(l.ruler.adjusted(-30.0, 0.0, 30.0, 0.0));
    for (double f = std::ceil(std::max(0.0, m_firstFrame) / minor) * minor; f <= m_lastFrame; f += minor) {
        const double x = xOfFrame(f);
        const bool major = std::fmod(f, step) < 0.5 * minor;
        painter.setPen(major ? kText : kTextDim);
        painter.drawLine(QPointF(x, l.ruler.bottom() - (major ? 8.0 : 4.0)), QPointF(x, l.ruler.bottom()));
        const QString label = QString::number(static_cast<long long>(std::llround(f)));
        const double labelHalf = 0.5 * painter.fontMetrics().horizontalAdvance(label);
        if (major && std::abs(x - playheadX) > labelHalf + tagHalf + 2.0)
            painter.drawText(QRectF(x - 40.0, 2.0, 80.0, l.ruler.height() - 10.0), Qt::AlignCenter, label);
    }
    painter.restore();
    painter.setPen(kTextDim);
    painter.drawText(QRectF(4.0, 2.0, kLeftMargin - 8.0, l.ruler.height() - 4.0), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("Frame"));
}

void CurveEditorView::paintGrid(QPainter& painter, const QRectF& r, Lane lane, bool degrees) const
{
    painter.fillRect(r, kLaneBackground);
    const auto& range = m_valueRange[laneIndex(lane)];
    const double valuesPerPixel = (range[1] - range[0]) / std::max(1.0, r.height());
    const double step = niceStep(38.0 * valuesPerPixel);

    // Time grid under the curves.
    const double framesPerPixel = (m_lastFrame - m_firstFrame) / std::max(1.0, r.width());
    const double timeStep = std::max(1.0, niceStep(90.0 * framesPerPixel));
    painter.setPen(QPen(kGridMinor, 1.0));
    for (double f = std::ceil(m_firstFrame / timeStep) * timeStep; f <= m_lastFrame; f += timeStep) {
        const double x = xOfFrame(f);
        if (x >= r.left() && x <= r.right())
            painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    }
    // Value grid and labels.
    for (double v = std::ceil(range[0] / step) * step; v <= range[1]; v += step) {
        const double y = yOfValue(lane, v);
        const bool zero = std::abs(v) < 0.5 * step;
        painter.setPen(QPen(zero ? kZeroLine : kGridMajor, 1.0));
        painter.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        painter.setPen(kText);
        painter.drawText(QRectF(2.0, y - 8.0, kLeftMargin - 8.0, 16.0), Qt::AlignRight | Qt::AlignVCenter,
                         valueLabel(v, step, degrees));
    }
}

void CurveEditorView::paintLane(QPainter& painter, const Layout& l, Lane lane) const
{
    const QRectF r = lane == Lane::Rotation ? l.rotation : l.translation;
    const bool degrees = lane == Lane::Rotation;
    paintGrid(painter, r, lane, degrees);

    // Interval bars of the selected key poses, faintly, so the curve's
    // affected stretch is visible where the handles are dragged.
    const SelectionModel& selection = m_workbench.document().selection();
    const Clip* shown = clip();
    if (shown && selection.clip() == m_clip) {
        for (const DisplacementKey& bar :
             shown->keyPoses.editBars(selection.keyFrames(), shown->motion, selection.joint())) {
            const double x0 = std::max(r.left(), xOfFrame(bar.start));
            const double x1 = std::min(r.right(), xOfFrame(bar.end));
            if (x1 > x0)
                painter.fillRect(QRectF(QPointF(x0, r.top()), QPointF(x1, r.bottom())), QColor(0xd9, 0xa4, 0x3c, 18));
        }
    }

    // Key pose lines under the curves, unless they are so dense they would
    // only grey the lane out (zoomed out on a long clip).
    const auto [firstKey, lastKey] = visibleKeys();
    const double keysShown = double(lastKey - firstKey);
    if (keysShown > 0 && r.width() / keysShown >= 5.0) {
        QPen dashed(kKeyLine, 1.0, Qt::DashLine);
        dashed.setCosmetic(true);  // the hairline rasteriser dashes cheaply; the wide-path stroker does not
        painter.setPen(dashed);
        for (auto it = firstKey; it != lastKey; ++it) {
            if (shown && selection.clip() == m_clip && selection.isSelected(*it))
                continue;
            const double x = xOfFrame(*it);
            painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        }
    }

    painter.save();
    painter.setClipRect(r);
    for (int c = degrees ? RotationX : TranslationX; c <= (degrees ? RotationZ : TranslationZ); ++c)
        if (m_visible[c] && m_cache->hasChannel(c))
            paintCurve(painter, r, static_cast<Channel>(c));
    painter.restore();

    paintLaneFrame(painter, r, degrees ? tr("Rotation (degrees)") : tr("Translation"));
}

void CurveEditorView::paintLaneFrame(QPainter& painter, const QRectF& r, const QString& title) const
{
    painter.setPen(kGridMajor);
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
    // The lane's title, top left, above the curves.
    const QRectF titleRect(r.left() + 6.0, r.top() + 4.0, painter.fontMetrics().horizontalAdvance(title) + 10.0,
                           painter.fontMetrics().height() + 2.0);
    painter.fillRect(titleRect, QColor(0x25, 0x28, 0x2d, 220));
    painter.setPen(kText);
    painter.drawText(titleRect, Qt::AlignCenter, title);
}

void CurveEditorView::paintCurve(QPainter& painter, const QRectF& r, Channel channel) const
{
    const int n = m_cache->frameCount();
    const int first = std::max(0, static_cast<int>(std::floor(m_firstFrame)));
    const int last = std::min(n - 1, static_cast<int>(std::ceil(m_lastFrame)));
    if (first > last)
        return;
    // The mapping once, not per sample (the lane's layout is the same for all).
    const auto& range = m_valueRange[laneIndex(laneOf(channel))];
    const double xScale = r.width() / (m_lastFrame - m_firstFrame);
    const double yScale = r.height() / (range[1] - range[0]);
    auto xOf = [&](double frame) { return r.left() + (frame - m_firstFrame) * xScale; };
    auto yOf = [&](double value) { return r.bottom() - (value - range[0]) * yScale; };
    const QColor colour = kChannelColours[channel];
    const double framesPerPixel = 1.0 / xScale;
    if (framesPerPixel < 1.5) {
        QPolygonF line;
        line.reserve(last - first + 1);
        for (int f = first; f <= last; ++f)
            line << QPointF(xOf(f), yOf(m_cache->value(channel, f)));
        painter.setRenderHint(QPainter::Antialiasing, true);
        if (line.size() <= 400) {
            painter.setPen(QPen(colour, 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            painter.drawPolyline(line);
        } else {
            // A wide antialiased stroke of hundreds of points costs tens of
            // milliseconds in the raster engine; two hairlines half a pixel
            // apart look the same weight at a fraction of the cost.
            QPen hairline(colour, 1.0);
            hairline.setCosmetic(true);
            painter.setPen(hairline);
            painter.drawPolyline(line);
            line.translate(0.0, 0.6);
            painter.drawPolyline(line);
        }
        painter.setRenderHint(QPainter::Antialiasing, false);
        return;
    }
    // More frames than pixels: one min/max column per pixel, so the cost
    // follows the widget width and peaks survive the decimation. Each column
    // also reaches the previous column's last sample, so the curve is
    // unbroken; columns are filled rectangles, which the raster engine draws
    // far faster than a stroked polyline of the same shape.
    const int columns = static_cast<int>(std::ceil(r.width()));
    QVector<QRectF> bars;
    bars.reserve(columns);
    bool havePrevious = false;
    double previousLast = 0.0;
    for (int px = 0; px < columns; ++px) {
        const int f0 = std::max(first, static_cast<int>(std::ceil(m_firstFrame + px * framesPerPixel)));
        const int f1 = std::min(last, static_cast<int>(std::ceil(m_firstFrame + (px + 1) * framesPerPixel)) - 1);
        if (f0 > f1)
            continue;
        const CurveEditorCache::Column c = m_cache->column(channel, f0, f1);
        const double lo = havePrevious ? std::min(c.min, previousLast) : c.min;
        const double hi = havePrevious ? std::max(c.max, previousLast) : c.max;
        const double top = yOf(hi) - 0.8, bottom = yOf(lo) + 0.8;
        bars.append(QRectF(r.left() + px - 0.3, top, 1.6, bottom - top));
        previousLast = c.last;
        havePrevious = true;
    }
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(Qt::NoPen);
    painter.setBrush(colour);
    painter.drawRects(bars);
    painter.setBrush(Qt::NoBrush);
}

void CurveEditorView::paintKeys(QPainter& painter, const Layout& l) const
{
    const Clip* shown = clip();
    const SelectionModel& selection = m_workbench.document().selection();
    const bool ours = selection.clip() == m_clip;
    const int chosen = ours ? selection.chosenKeyFrame() : -1;
    const double bottom = l.translation.isEmpty() ? l.rotation.bottom() : l.translation.bottom();
    auto visible = [&](double x) { return x >= l.ruler.left() && x <= l.ruler.right(); };

    // Ticks of all key poses on the ruler (their lines are under the curves,
    // see paintLane); the selected ones get full lines here.
    const auto [firstKey, lastKey] = visibleKeys();
    painter.setPen(QPen(kKeyLine.lighter(130), 1.0));
    for (auto it = firstKey; it != lastKey; ++it) {
        const double x = xOfFrame(*it);
        painter.drawLine(QPointF(x, l.ruler.bottom() - 5.0), QPointF(x, l.ruler.bottom()));
    }
    if (ours) {
        for (const DisplacementKey& bar :
             shown->keyPoses.editBars(selection.keyFrames(), shown->motion, selection.joint())) {
            const double x0 = std::max(l.bars.left(), xOfFrame(bar.start));
            const double x1 = std::min(l.bars.right(), xOfFrame(bar.end));
            const QRectF strip(QPointF(x0, l.bars.top() + 3.0), QPointF(x1, l.bars.bottom() - 3.0));
            if (x1 > x0) {
                painter.setRenderHint(QPainter::Antialiasing, true);
                painter.setPen(Qt::NoPen);
                painter.setBrush(kBarFill);
                painter.drawRoundedRect(strip, 2.0, 2.0);
                // The blend's own shape (DisplacementCurve's cubic): how much
                // of the edit each frame gets, so a user sees the ramp before
                // editing rather than after.
                QPainterPath ramp;
                const int samples = std::clamp(int(x1 - x0), 8, 256);
                for (int i = 0; i <= samples; ++i) {
                    const double x = x0 + (x1 - x0) * i / samples;
                    const double w = DisplacementCurve::weight(bar, frameAtX(x));
                    const QPointF p(x, strip.bottom() - w * strip.height());
                    if (i == 0)
                        ramp.moveTo(p);
                    else
                        ramp.lineTo(p);
                }
                painter.setBrush(Qt::NoBrush);
                painter.setPen(QPen(kBarEnd, 1.0));
                painter.drawPath(ramp);
                painter.setPen(Qt::NoPen);
                painter.setBrush(kBarEnd);
                for (double end : {bar.start, bar.end}) {
                    const double x = xOfFrame(end);
                    if (visible(x))
                        painter.drawEllipse(QPointF(x, strip.center().y()), 3.0, 3.0);
                }
                painter.setRenderHint(QPainter::Antialiasing, false);
            }
        }
        for (int key : selection.keyFrames()) {
            const double x = xOfFrame(key);
            if (!visible(x))
                continue;
            const bool isChosen = key == chosen;
            painter.setPen(QPen(isChosen ? kChosenKey : kSelectedKey, isChosen ? 2.0 : 1.0));
            painter.drawLine(QPointF(x, l.ruler.bottom() - 6.0), QPointF(x, bottom));
        }
        // Handles on the rotation curves at the selected key frames.
        const bool editable = m_workbench.handlesGesture(GestureKind::PoseEdit);
        painter.save();
        painter.setClipRect(l.rotation.adjusted(-6.0, -6.0, 6.0, 6.0));
        painter.setRenderHint(QPainter::Antialiasing, true);
        for (int key : selection.keyFrames()) {
            if (key < 0 || key >= m_cache->frameCount() || !visible(xOfFrame(key)))
                continue;
            for (int c = RotationX; c <= RotationZ; ++c) {
                if (!m_visible[c])
                    continue;
                const QPointF p = samplePoint(static_cast<Channel>(c), key);
                // m_hover holds the dragged handle during a drag too.
                const bool hovered = m_hover == std::pair<int, int>{c, key};
                const double radius = kHandleRadius + (key == chosen ? 1.0 : 0.0) + (hovered ? 1.5 : 0.0);
                painter.setPen(QPen(key == chosen ? QColor(Qt::white) : kBackground, 1.5));
                painter.setBrush(editable ? kChannelColours[c] : kTextDim);
                painter.drawEllipse(p, radius, radius);
            }
        }
        painter.restore();
    }

    if (ours)
        paintPlayhead(painter, l, bottom);
}

void CurveEditorView::paintPlayhead(QPainter& painter, const Layout& l, double bottom) const
{
    // Over everything, with its frame in a tag on the ruler.
    const int current = m_workbench.document().selection().currentFrame();
    const double x = xOfFrame(current);
    if (current >= 0 && x >= l.ruler.left() && x <= l.ruler.right()) {
        painter.setPen(QPen(kPlayhead, 1.5));
        painter.drawLine(QPointF(x, l.ruler.top() + 2.0), QPointF(x, bottom));
        const QString text = QString::number(current);
        const double w = painter.fontMetrics().horizontalAdvance(text) + 10.0;
        const QRectF tag(x - 0.5 * w, 2.0, w, l.ruler.height() - 10.0);
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kPlayhead);
        painter.drawRoundedRect(tag, 3.0, 3.0);
        painter.setPen(kBackground);
        painter.drawText(tag, Qt::AlignCenter, text);
        painter.setRenderHint(QPainter::Antialiasing, false);
    }
}

CurveEditorView::LegendLayout CurveEditorView::legendLayout(int lane, const Layout& l) const
{
    LegendLayout out;
    const QRectF r = lane == 0 ? l.rotation : l.translation;
    const Clip* shown = clip();
    if (r.isEmpty() || nothingShown() || (!m_timing && !shown))
        return out;
    const QFontMetricsF fm(tickFont(font()));
    double x = r.right() - 8.0;
    const double y = r.top() + 5.0;
    const double h = fm.height() + 4.0;
    if (m_timing) {
        // One channel, named by its node; nothing to hide.
        const QString title = tr("Cursor timing of \"%1\"").arg(m_timing->nodeName());
        out.title = fm.elidedText(title, Qt::ElideMiddle, std::max(0.0, r.width() - 200.0));
        const double w = fm.horizontalAdvance(out.title) + 6.0;
        out.titleRect = QRectF(x - w, y, w, h);
        out.box = out.titleRect.adjusted(-4.0, -1.0, 4.0, 1.0);
        return out;
    }
    for (int c = lane == 0 ? RotationZ : TranslationZ; c >= (lane == 0 ? RotationX : TranslationX); --c) {
        const double w = 18.0 + fm.horizontalAdvance(channelName(c)) + 6.0;
        x -= w;
        out.entries.emplace_back(c, QRectF(x, y, w, h));
        x -= 4.0;
    }
    QRectF box = out.entries.front().second;
    for (const auto& e : out.entries)
        box = box.united(e.second);
    // The title takes what room the lane has left of the entries and is
    // elided to it, so the legend never reaches over the value axis (long
    // rig names, narrow docks).
    if (lane == 0) {
        const int joint = m_cache->joint();
        const QString title = QStringLiteral("%1  \u00b7  %2")
                                  .arg(QString::fromStdString(shown->motion.skeleton().joint(joint).name),
                                       QString::fromLatin1(rotationOrderName(m_cache->order()).data(), 3));
        const double room = box.left() - r.left() - 16.0;
        if (room >= 40.0)
            out.title = fm.elidedText(title, Qt::ElideMiddle, room - 12.0);
        if (!out.title.isEmpty()) {
            out.titleRect = QRectF(box.left() - (fm.horizontalAdvance(out.title) + 12.0), y,
                                   fm.horizontalAdvance(out.title) + 6.0, h);
            box.setLeft(out.titleRect.left());
        }
    }
    out.box = box.adjusted(-4.0, -1.0, 4.0, 1.0);
    return out;
}

QRectF CurveEditorView::legendRect(Lane lane) const
{
    return legendLayout(laneIndex(lane), layout()).box;
}

QString CurveEditorView::legendTitle(Lane lane) const
{
    return legendLayout(laneIndex(lane), layout()).title;
}

void CurveEditorView::paintLegend(QPainter& painter, const Layout& l) const
{
    for (int lane = 0; lane < 2; ++lane) {
        const LegendLayout legend = legendLayout(lane, l);
        if (legend.box.isEmpty())
            continue;
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setPen(QPen(kGridMajor, 1.0));
        painter.setBrush(QColor(0x1d, 0x1f, 0x23, 225));
        painter.drawRoundedRect(legend.box, 4.0, 4.0);
        if (!legend.title.isEmpty()) {
            painter.setPen(kText);
            painter.drawText(legend.titleRect, Qt::AlignCenter, legend.title);
        }
        for (const auto& [c, rect] : legend.entries) {
            const QColor colour = m_visible[c] ? kChannelColours[c] : kTextDim;
            painter.setPen(QPen(colour, 2.5, Qt::SolidLine, Qt::RoundCap));
            const double cy = rect.center().y();
            painter.drawLine(QPointF(rect.left() + 3.0, cy), QPointF(rect.left() + 15.0, cy));
            painter.setPen(m_visible[c] ? kText : kTextDim);
            painter.drawText(QRectF(rect.left() + 18.0, rect.top(), rect.width() - 18.0, rect.height()),
                             Qt::AlignLeft | Qt::AlignVCenter, channelName(c));
        }
        painter.setRenderHint(QPainter::Antialiasing, false);
    }
}

int CurveEditorView::legendEntryAt(const QPointF& point) const
{
    const Layout l = layout();
    for (int lane = 0; lane < 2; ++lane)
        for (const auto& [c, rect] : legendLayout(lane, l).entries)
            if (rect.contains(point))
                return c;
    return -1;
}

}  // namespace kinema
