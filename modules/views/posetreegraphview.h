#pragma once

#include <document/documenttree.h>
#include <views/viewsexport.h>

#include <QCborMap>
#include <QGraphicsView>

#include <map>
#include <memory>
#include <set>
#include <vector>

class QLineEdit;

namespace kinema {

class GraphEdgeItem;
class GraphNodeItem;
struct DocumentChange;
class Workbench;

// The node-graph editor of the selected pose tree (dock "Pose Tree";
// Spatial pose trees, §3): a box per node with its name, dimension, number of
// targets and a small figure of its current output pose; an edge from each
// child to the parent target it feeds. Every edit is a "posetree" operation
// on the document's undo stack, so the graph, edit scripts and the command
// line share one path.
//
// Mouse: click selects (ctrl adds), a drag on empty space selects by
// rectangle, dragging a box moves it (kept in the project), dragging an edge
// onto another box re-parents its child, the box's bottom toggle collapses
// its subtree, double-click renames in place; wheel zooms around the
// cursor, middle drag pans. Keys: Insert adds a child, Delete deletes the
// selected nodes with their subtrees, F2 renames, F frames all, L lays out.
class KINEMA_VIEWS_EXPORT PoseTreeGraphView : public QGraphicsView {
    Q_OBJECT
public:
    explicit PoseTreeGraphView(Workbench& workbench, QWidget* parent = nullptr);
    ~PoseTreeGraphView() override;

    QCborMap saveViewState() const;
    void restoreViewState(const QCborMap& state);

    PoseTreeId shownTree() const { return m_tree; }
    GraphNodeItem* item(PoseTreeNodeId node) const;
    GraphEdgeItem* edgeTo(PoseTreeNodeId child) const;
    bool isCollapsed(PoseTreeNodeId node) const { return m_collapsed.count(node) != 0; }
    void setCollapsed(PoseTreeNodeId node, bool collapsed);
    // Every node's box from the tidy-tree layout, the boxes a user dragged
    // included (the Auto Layout command).
    void autoLayout();
    void frameAll();
    // Starts renaming `node` in place (F2, double-click).
    void beginRename(PoseTreeNodeId node);
    QLineEdit* renameEditor() const { return m_renameEditor; }
    // Boxes whose figure was recomputed by the last change (tests, benches).
    int lastFiguresUpdated() const { return m_lastFigures; }

    // The edits, as the mouse and keys make them.
    void addChild(PoseTreeNodeId parent, int dims);
    void deleteNodes(std::vector<PoseTreeNodeId> nodes);
    void reparent(PoseTreeNodeId node, PoseTreeNodeId parent);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    struct TreeViewState {
        std::map<PoseTreeNodeId, QPointF> placed;  // boxes the user dragged
        std::set<PoseTreeNodeId> collapsed;
    };
    const DocumentTree* tree() const;
    void showTree(PoseTreeId tree);
    void rebuild();
    void autoLayoutKeepingPlaced();
    void onDocumentChanged(const DocumentChange& change);
    void updateInfo(PoseTreeNodeId node);
    // The node's figure and those of its ancestors (their outputs blend it).
    void updateFigures(const std::vector<PoseTreeNodeId>& nodes);
    void updateFigure(GraphNodeItem* item);
    void syncSelectionFromModel();
    void syncSelectionToModel();
    bool run(const QJsonObject& operation);
    void saveTreeState();

    Workbench& m_workbench;
    std::unique_ptr<QGraphicsScene> m_scene;
    PoseTreeId m_tree = kNoPoseTree;
    std::map<PoseTreeNodeId, GraphNodeItem*> m_items;
    std::map<PoseTreeNodeId, GraphEdgeItem*> m_edges;  // by child
    std::set<PoseTreeNodeId> m_collapsed;
    std::map<PoseTreeNodeId, QPointF> m_placed;
    std::map<int, TreeViewState> m_savedTrees;  // by the tree's place in the document
    bool m_syncing = false;
    int m_lastFigures = 0;
    std::map<QString, bool> m_readOnly;  // file -> read-only, within one rebuild or change
    QLineEdit* m_renameEditor = nullptr;
    PoseTreeNodeId m_renaming = kNoPoseTreeNode;
    // Re-parenting by an edge: the child being carried, and the line shown.
    PoseTreeNodeId m_carried = kNoPoseTreeNode;
    QGraphicsLineItem* m_carryLine = nullptr;
    QPoint m_panFrom;
    bool m_panning = false;
    bool m_movedBoxes = false;
    bool m_userMovedView = false;
};

}  // namespace kinema
