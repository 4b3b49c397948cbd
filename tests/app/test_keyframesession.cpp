// Spatial keyframes with mocap, in the window as an animator uses them: a
// clip's key poses laid out in a node (§III.A-B), one marker dragged with
// LAMP moving the others, the node played, its path baked into a clip; the
// baked clip gives the capture's key poses back at their frames, because the
// controller path follows the markers (§IV). Every step is one undo step.

#include "apptestsupport.h"
#include "treetestsupport.h"

#include <document/documentcommand.h>
#include <document/selectionmodel.h>
#include <formats/motionio.h>
#include <views/controlspaceview.h>
#include <views/posetreegraphview.h>

#include "../../modules/views/intern/posetreegraphitems.h"

#include "gltestsupport.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGraphicsView>
#include <QJsonArray>
#include <QJsonObject>
#include <QPushButton>

using namespace kinema;
using namespace kinema::test;

namespace {

// Clicks a node's box in the Pose Tree dock.
void clickNode(PoseTreeGraphView* graph, PoseTreeNodeId node)
{
    GraphNodeItem* box = graph->item(node);
    QVERIFY(box);
    const QPoint at = graph->mapFromScene(box->sceneBoundingRect().center());
    QTest::mouseClick(graph->viewport(), Qt::LeftButton, {}, at);
}

}  // namespace

class TestKeyframeSession : public QObject {
    Q_OBJECT

private slots:
    // Mesa's driver must stay mapped for the exit-time leak check (gltestsupport.h).
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void keyPosesComeBackAfterALampDrag()
    {
        QTemporaryDir folder;
        const QString clipPath = QDir(folder.path()).filePath(QStringLiteral("jump.bvh"));
        QVERIFY(QFile::copy(dataFile("mocap/jump_cmu_01_01.bvh"), clipPath));
        const Motion source = readMotion(clipPath.toStdString());
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        QVERIFY(app->files().openAny(window, clipPath));
        Document& document = app->document();
        const ClipId clip = document.clipIds().front();
        document.selection().setClip(clip);

        // File > New Pose Tree, then the clip's key poses as spatial keyframes.
        QAction* newTree = window->findChild<QAction*>(QStringLiteral("actionNewPoseTree"));
        QVERIFY(newTree && newTree->isEnabled());
        newTree->trigger();
        QCOMPARE(document.treeIds().size(), size_t(1));
        const PoseTreeId treeId = document.treeIds().front();
        const int opened = document.undoStack().index();
        // Pose Tree > Build Spatial Keyframes…: 5% of the frames as keys, the default layout.
        QAction* build = window->findChild<QAction*>(QStringLiteral("actionBuildSpatialKeyframes"));
        QVERIFY(build && build->isEnabled());
        build->trigger();
        QPointer<QDialog> dialog = window->findChild<QDialog*>(QStringLiteral("spatialKeyframesDialog"));
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        dialog->findChild<QDoubleSpinBox*>(QStringLiteral("ratioSpin"))->setValue(5.0);
        dialog->findChild<QDialogButtonBox*>(QStringLiteral("buttonBox"))->button(QDialogButtonBox::Ok)->click();
        QTRY_VERIFY(!dialog || !dialog->isVisible());
        QCOMPARE(document.undoStack().index(), opened + 1);
        QCOMPARE(editScript(document).last().toObject()["action"].toString(), QStringLiteral("keyframe"));
        const SpatialPoseTree& tree = document.tree(treeId)->tree;
        const PoseTreeNodeId node = tree.node(tree.root())->children.back();
        const int keyCount = int(tree.node(node)->targets.size());
        QVERIFY2(keyCount >= 8, qPrintable(QString::number(keyCount)));
        settle();

        // Select the node in the Pose Tree dock: the Control Space dock shows it.
        window->findChild<QDockWidget*>(QStringLiteral("poseTreeDock"))->raise();
        auto* graph = window->findChild<PoseTreeGraphView*>(QStringLiteral("poseTreeView"));
        QVERIFY(graph);
        settle();
        clickNode(graph, node);
        QCOMPARE(document.selection().node(), node);
        window->findChild<QDockWidget*>(QStringLiteral("controlSpaceDock"))->raise();
        auto* space = window->findChild<ControlSpaceView*>(QStringLiteral("controlSpaceView"));
        QVERIFY(space);
        settle();
        QCOMPARE(space->shownNode(), node);
        QCOMPARE(space->markerCount(), keyCount);

        // LAMP on, one marker dragged with the mouse.
        space->action(ControlSpaceView::Action::Lamp)->trigger();
        QVERIFY(space->isLampOn());
        std::vector<Eigen::Vector3d> before;
        for (const PoseTarget& t : tree.node(node)->targets)
            before.push_back(t.at);
        const CursorTrack pathBefore = tree.node(node)->cursor;
        const int dragged = keyCount / 2;
        const QPoint from = space->projectedTarget(dragged).toPoint();
        QVERIFY(space->rect().contains(from));
        const int commands = document.undoStack().count();
        dragWithMouse(space, from, from + QPoint(30, -24), 6);
        QCOMPARE(document.undoStack().count(), commands + 1);
        const QJsonObject lamp = editScript(document).last().toObject();
        QCOMPARE(lamp["action"].toString(), QStringLiteral("relocate"));
        QCOMPARE(lamp["others"].toString(), QStringLiteral("lamp"));
        QCOMPARE(lamp["target"].toInt(), dragged);
        int moved = 0;
        for (int t = 0; t < keyCount; ++t)
            moved += t != dragged && tree.node(node)->targets[size_t(t)].at != before[size_t(t)];
        QVERIFY2(moved > 0, "LAMP moved no other marker");
        QVERIFY(tree.node(node)->cursor.positions() != pathBefore.positions());
        saveScreenshot(window, QStringLiteral("keyframes-lamp-drag"));

        // Play: the clock runs along the path and the figure follows.
        const double startTime = space->time();
        space->action(ControlSpaceView::Action::Play)->trigger();
        QVERIFY(space->isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(space->time() > startTime + 0.2, 5000);
        space->action(ControlSpaceView::Action::Play)->trigger();
        QVERIFY(!space->isPlaying());

        // Motion > Bake to Clip: the path into a clip of the document, selected.
        QAction* bake = space->action(ControlSpaceView::Action::BakeToClip);
        QVERIFY(bake->isEnabled());
        bake->trigger();
        QCOMPARE(document.clipIds().size(), size_t(2));
        const Clip& baked = *document.clip(document.clipIds().back());
        QCOMPARE(document.selection().clip(), document.clipIds().back());
        const CursorTrack& path = tree.node(node)->cursor;
        const int firstFrame = int(std::lround(path.startTime() / tree.frameTime()));
        QCOMPARE(firstFrame, 0);
        QCOMPARE(baked.motion.frameCount(), source.frameCount());
        // The key frames are the capture's key poses.
        for (const PoseTarget& t : tree.node(node)->targets) {
            QVERIFY(t.sourceFrame >= 0);
            const int f = t.sourceFrame - firstFrame;
            double worst = 0.0;
            for (int j = 0; j < source.skeleton().jointCount(); ++j)
                worst =
                    std::max(worst, (baked.motion.rotation(f, j).coeffs() - source.rotation(t.sourceFrame, j).coeffs())
                                        .cwiseAbs()
                                        .maxCoeff());
            QVERIFY2(worst < 1e-9, qPrintable(QStringLiteral("key frame %1: %2").arg(t.sourceFrame).arg(worst)));
            QVERIFY((baked.motion.rootTranslation(f) - source.rootTranslation(t.sourceFrame)).norm() < 1e-9);
        }
        saveScreenshot(window, QStringLiteral("keyframes-baked"));

        // Undo back to the new tree: bake, drag and build, each one step.
        while (document.undoStack().index() > opened)
            document.undoStack().undo();
        QCOMPARE(document.clipIds().size(), size_t(1));
        QCOMPARE(tree.node(tree.root())->children.size(), size_t(0));
    }
};

QTEST_MAIN(TestKeyframeSession)
#include "test_keyframesession.moc"
