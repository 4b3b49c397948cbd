#pragma once

// The items of the pose tree graph (PoseTreeGraphView): a box per node and
// an edge per child, drawn from what the view hands them, never from the
// document directly, so a redraw after a change costs only the items named.

#include <posetree/spatialposetree.h>
#include <views/viewsexport.h>

#include <QGraphicsItem>
#include <QPainterPath>
#include <QString>

#include <vector>

namespace kinema {

// What one node's box shows.
struct GraphNodeInfo {
    QString name;
    int dims = 2;
    int targets = 0;
    int children = 0;           // all of them, collapsed or not
    int hiddenDescendants = 0;  // under a collapsed node
    bool collapsed = false;
    bool embedded = false;  // a clip embedded as its path
    QString file;           // the subtree's own file, when it has one
    bool locked = false;    // that file (or the one it lives in) cannot be written
};

class KINEMA_VIEWS_EXPORT GraphNodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };  // what qgraphicsitem_cast compares
    static constexpr double kWidth = 210.0;
    static constexpr double kHeight = 72.0;

    explicit GraphNodeItem(PoseTreeNodeId id);
    int type() const override { return Type; }
    PoseTreeNodeId nodeId() const { return m_id; }

    void setInfo(GraphNodeInfo info);
    const GraphNodeInfo& info() const { return m_info; }
    // The figure: segments of the output pose projected on the front plane,
    // in [-1, 1]^2 (y up).
    void setFigure(std::vector<QLineF> segments);
    bool hasFigure() const { return !m_figure.empty(); }
    const std::vector<QLineF>& figure() const { return m_figure; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    // Where a click toggles collapsing (the box's bottom centre), in item coordinates.
    QRectF toggleRect() const;
    QPointF topAnchor() const { return pos() + QPointF(kWidth / 2, 0); }
    QPointF bottomAnchor() const { return pos() + QPointF(kWidth / 2, kHeight); }

    // Items are moved by the view, which tells the edges.
    std::vector<class GraphEdgeItem*> edges;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    PoseTreeNodeId m_id;
    GraphNodeInfo m_info;
    std::vector<QLineF> m_figure;
};

// From a child's top to its parent's bottom; labelled with the parent target
// the child feeds ("t3"), dashed when it feeds none.
class KINEMA_VIEWS_EXPORT GraphEdgeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };
    GraphEdgeItem(GraphNodeItem* child, GraphNodeItem* parent);
    int type() const override { return Type; }
    GraphNodeItem* child() const { return m_child; }
    GraphNodeItem* parentNode() const { return m_parent; }
    void setFedTarget(int target);
    void adjust();

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    GraphNodeItem* m_child;
    GraphNodeItem* m_parent;
    int m_fedTarget = -1;
    QPointF m_from, m_to;
};

}  // namespace kinema
