#include "timelineoverview.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace kinema {

namespace {

constexpr double kSideMargin = 8.0;
const QColor kStripBackground(0x1d, 0x1f, 0x23);
const QColor kTrack(0x2b, 0x2e, 0x34);
const QColor kShownWindow(0x4a, 0x50, 0x5a);
const QColor kShownEdge(0x8a, 0x92, 0x9e);
const QColor kTick(0x6a, 0x70, 0x7a);
const QColor kSelectedTick(0x4d, 0xe6, 0x8c);
const QColor kChosenTick(0xff, 0xd6, 0x33);
const QColor kPlayheadLine(0xf2, 0x4d, 0x59);

}  // namespace

TimelineOverview::TimelineOverview(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("timelineOverview"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setCursor(Qt::PointingHandCursor);
    setToolTip(tr("The whole clip: the bright window is what the timeline shows; click or drag to go there"));
}

QSize TimelineOverview::sizeHint() const
{
    return {400, 22};
}

QSize TimelineOverview::minimumSizeHint() const
{
    return {60, 22};
}

void TimelineOverview::setClip(int frameCount, std::vector<int> keyFrames)
{
    m_frameCount = std::max(0, frameCount);
    m_keyFrames = std::move(keyFrames);
    update();
}

void TimelineOverview::setSelection(int chosenKeyFrame, std::vector<int> selectedKeyFrames)
{
    m_chosen = chosenKeyFrame;
    m_selected = std::move(selectedKeyFrames);
    update();
}

void TimelineOverview::setPlayhead(int frame)
{
    if (frame == m_playhead)
        return;
    m_playhead = frame;
    update();
}

void TimelineOverview::setShownRange(double first, double last)
{
    if (!std::isfinite(first) || !std::isfinite(last))
        return;
    m_shownFirst = std::min(first, last);
    m_shownLast = std::max(first, last);
    update();
}

double TimelineOverview::xOfFrame(double frame) const
{
    const double span = std::max(1, m_frameCount - 1);
    return kSideMargin + (width() - 2.0 * kSideMargin) * frame / span;
}

double TimelineOverview::frameAtX(double x) const
{
    const double usable = std::max(1.0, width() - 2.0 * kSideMargin);
    return (x - kSideMargin) / usable * std::max(1, m_frameCount - 1);
}

void TimelineOverview::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), kStripBackground);
    if (m_frameCount <= 0)
        return;
    const double top = 3.0, bottom = height() - 3.0;
    painter.fillRect(QRectF(QPointF(xOfFrame(0), top + 4.0), QPointF(xOfFrame(m_frameCount - 1), bottom - 4.0)),
                     kTrack);
    // The stretch the 3D view shows, at least a few pixels so it never vanishes.
    double x0 = std::clamp(xOfFrame(m_shownFirst), 0.0, double(width()));
    double x1 = std::clamp(xOfFrame(m_shownLast), 0.0, double(width()));
    if (x1 - x0 < 4.0) {
        const double mid = 0.5 * (x0 + x1);
        x0 = mid - 2.0;
        x1 = mid + 2.0;
    }
    painter.fillRect(QRectF(QPointF(x0, top), QPointF(x1, bottom)), kShownWindow);
    painter.setPen(QPen(kShownEdge, 1.0));
    painter.drawRect(QRectF(QPointF(x0, top), QPointF(x1, bottom)).adjusted(0.5, 0.5, -0.5, -0.5));

    auto tick = [&](int frame, const QColor& colour, double inset) {
        const double x = std::round(xOfFrame(frame)) + 0.5;
        painter.setPen(QPen(colour, 1.0));
        painter.drawLine(QPointF(x, top + inset), QPointF(x, bottom - inset));
    };
    // Dense clips have more key poses than pixels: one tick per pixel column.
    int lastColumn = -1;
    for (int f : m_keyFrames) {
        const int column = int(xOfFrame(f));
        if (column == lastColumn)
            continue;
        lastColumn = column;
        tick(f, kTick, 5.0);
    }
    for (int f : m_selected)
        tick(f, f == m_chosen ? kChosenTick : kSelectedTick, 2.0);
    if (m_playhead >= 0) {
        const double x = std::round(xOfFrame(m_playhead)) + 0.5;
        painter.setPen(QPen(kPlayheadLine, 2.0));
        painter.drawLine(QPointF(x, 0.0), QPointF(x, height()));
    }
}

void TimelineOverview::request(double x)
{
    if (m_frameCount <= 0)
        return;
    const double frame = std::clamp(frameAtX(x), 0.0, double(m_frameCount - 1));
    emit frameRequested(int(std::lround(frame)));
}

void TimelineOverview::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        request(event->position().x());
}

void TimelineOverview::mouseMoveEvent(QMouseEvent* event)
{
    if (event->buttons() & Qt::LeftButton)
        request(event->position().x());
}

}  // namespace kinema
