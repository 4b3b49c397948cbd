#include "posetreegraphitems.h"

#include <QApplication>
#include <QPainter>
#include <QPalette>
#include <QStyleOptionGraphicsItem>

namespace kinema {

GraphNodeItem::GraphNodeItem(PoseTreeNodeId id) : m_id(id)
{
    setFlags(ItemIsSelectable | ItemIsMovable | ItemSendsGeometryChanges);
    setZValue(1.0);
    // A box repaints from its cache when an edge or a neighbour moves.
    setCacheMode(DeviceCoordinateCache);
}

void GraphNodeItem::setInfo(GraphNodeInfo info)
{
    m_info = std::move(info);
    update();
}

void GraphNodeItem::setFigure(std::vector<QLineF> segments)
{
    m_figure = std::move(segments);
    update();
}

QRectF GraphNodeItem::boundingRect() const
{
    return QRectF(-2, -2, kWidth + 4, kHeight + 10);
}

QRectF GraphNodeItem::toggleRect() const
{
    return QRectF(kWidth / 2 - 8, kHeight - 4, 16, 12);
}

void GraphNodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const QPalette palette = QApplication::palette();
    const double detail = option->levelOfDetailFromTransform(painter->worldTransform());
    const QRectF box(0, 0, kWidth, kHeight);
    QColor fill = palette.color(QPalette::Base);
    if (m_info.locked)
        fill = fill.darker(108);
    painter->setPen(QPen(isSelected() ? palette.color(QPalette::Highlight) : palette.color(QPalette::Mid),
                         isSelected() ? 2.5 : 1.0));
    painter->setBrush(fill);
    // Zoomed far out a box is a rectangle: text and figure cannot be read
    // there, and skipping them keeps a thousand boxes within a frame.
    if (detail < 0.35) {
        painter->drawRect(box);
        return;
    }
    painter->drawRoundedRect(box, 6, 6);

    const double figureSize = kHeight - 16;
    const QRectF figureBox(kWidth - figureSize - 8, 8, figureSize, figureSize);
    if (!m_figure.empty() && detail >= 0.5) {
        painter->save();
        painter->setClipRect(figureBox);
        painter->translate(figureBox.center());
        painter->scale(figureSize / 2.2, -figureSize / 2.2);
        QPen pen(palette.color(QPalette::Text), 0);
        pen.setCosmetic(true);
        pen.setWidthF(1.4);
        painter->setPen(pen);
        painter->drawLines(m_figure.data(), static_cast<int>(m_figure.size()));
        painter->restore();
    }

    const QRectF textBox(8, 6, kWidth - figureSize - 18, kHeight - 12);
    QFont font = painter->font();
    font.setBold(true);
    painter->setFont(font);
    painter->setPen(palette.color(QPalette::Text));
    const QFontMetricsF metrics(font);
    painter->drawText(QRectF(textBox.left(), textBox.top(), textBox.width(), metrics.height()), Qt::AlignLeft,
                      metrics.elidedText(m_info.name, Qt::ElideRight, textBox.width()));
    font.setBold(false);
    painter->setFont(font);
    const QFontMetricsF plain(font);
    double y = textBox.top() + metrics.height() + 2;
    auto line = [&](const QString& text, const QColor& color, bool lock = false) {
        double left = textBox.left();
        if (lock) {
            // A padlock drawn, not a glyph: no font here is sure to have one.
            const double h = plain.height(), size = h * 0.6;
            const QRectF body(left, y + h - size - 1, size, size * 0.7);
            painter->setPen(QPen(color, 1.2));
            painter->setBrush(color);
            painter->drawRect(body);
            painter->setBrush(Qt::NoBrush);
            painter->drawArc(QRectF(body.left() + size * 0.2, body.top() - size * 0.5, size * 0.6, size * 0.9), 0,
                             180 * 16);
            left += size + 4;
        }
        painter->setPen(color);
        painter->drawText(QRectF(left, y, textBox.right() - left, plain.height()), Qt::AlignLeft,
                          plain.elidedText(text, Qt::ElideMiddle, textBox.right() - left));
        y += plain.height();
    };
    const QColor dim = palette.color(QPalette::PlaceholderText);
    line(QApplication::translate("kinema::PoseTreeGraphView", "%1D · %n target(s)", nullptr, m_info.targets)
             .arg(m_info.dims),
         palette.color(QPalette::Text));
    if (m_info.embedded)
        line(QApplication::translate("kinema::PoseTreeGraphView", "embedded clip"), dim);
    if (!m_info.file.isEmpty())
        line(m_info.file, dim, m_info.locked);
    else if (m_info.locked)
        line(QApplication::translate("kinema::PoseTreeGraphView", "read-only"), dim, true);

    if (m_info.children > 0) {
        const QRectF toggle = toggleRect();
        painter->setPen(palette.color(QPalette::Mid));
        painter->setBrush(palette.color(QPalette::Button));
        painter->drawRoundedRect(toggle, 3, 3);
        painter->setPen(palette.color(QPalette::ButtonText));
        painter->drawText(toggle, Qt::AlignCenter,
                          m_info.collapsed ? QStringLiteral("+%1").arg(m_info.hiddenDescendants) : QStringLiteral("−"));
    }
}

QVariant GraphNodeItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    if (change == ItemPositionHasChanged)
        for (GraphEdgeItem* edge : edges)
            edge->adjust();
    return QGraphicsItem::itemChange(change, value);
}

GraphEdgeItem::GraphEdgeItem(GraphNodeItem* child, GraphNodeItem* parent) : m_child(child), m_parent(parent)
{
    setZValue(0.0);
    child->edges.push_back(this);
    parent->edges.push_back(this);
    adjust();
}

void GraphEdgeItem::setFedTarget(int target)
{
    if (target == m_fedTarget)
        return;
    m_fedTarget = target;
    update();
}

void GraphEdgeItem::adjust()
{
    prepareGeometryChange();
    m_from = m_child->topAnchor();
    m_to = m_parent->bottomAnchor() + QPointF(0, 8);
}

QRectF GraphEdgeItem::boundingRect() const
{
    return QRectF(m_from, m_to).normalized().adjusted(-30, -14, 30, 14);
}

QPainterPath GraphEdgeItem::shape() const
{
    // A band along the line, wide enough to grab with a mouse.
    QPainterPath path(m_from);
    path.lineTo(m_to);
    QPainterPathStroker stroker;
    stroker.setWidth(10);
    return stroker.createStroke(path);
}

void GraphEdgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const QPalette palette = QApplication::palette();
    QPen pen(palette.color(QPalette::Mid), 1.5);
    if (m_fedTarget < 0)
        pen.setStyle(Qt::DashLine);
    painter->setPen(pen);
    painter->drawLine(m_from, m_to);
    if (m_fedTarget >= 0 && option->levelOfDetailFromTransform(painter->worldTransform()) >= 0.5) {
        painter->setBrush(palette.color(QPalette::Mid));
        painter->drawEllipse(m_to, 3, 3);
        painter->setPen(palette.color(QPalette::Text));
        painter->drawText(QRectF(m_to.x() + 5, m_to.y(), 40, 14), Qt::AlignLeft | Qt::AlignTop,
                          QStringLiteral("t%1").arg(m_fedTarget));
    }
}

}  // namespace kinema
