#include "posetreegraphview.h"

#include "intern/posetreegraphitems.h"
#include "treelayout.h"
#include "workbench.h"

#include <editing/posetreetechnique.h>
#include <motion/forwardkinematics.h>

#include <QCborArray>
#include <QContextMenuEvent>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsLineItem>
#include <QGraphicsScene>
#include <QInputDialog>
#include <QJsonArray>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QScrollBar>
#include <QUndoStack>

#include <algorithm>

namespace kinema {

namespace {

// Of the figure's half height or width (a box's figure is 2.2 of them across).
constexpr double kShortestFigureSegment = 1e-3;

QJsonObject treeOperation(const char* action)
{
    return QJsonObject{{QStringLiteral("technique"), QString::fromLatin1(PoseTreeTechnique::kId)},
                       {QStringLiteral("action"), QString::fromLatin1(action)}};
}

}  // namespace

PoseTreeGraphView::PoseTreeGraphView(Workbench& workbench, QWidget* parent)
    : QGraphicsView(parent), m_workbench(workbench), m_scene(std::make_unique<QGraphicsScene>())
{
    setScene(m_scene.get());
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setDragMode(QGraphicsView::RubberBandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    // Boxes repaint from their caches; only what moved is drawn again.
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setOptimizationFlags(QGraphicsView::DontSavePainterState);
    setMinimumSize(200, 150);
    setFocusPolicy(Qt::StrongFocus);

    Document& document = workbench.document();
    connect(&document, &Document::changed, this, &PoseTreeGraphView::onDocumentChanged);
    connect(&document.selection(), &SelectionModel::treeChanged, this, [this](PoseTreeId tree) { showTree(tree); });
    connect(&document.selection(), &SelectionModel::nodeSelectionChanged, this,
            &PoseTreeGraphView::syncSelectionFromModel);
    connect(m_scene.get(), &QGraphicsScene::selectionChanged, this, &PoseTreeGraphView::syncSelectionToModel);
    showTree(document.selection().tree());
}

PoseTreeGraphView::~PoseTreeGraphView()
{
    // Items go with the scene, before the edges' pointers to boxes dangle.
    m_scene->clear();
}

const DocumentTree* PoseTreeGraphView::tree() const
{
    return m_workbench.document().tree(m_tree);
}

GraphNodeItem* PoseTreeGraphView::item(PoseTreeNodeId node) const
{
    const auto it = m_items.find(node);
    return it == m_items.end() ? nullptr : it->second;
}

GraphEdgeItem* PoseTreeGraphView::edgeTo(PoseTreeNodeId child) const
{
    const auto it = m_edges.find(child);
    return it == m_edges.end() ? nullptr : it->second;
}

void PoseTreeGraphView::saveTreeState()
{
    const std::vector<PoseTreeId> trees = m_workbench.document().treeIds();
    const auto place = std::find(trees.begin(), trees.end(), m_tree);
    if (place == trees.end())
        return;
    m_savedTrees[static_cast<int>(place - trees.begin())] = TreeViewState{m_placed, m_collapsed};
}

void PoseTreeGraphView::showTree(PoseTreeId tree)
{
    if (tree != m_tree)
        saveTreeState();
    m_tree = tree;
    m_placed.clear();
    m_collapsed.clear();
    const std::vector<PoseTreeId> trees = m_workbench.document().treeIds();
    const auto place = std::find(trees.begin(), trees.end(), m_tree);
    if (place != trees.end()) {
        const auto saved = m_savedTrees.find(static_cast<int>(place - trees.begin()));
        if (saved != m_savedTrees.end()) {
            m_placed = saved->second.placed;
            m_collapsed = saved->second.collapsed;
        }
    }
    rebuild();
    m_userMovedView = false;
    frameAll();
}

void PoseTreeGraphView::rebuild()
{
    m_readOnly.clear();
    m_syncing = true;
    m_scene->clear();
    m_items.clear();
    m_edges.clear();
    m_carryLine = nullptr;
    const DocumentTree* entry = tree();
    if (!entry || entry->tree.root() == kNoPoseTreeNode) {
        m_syncing = false;
        return;
    }
    const SpatialPoseTree& t = entry->tree;
    // Visible nodes: depth first, not below a collapsed node.
    std::vector<PoseTreeNodeId> visible;
    std::vector<PoseTreeNodeId> stack{t.root()};
    while (!stack.empty()) {
        const PoseTreeNodeId id = stack.back();
        stack.pop_back();
        visible.push_back(id);
        if (m_collapsed.count(id))
            continue;
        const auto& children = t.node(id)->children;
        stack.insert(stack.end(), children.rbegin(), children.rend());
    }
    for (PoseTreeNodeId id : visible) {
        auto* box = new GraphNodeItem(id);
        m_scene->addItem(box);
        m_items[id] = box;
    }
    for (PoseTreeNodeId id : visible) {
        const PoseTreeNode* n = t.node(id);
        if (n->parent == kNoPoseTreeNode)
            continue;
        auto* edge = new GraphEdgeItem(m_items[id], m_items[n->parent]);
        m_scene->addItem(edge);
        m_edges[id] = edge;
    }
    autoLayoutKeepingPlaced();
    for (PoseTreeNodeId id : visible)
        updateInfo(id);
    updateFigures(visible);
    m_syncing = false;
    syncSelectionFromModel();
}

void PoseTreeGraphView::updateInfo(PoseTreeNodeId id)
{
    GraphNodeItem* box = item(id);
    const DocumentTree* entry = tree();
    const PoseTreeNode* n = entry ? entry->tree.node(id) : nullptr;
    if (!box || !n)
        return;
    GraphNodeInfo info;
    info.name = QString::fromStdString(n->name);
    info.dims = n->dims;
    info.targets = static_cast<int>(n->targets.size());
    info.children = static_cast<int>(n->children.size());
    info.collapsed = m_collapsed.count(id) != 0;
    if (info.collapsed) {
        std::vector<PoseTreeNodeId> stack = n->children;
        while (!stack.empty()) {
            const PoseTreeNode* d = entry->tree.node(stack.back());
            stack.pop_back();
            ++info.hiddenDescendants;
            stack.insert(stack.end(), d->children.begin(), d->children.end());
        }
    }
    info.embedded = n->clip >= 0;
    info.file = QString::fromStdString(n->subtreeFile);
    const QString file = nodeFile(*entry, id);
    if (!file.isEmpty()) {
        // Boxes of one file share its answer: a rebuild of a thousand boxes
        // asks the file system once per file, not once per box.
        const auto known = m_readOnly.find(file);
        info.locked = known != m_readOnly.end() ? known->second : (m_readOnly[file] = isReadOnlyFile(file));
    }
    box->setInfo(std::move(info));
    if (GraphEdgeItem* edge = edgeTo(id)) {
        int fed = -1;
        const PoseTreeNode* parent = entry->tree.node(n->parent);
        for (size_t t = 0; parent && t < parent->targets.size(); ++t)
            if (parent->targets[t].child == id)
                fed = static_cast<int>(t);
        edge->setFedTarget(fed);
    }
}

void PoseTreeGraphView::updateFigure(GraphNodeItem* box)
{
    const DocumentTree* entry = tree();
    const SpatialPoseTree& t = entry->tree;
    const Skeleton& skeleton = t.skeleton();
    if (skeleton.jointCount() == 0)
        return;
    const double time = m_workbench.document().selection().currentFrame() * t.frameTime();
    const Pose pose = t.evaluate(box->nodeId(), time);
    const std::vector<Eigen::Vector3d> points = forwardKinematics(skeleton, pose);
    // The front plane: the up axis of the tree's first clip (Y without clips)
    // against the first axis across it.
    int up = 1;
    if (!t.clips().empty() && t.clips().front().motion)
        up = estimateGround(*t.clips().front().motion).upAxis;
    const int across = up == 0 ? 2 : 0;
    double low = points.front()[up], high = low, left = points.front()[across], right = left;
    for (const Eigen::Vector3d& p : points) {
        low = std::min(low, p[up]);
        high = std::max(high, p[up]);
        left = std::min(left, p[across]);
        right = std::max(right, p[across]);
    }
    // The larger extent fits the square: a T-pose is as wide as it is tall.
    const double scale = std::max({high - low, right - left, 1e-9}) / 2.0;
    const double centreAcross = (left + right) / 2.0, centreUp = (low + high) / 2.0;
    auto project = [&](const Eigen::Vector3d& p) {
        return QPointF((p[across] - centreAcross) / scale, (p[up] - centreUp) / scale);
    };
    std::vector<QLineF> segments;
    for (int j = 1; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).parent >= 0)
            segments.emplace_back(project(points[static_cast<size_t>(skeleton.joint(j).parent)]),
                                  project(points[static_cast<size_t>(j)]));
    for (int e = 0; e < skeleton.endSiteCount(); ++e)
        segments.emplace_back(project(points[static_cast<size_t>(skeleton.endSites()[static_cast<size_t>(e)].parent)]),
                              project(points[static_cast<size_t>(skeleton.jointCount() + e)]));
    // A bone seen end-on projects to a point. Qt's raster engine draws such a
    // zero-length line under the box's scale as a bar across the whole
    // figure (the toes of a CMU walk, the twist bones of an iClone rig), so
    // it is left out: it shows nothing anyway.
    std::erase_if(segments, [](const QLineF& s) { return s.length() < kShortestFigureSegment; });
    box->setFigure(std::move(segments));
}

void PoseTreeGraphView::updateFigures(const std::vector<PoseTreeNodeId>& nodes)
{
    const DocumentTree* entry = tree();
    if (!entry)
        return;
    std::set<PoseTreeNodeId> affected;
    for (PoseTreeNodeId id : nodes)
        for (const PoseTreeNode* n = entry->tree.node(id); n && affected.insert(n->id).second;
             n = entry->tree.node(n->parent)) {
        }
    m_lastFigures = 0;
    for (PoseTreeNodeId id : affected)
        if (GraphNodeItem* box = item(id)) {
            updateFigure(box);
            ++m_lastFigures;
        }
}

void PoseTreeGraphView::onDocumentChanged(const DocumentChange& change)
{
    m_readOnly.clear();  // asked afresh for every change
    if (change.has(DocumentChange::Reset) || (change.has(DocumentChange::TreeRemoved) && change.tree == m_tree)) {
        m_savedTrees.clear();
        showTree(m_workbench.document().selection().tree());
        return;
    }
    if (!change.has(DocumentChange::Tree) || change.tree != m_tree)
        return;
    bool structural = false;
    std::vector<PoseTreeNodeId> figures;
    std::set<PoseTreeNodeId> infos;
    for (const PoseTreeChange& c : change.treeChanges) {
        switch (c.kind) {
        case PoseTreeChange::Kind::NodeAdded:
        case PoseTreeChange::Kind::NodeRemoved:
            structural = true;
            break;
        case PoseTreeChange::Kind::NodeChanged: {
            // A node under another parent, or one whose children changed,
            // changes the graph's shape.
            const PoseTreeNode* n = tree()->tree.node(c.node);
            const GraphEdgeItem* edge = edgeTo(c.node);
            if (!n || (edge ? edge->parentNode()->nodeId() != n->parent : n->parent != kNoPoseTreeNode))
                structural = true;
            infos.insert(c.node);
            figures.push_back(c.node);
            break;
        }
        case PoseTreeChange::Kind::TargetsChanged:
            infos.insert(c.node);
            for (PoseTreeNodeId child :
                 tree()->tree.node(c.node) ? tree()->tree.node(c.node)->children : std::vector<PoseTreeNodeId>{})
                infos.insert(child);  // the target an edge names
            figures.push_back(c.node);
            break;
        case PoseTreeChange::Kind::CursorChanged:
        case PoseTreeChange::Kind::BranchesChanged:
            figures.push_back(c.node);
            break;
        }
    }
    if (structural) {
        // Nodes the tree no longer has leave the saved places.
        std::erase_if(m_placed, [this](const auto& p) { return !tree()->tree.node(p.first); });
        std::erase_if(m_collapsed, [this](PoseTreeNodeId id) { return !tree()->tree.node(id); });
        rebuild();
        return;
    }
    for (PoseTreeNodeId id : infos)
        updateInfo(id);
    updateFigures(figures);
}

void PoseTreeGraphView::syncSelectionFromModel()
{
    if (m_syncing)
        return;
    const SelectionModel& selection = m_workbench.document().selection();
    m_syncing = true;
    for (const auto& [id, box] : m_items)
        box->setSelected(selection.tree() == m_tree &&
                         std::binary_search(selection.nodes().begin(), selection.nodes().end(), id));
    m_syncing = false;
}

void PoseTreeGraphView::syncSelectionToModel()
{
    if (m_syncing || m_tree == kNoPoseTree)
        return;
    SelectionModel& selection = m_workbench.document().selection();
    std::vector<PoseTreeNodeId> nodes;
    for (QGraphicsItem* i : m_scene->selectedItems())
        if (auto* box = qgraphicsitem_cast<GraphNodeItem*>(i))
            nodes.push_back(box->nodeId());
    PoseTreeNodeId current = selection.node();
    if (std::find(nodes.begin(), nodes.end(), current) == nodes.end())
        current = nodes.empty() ? kNoPoseTreeNode : nodes.back();
    if (auto* focus = qgraphicsitem_cast<GraphNodeItem*>(m_scene->mouseGrabberItem()))
        if (focus->isSelected())
            current = focus->nodeId();
    m_syncing = true;
    selection.setTree(m_tree);
    selection.setNodes(std::move(nodes), current);
    m_syncing = false;
}

bool PoseTreeGraphView::run(const QJsonObject& operation)
{
    const RunResult result = m_workbench.registry().runOperation(m_workbench.document(), kNoClip, operation);
    if (!result.ok)
        emit m_workbench.operationFailed(result.message);
    return result.ok;
}

void PoseTreeGraphView::addChild(PoseTreeNodeId parent, int dims)
{
    const DocumentTree* entry = tree();
    if (!entry)
        return;
    QJsonObject op = treeOperation("add-node");
    // "node 7" style names stay unique while the user has not named them.
    int number = 1;
    for (PoseTreeNodeId id : entry->tree.nodeIds())
        number = std::max(number, id + 1);
    op[QStringLiteral("name")] = tr("node %1").arg(number);
    if (parent != kNoPoseTreeNode)
        op[QStringLiteral("parent")] = parent;
    op[QStringLiteral("dims")] = dims;
    run(op);
}

void PoseTreeGraphView::deleteNodes(std::vector<PoseTreeNodeId> nodes)
{
    const DocumentTree* entry = tree();
    if (!entry || nodes.empty())
        return;
    // A node inside another deleted subtree goes with it.
    std::erase_if(nodes, [&](PoseTreeNodeId id) {
        for (const PoseTreeNode* up = entry->tree.node(entry->tree.node(id)->parent); up;
             up = entry->tree.node(up->parent))
            if (std::find(nodes.begin(), nodes.end(), up->id) != nodes.end())
                return true;
        return false;
    });
    QUndoStack& stack = m_workbench.document().undoStack();
    if (nodes.size() > 1)
        stack.beginMacro(tr("Delete %n Node(s)", nullptr, static_cast<int>(nodes.size())));
    for (PoseTreeNodeId id : nodes) {
        QJsonObject op = treeOperation("remove-node");
        op[QStringLiteral("node")] = id;
        if (!run(op))
            break;
    }
    if (nodes.size() > 1)
        stack.endMacro();
}

void PoseTreeGraphView::reparent(PoseTreeNodeId node, PoseTreeNodeId parent)
{
    QJsonObject op = treeOperation("reparent-node");
    op[QStringLiteral("node")] = node;
    op[QStringLiteral("parent")] = parent;
    run(op);
}

void PoseTreeGraphView::setCollapsed(PoseTreeNodeId node, bool collapsed)
{
    const DocumentTree* entry = tree();
    if (!entry || !entry->tree.node(node) || collapsed == isCollapsed(node))
        return;
    if (collapsed)
        m_collapsed.insert(node);
    else
        m_collapsed.erase(node);
    rebuild();
}

void PoseTreeGraphView::autoLayout()
{
    m_placed.clear();
    autoLayoutKeepingPlaced();
}

void PoseTreeGraphView::autoLayoutKeepingPlaced()
{
    const DocumentTree* entry = tree();
    if (!entry || m_items.empty())
        return;
    const SpatialPoseTree& t = entry->tree;
    // The layout's input: the visible nodes, numbered densely.
    std::map<PoseTreeNodeId, int> index;
    std::vector<PoseTreeNodeId> ids;
    for (const auto& [id, box] : m_items) {
        index[id] = static_cast<int>(ids.size());
        ids.push_back(id);
    }
    TreeLayoutInput input;
    const size_t n = ids.size();
    input.parent.assign(n, -1);
    input.children.assign(n, {});
    input.width.assign(n, GraphNodeItem::kWidth);
    input.height.assign(n, GraphNodeItem::kHeight);
    input.collapsed.assign(n, 0);
    input.root = index.at(t.root());
    for (size_t i = 0; i < n; ++i) {
        const PoseTreeNode* node = t.node(ids[i]);
        if (node->parent != kNoPoseTreeNode && index.count(node->parent))
            input.parent[i] = index.at(node->parent);
        if (m_collapsed.count(ids[i]))
            input.collapsed[i] = 1;
        for (PoseTreeNodeId child : node->children)
            if (index.count(child))
                input.children[i].push_back(index.at(child));
    }
    const std::vector<TreeLayoutBox> layout = layoutTree(input);
    for (size_t i = 0; i < n; ++i) {
        GraphNodeItem* box = m_items.at(ids[i]);
        const auto placed = m_placed.find(ids[i]);
        box->setPos(placed != m_placed.end() ? placed->second : QPointF(layout[i].x, layout[i].y));
    }
}

void PoseTreeGraphView::frameAll()
{
    const QRectF bounds = m_scene->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    if (bounds.isEmpty())
        return;
    m_scene->setSceneRect(bounds.adjusted(-bounds.width(), -bounds.height(), bounds.width(), bounds.height()));
    fitInView(bounds, Qt::KeepAspectRatio);
    // Never larger than life: a small tree sits at its natural size.
    if (transform().m11() > 1.0)
        setTransform(QTransform());
    centerOn(bounds.center());
}

void PoseTreeGraphView::beginRename(PoseTreeNodeId node)
{
    GraphNodeItem* box = item(node);
    if (!box)
        return;
    if (!m_renameEditor) {
        m_renameEditor = new QLineEdit(viewport());
        m_renameEditor->setObjectName(QStringLiteral("nodeRenameEditor"));
        connect(m_renameEditor, &QLineEdit::editingFinished, this, [this] {
            if (!m_renameEditor->isVisible())
                return;
            m_renameEditor->hide();
            const PoseTreeNode* n = tree() ? tree()->tree.node(m_renaming) : nullptr;
            const QString name = m_renameEditor->text().trimmed();
            if (n && !name.isEmpty() && name.toStdString() != n->name) {
                QJsonObject op = treeOperation("rename-node");
                op[QStringLiteral("node")] = m_renaming;
                op[QStringLiteral("name")] = name;
                run(op);
            }
            m_renaming = kNoPoseTreeNode;
            setFocus();
        });
    }
    m_renaming = node;
    const QRect rect = mapFromScene(box->mapToScene(QRectF(4, 4, GraphNodeItem::kWidth - 8, 22))).boundingRect();
    m_renameEditor->setGeometry(rect);
    m_renameEditor->setText(box->info().name);
    m_renameEditor->selectAll();
    m_renameEditor->show();
    m_renameEditor->setFocus();
}

void PoseTreeGraphView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton) {
        m_userMovedView = true;
        m_panning = true;
        m_panFrom = event->pos();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() == Qt::LeftButton) {
        QGraphicsItem* hit = itemAt(event->pos());
        if (auto* box = qgraphicsitem_cast<GraphNodeItem*>(hit)) {
            if (box->info().children > 0 && box->toggleRect().contains(box->mapFromScene(mapToScene(event->pos())))) {
                setCollapsed(box->nodeId(), !isCollapsed(box->nodeId()));
                return;
            }
        } else if (auto* edge = qgraphicsitem_cast<GraphEdgeItem*>(hit)) {
            m_carried = edge->child()->nodeId();
            m_carryLine = m_scene->addLine(QLineF(edge->child()->topAnchor(), mapToScene(event->pos())),
                                           QPen(palette().color(QPalette::Highlight), 2, Qt::DashLine));
            m_carryLine->setZValue(2.0);
            return;
        }
    }
    m_movedBoxes = false;
    QGraphicsView::mousePressEvent(event);
}

void PoseTreeGraphView::mouseMoveEvent(QMouseEvent* event)
{
    if (m_panning) {
        const QPoint delta = event->pos() - m_panFrom;
        m_panFrom = event->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        return;
    }
    if (m_carryLine) {
        QLineF line = m_carryLine->line();
        line.setP2(mapToScene(event->pos()));
        m_carryLine->setLine(line);
        return;
    }
    if (event->buttons() & Qt::LeftButton && m_scene->mouseGrabberItem())
        m_movedBoxes = true;
    QGraphicsView::mouseMoveEvent(event);
}

void PoseTreeGraphView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_panning && event->button() == Qt::MiddleButton) {
        m_panning = false;
        unsetCursor();
        return;
    }
    if (m_carryLine) {
        const PoseTreeNodeId carried = m_carried;
        delete m_carryLine;
        m_carryLine = nullptr;
        m_carried = kNoPoseTreeNode;
        for (QGraphicsItem* hit : items(event->pos()))
            if (auto* box = qgraphicsitem_cast<GraphNodeItem*>(hit)) {
                if (box->nodeId() != carried)
                    reparent(carried, box->nodeId());
                break;
            }
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
    if (m_movedBoxes)
        for (QGraphicsItem* selected : m_scene->selectedItems())
            if (auto* box = qgraphicsitem_cast<GraphNodeItem*>(selected))
                m_placed[box->nodeId()] = box->pos();
    m_movedBoxes = false;
}

void PoseTreeGraphView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (auto* box = qgraphicsitem_cast<GraphNodeItem*>(itemAt(event->pos()))) {
        beginRename(box->nodeId());
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void PoseTreeGraphView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    // Until the user zooms or pans, the whole tree stays in view (a dock
    // opened behind a tab has no size when the tree arrives).
    if (!m_userMovedView)
        frameAll();
}

void PoseTreeGraphView::wheelEvent(QWheelEvent* event)
{
    m_userMovedView = true;
    const double factor = std::pow(1.0015, event->angleDelta().y());
    const double scale = transform().m11() * factor;
    if (scale < 0.02 || scale > 8.0)
        return;
    this->scale(factor, factor);
}

void PoseTreeGraphView::keyPressEvent(QKeyEvent* event)
{
    const SelectionModel& selection = m_workbench.document().selection();
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        deleteNodes(selection.nodes());
        return;
    case Qt::Key_Insert:
        if (tree())
            addChild(selection.node() != kNoPoseTreeNode ? selection.node() : tree()->tree.root(), 2);
        return;
    case Qt::Key_F2:
        beginRename(selection.node());
        return;
    case Qt::Key_F:
        frameAll();
        return;
    case Qt::Key_L:
        autoLayout();
        return;
    default:
        QGraphicsView::keyPressEvent(event);
    }
}

void PoseTreeGraphView::contextMenuEvent(QContextMenuEvent* event)
{
    const DocumentTree* entry = tree();
    if (!entry)
        return;
    auto* box = qgraphicsitem_cast<GraphNodeItem*>(itemAt(event->pos()));
    if (box && !box->isSelected()) {
        m_scene->clearSelection();
        box->setSelected(true);
    }
    QMenu menu(this);
    const PoseTreeNodeId node = box ? box->nodeId() : kNoPoseTreeNode;
    if (node != kNoPoseTreeNode || entry->tree.root() == kNoPoseTreeNode) {
        menu.addAction(node != kNoPoseTreeNode ? tr("Add 2D Child") : tr("Add 2D Root"), this,
                       [this, node] { addChild(node, 2); });
        menu.addAction(node != kNoPoseTreeNode ? tr("Add 3D Child") : tr("Add 3D Root"), this,
                       [this, node] { addChild(node, 3); });
    }
    if (node != kNoPoseTreeNode) {
        menu.addAction(tr("Rename"), this, [this, node] { beginRename(node); });
        menu.addAction(tr("Split by Similar Poses…"), this, [this, node] {
            bool ok = false;
            const int k = QInputDialog::getInt(this, tr("Split Node"), tr("Child nodes:"), 3, 1, 1000, 1, &ok);
            if (!ok)
                return;
            QJsonObject op = treeOperation("split");
            op[QStringLiteral("node")] = node;
            op[QStringLiteral("k")] = k;
            run(op);
        });
        if (box->info().children > 0)
            menu.addAction(isCollapsed(node) ? tr("Expand") : tr("Collapse"), this,
                           [this, node] { setCollapsed(node, !isCollapsed(node)); });
        menu.addSeparator();
        menu.addAction(tr("Delete with Subtree"), this,
                       [this] { deleteNodes(m_workbench.document().selection().nodes()); });
    }
    menu.addSeparator();
    menu.addAction(tr("Auto Layout"), this, &PoseTreeGraphView::autoLayout);
    menu.addAction(tr("Frame All"), this, &PoseTreeGraphView::frameAll);
    menu.exec(event->globalPos());
}

QCborMap PoseTreeGraphView::saveViewState() const
{
    const_cast<PoseTreeGraphView*>(this)->saveTreeState();
    QCborArray trees;
    for (const auto& [place, state] : m_savedTrees) {
        QCborArray placed, collapsed;
        for (const auto& [id, at] : state.placed)
            placed.append(QCborArray{id, at.x(), at.y()});
        for (PoseTreeNodeId id : state.collapsed)
            collapsed.append(id);
        trees.append(QCborMap{{QStringLiteral("tree"), place},
                              {QStringLiteral("placed"), placed},
                              {QStringLiteral("collapsed"), collapsed}});
    }
    return QCborMap{{QStringLiteral("trees"), trees}, {QStringLiteral("zoom"), transform().m11()}};
}

void PoseTreeGraphView::restoreViewState(const QCborMap& state)
{
    m_savedTrees.clear();
    for (const QCborValue& value : state.value(QStringLiteral("trees")).toArray()) {
        const QCborMap map = value.toMap();
        TreeViewState saved;
        for (const QCborValue& p : map.value(QStringLiteral("placed")).toArray()) {
            const QCborArray a = p.toArray();
            const double x = a.at(1).toDouble(), y = a.at(2).toDouble();
            // Saved state is a file's: only sane places come back.
            if (a.size() == 3 && a.at(0).isInteger() && std::isfinite(x) && std::isfinite(y) && std::abs(x) < 1e7 &&
                std::abs(y) < 1e7)
                saved.placed[static_cast<PoseTreeNodeId>(a.at(0).toInteger())] = QPointF(x, y);
        }
        for (const QCborValue& c : map.value(QStringLiteral("collapsed")).toArray())
            if (c.isInteger())
                saved.collapsed.insert(static_cast<PoseTreeNodeId>(c.toInteger()));
        const qint64 place = map.value(QStringLiteral("tree")).toInteger(-1);
        if (place >= 0 && place < 1'000'000)
            m_savedTrees[static_cast<int>(place)] = std::move(saved);
    }
    m_tree = kNoPoseTree;
    showTree(m_workbench.document().selection().tree());
    const double zoom = state.value(QStringLiteral("zoom")).toDouble();
    if (std::isfinite(zoom) && zoom >= 0.02 && zoom <= 8.0)
        setTransform(QTransform::fromScale(zoom, zoom));
}

}  // namespace kinema
