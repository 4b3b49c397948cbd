// The Pose Tree dock's node graph in a real window: a box per node with its
// figure, an edge per child, and every mouse and key edit an undoable
// "posetree" operation (create, delete with the subtree, rename in place,
// re-parent by dragging an edge, collapse), the selection shared with the
// document.

#include <views/posetreegraphview.h>

#include "../../modules/views/intern/posetreegraphitems.h"
#include "viewfixture.h"

#include <document/treecommands.h>
#include <editing/posetreetechnique.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>

#include "gltestsupport.h"

#include <QApplication>
#include <QGraphicsScene>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace kinema;

namespace {

QJsonObject op(const char* json)
{
    QJsonObject o = QJsonDocument::fromJson(QByteArray(json)).object();
    o["technique"] = QStringLiteral("posetree");
    return o;
}

}  // namespace

class TestPoseTreeGraphView : public QObject {
    Q_OBJECT

    std::unique_ptr<test::ViewFixture> m_fixture;
    std::unique_ptr<PoseTreeGraphView> m_view;

    Document& document() { return m_fixture->document; }
    const SpatialPoseTree& tree() { return document().tree(document().treeIds().front())->tree; }
    void run(const char* json)
    {
        const RunResult result = m_fixture->registry.runOperation(document(), kNoClip, op(json));
        QVERIFY2(result.ok, qPrintable(result.message));
    }
    QPoint centreOf(PoseTreeNodeId id)
    {
        GraphNodeItem* box = m_view->item(id);
        return m_view->mapFromScene(box->mapToScene(QPointF(GraphNodeItem::kWidth / 3, GraphNodeItem::kHeight / 2)));
    }

    // A root with two children and a grandchild, targets from the walk.
    void addTree()
    {
        const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
        DocumentTree entry;
        entry.name = QStringLiteral("walk poses");
        entry.tree = SpatialPoseTree(walk.skeleton());
        entry.tree.setFrameTime(walk.frameTime());
        document().undoStack().push(new AddTreeCommand(document(), std::move(entry)));
        run(R"({"action":"add-node","name":"walk","dims":2})");
        const QString clip = QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"));
        const int frames[] = {0, 60, 120, 180};
        const double at[][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        for (int i = 0; i < 4; ++i) {
            QJsonObject o = op(R"({"action":"add-target","node":0})");
            o["at"] = QJsonArray{at[i][0], at[i][1]};
            o["pose"] = QJsonObject{{"clip", clip}, {"frame", frames[i]}};
            QVERIFY(m_fixture->registry.runOperation(document(), kNoClip, o).ok);
        }
        run(R"({"action":"add-node","name":"arms","parent":0})");
        run(R"({"action":"add-node","name":"legs","parent":0})");
        run(R"({"action":"add-node","name":"left arm","parent":1})");
        run(R"({"action":"add-target","node":0,"at":[2,2],"child":1})");
    }

private slots:
    // Mesa's driver must stay mapped for the exit-time leak check (gltestsupport.h).
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void init()
    {
        m_fixture = std::make_unique<test::ViewFixture>();
        m_view = std::make_unique<PoseTreeGraphView>(m_fixture->workbench);
        m_view->resize(900, 600);
        m_view->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    }
    void cleanup()
    {
        m_view.reset();
        m_fixture.reset();
    }

    void emptyAndThenATree()
    {
        QVERIFY(m_view->grab().save(test::artifactPath(QStringLiteral("pose-tree-empty.png"))));
        QCOMPARE(m_view->scene()->items().size(), 0);
        addTree();
        QCOMPARE(m_view->shownTree(), document().treeIds().front());
        for (PoseTreeNodeId id : {0, 1, 2, 3})
            QVERIFY(m_view->item(id));
        QVERIFY(m_view->edgeTo(1) && m_view->edgeTo(2) && m_view->edgeTo(3) && !m_view->edgeTo(0));
        QCOMPARE(m_view->item(0)->info().targets, 5);
        QCOMPARE(m_view->item(0)->info().name, QStringLiteral("walk"));
        QVERIFY(m_view->item(0)->hasFigure());
        // No bone seen end-on: Qt draws a zero-length line under the box's
        // scale as a bar across the figure (the walk's toes project to points).
        for (PoseTreeNodeId id : {0, 1, 2, 3})
            for (const QLineF& segment : m_view->item(id)->figure())
                QVERIFY2(segment.length() >= 1e-3, qPrintable(QStringLiteral("node %1").arg(id)));
        // Children sit below their parent, siblings side by side, no overlap.
        QVERIFY(m_view->item(1)->pos().y() > m_view->item(0)->pos().y());
        QCOMPARE(m_view->item(1)->pos().y(), m_view->item(2)->pos().y());
        QVERIFY(std::abs(m_view->item(1)->pos().x() - m_view->item(2)->pos().x()) >= GraphNodeItem::kWidth);
        m_view->frameAll();
        QApplication::processEvents();
        QVERIFY(m_view->grab().save(test::artifactPath(QStringLiteral("pose-tree-graph.png"))));
    }

    void clickSelectsAndAChangeRedrawsOnlyItsNodes()
    {
        addTree();
        m_view->frameAll();
        QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, centreOf(2));
        QCOMPARE(document().selection().node(), 2);
        QVERIFY(m_view->item(2)->isSelected());
        document().selection().setNode(3);
        QVERIFY(m_view->item(3)->isSelected() && !m_view->item(2)->isSelected());
        // A target of "legs" moves: its figure and its ancestors' are redrawn,
        // no other.
        QJsonObject add = op(R"({"action":"add-target","node":"legs","at":[0,0]})");
        add["pose"] =
            QJsonObject{{"clip", QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"))}, {"frame", 30}};
        QVERIFY(m_fixture->registry.runOperation(document(), kNoClip, add).ok);
        run(R"({"action":"move-target","node":"legs","target":0,"to":[0.5,0.5]})");
        QCOMPARE(m_view->lastFiguresUpdated(), 2);
    }

    void keysAndMenusEditThroughTheUndoStack()
    {
        addTree();
        m_view->frameAll();
        const int commands = document().undoStack().count();
        // Delete: the node with its subtree, one undoable step.
        document().selection().setNode(1);
        m_view->setFocus();
        QTest::keyClick(m_view.get(), Qt::Key_Delete);
        QVERIFY(!tree().node(1) && !tree().node(3));
        QVERIFY(!m_view->item(1) && !m_view->item(3));
        QCOMPARE(document().undoStack().count(), commands + 1);
        QCOMPARE(document().selection().node(), kNoPoseTreeNode);
        document().undoStack().undo();
        QVERIFY(tree().node(1) && tree().node(3) && m_view->item(3));
        QCOMPARE(tree().node(0)->targets.back().child, 1);
        // Insert adds a child of the selected node.
        document().selection().setNode(2);
        QTest::keyClick(m_view.get(), Qt::Key_Insert);
        QCOMPARE(tree().node(2)->children.size(), size_t(1));
        QVERIFY(m_view->item(tree().node(2)->children.front()));
        // Rename in place: double-click, type, Enter.
        QTest::mouseDClick(m_view->viewport(), Qt::LeftButton, {}, centreOf(2));
        QVERIFY(m_view->renameEditor() && m_view->renameEditor()->isVisible());
        m_view->renameEditor()->setText(QStringLiteral("both legs"));
        QTest::keyClick(m_view->renameEditor(), Qt::Key_Return);
        QCOMPARE(tree().node(2)->name, std::string("both legs"));
        QCOMPARE(m_view->item(2)->info().name, QStringLiteral("both legs"));
        // Every step is in the edit script, as ids.
        const QJsonArray script = editScript(document());
        QCOMPARE(script.last().toObject()["action"].toString(), QStringLiteral("rename-node"));
        QCOMPARE(script.last().toObject()["node"].toInt(), 2);
    }

    void draggingAnEdgeReparents()
    {
        addTree();
        m_view->frameAll();
        QApplication::processEvents();
        // Press on the edge from "left arm" (3) to "arms" (1), carry it to "legs" (2).
        GraphEdgeItem* edge = m_view->edgeTo(3);
        const QPointF along =
            edge->child()->topAnchor() * 0.8 + (edge->parentNode()->bottomAnchor() + QPointF(0, 8)) * 0.2;
        const QPoint press = m_view->mapFromScene(along);
        QTest::mousePress(m_view->viewport(), Qt::LeftButton, {}, press);
        QTest::mouseMove(m_view->viewport(), (press + centreOf(2)) / 2);
        QTest::mouseMove(m_view->viewport(), centreOf(2));
        QVERIFY(m_view->grab().save(test::artifactPath(QStringLiteral("pose-tree-dragging.png"))));
        QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, {}, centreOf(2));
        QCOMPARE(tree().node(3)->parent, 2);
        QCOMPARE(m_view->edgeTo(3)->parentNode()->nodeId(), 2);
        document().undoStack().undo();
        QCOMPARE(tree().node(3)->parent, 1);
        QCOMPARE(m_view->edgeTo(3)->parentNode()->nodeId(), 1);
    }

    void collapseHidesTheSubtreeAndPlacesAreKept()
    {
        addTree();
        m_view->setCollapsed(1, true);
        QVERIFY(!m_view->item(3));
        QCOMPARE(m_view->item(1)->info().hiddenDescendants, 1);
        // A box the user moved stays where it was put, through a rebuild and
        // through the saved view state.
        m_view->item(2)->setPos(500, 400);
        QTest::mouseClick(m_view->viewport(), Qt::LeftButton, {}, centreOf(2));
        QTest::mousePress(m_view->viewport(), Qt::LeftButton, {}, centreOf(2));
        QTest::mouseMove(m_view->viewport(), centreOf(2) + QPoint(30, 10));
        QTest::mouseRelease(m_view->viewport(), Qt::LeftButton, {}, centreOf(2) + QPoint(30, 10));
        const QPointF placed = m_view->item(2)->pos();
        QVERIFY(placed != QPointF(500, 400));
        run(R"({"action":"add-node","name":"more","parent":0})");
        QCOMPARE(m_view->item(2)->pos(), placed);
        const QCborMap state = m_view->saveViewState();
        m_view->setCollapsed(1, false);
        m_view->restoreViewState(state);
        QVERIFY(m_view->isCollapsed(1));
        QCOMPARE(m_view->item(2)->pos(), placed);
        m_view->autoLayout();
        QVERIFY(m_view->item(2)->pos() != placed);
    }

    void aThousandNodes()
    {
        const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
        DocumentTree entry;
        entry.name = QStringLiteral("big");
        entry.tree = SpatialPoseTree(walk.skeleton());
        PoseTreeNodeId root = kNoPoseTreeNode;
        entry.tree.addNode("root", 2, kNoPoseTreeNode, &root);
        std::vector<PoseTreeNodeId> ids{root};
        for (int i = 1; i < 1000; ++i) {
            PoseTreeNodeId id = kNoPoseTreeNode;
            entry.tree.addNode("n" + std::to_string(i), 2, ids[static_cast<size_t>((i * 7919) % i)], &id);
            ids.push_back(id);
        }
        document().undoStack().push(new AddTreeCommand(document(), std::move(entry)));
        QCOMPARE(static_cast<int>(m_view->scene()->items().size()), 1999);
        m_view->frameAll();
        QApplication::processEvents();
        QVERIFY(m_view->grab().save(test::artifactPath(QStringLiteral("pose-tree-1000.png"))));
    }
};

QTEST_MAIN(TestPoseTreeGraphView)
#include "test_posetreegraphview.moc"
