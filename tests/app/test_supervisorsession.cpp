// A supervisor's session on a pose tree, with the mouse, in the window: a
// three-level tree whose middle level lives in a file of its own is opened;
// a node is picked in the Pose Tree dock, a target dragged in the Control
// Space dock, a target added from the timeline's current frame, a node split
// in three (Spatial pose trees, §3.2), a cursor path recorded and one of its
// keys re-timed in the curve editor (Spatial keyframes with mocap, §III.C),
// the path baked into a clip. Undo takes the document back to the opened
// state bit for bit, redo forward again; the project saves and reopens to
// the same trees and clips; a second window shows the same tree throughout.

#include "apptestsupport.h"
#include "treetestsupport.h"

#include <document/documentcommand.h>
#include <document/selectionmodel.h>
#include <views/controlspaceview.h>
#include <views/curveeditorview.h>

#include "../../modules/views/intern/posetreegraphitems.h"

#include "controlspacetestsupport.h"
#include "gltestsupport.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <QInputDialog>
#include <QJsonArray>
#include <QJsonObject>
#include <QMenu>
#include <QProcess>
#include <QSpinBox>
#include <QToolBar>

using namespace kinema;
using namespace kinema::test;

namespace {

// Every tree of the document as its files would be written (each subtree
// file's text too), and every clip: what "bit for bit" compares.
struct DocumentState {
    std::vector<std::string> treeTexts;
    std::vector<Clip> clips;
};

DocumentState stateOf(const Document& document, const QString& folder)
{
    DocumentState state;
    for (PoseTreeId id : document.treeIds()) {
        const DocumentTree& entry = *document.tree(id);
        PoseTreeFile::WriteOptions options;
        options.clipBase = folder.toStdString();
        const PoseTreeFile::Staged staged = PoseTreeFile::stage(
            entry.tree, QDir(folder).filePath(QStringLiteral("state.kptree.json")).toStdString(), options);
        for (const auto& [name, text] : staged.files)
            state.treeTexts.push_back(name.substr(name.find_last_of('/') + 1) + "\n" + text);
    }
    for (ClipId id : document.clipIds())
        state.clips.push_back(*document.clip(id));
    return state;
}

bool sameState(const DocumentState& a, const DocumentState& b, QString* why)
{
    if (a.treeTexts != b.treeTexts) {
        *why = QStringLiteral("tree files differ");
        return false;
    }
    if (a.clips.size() != b.clips.size()) {
        *why = QStringLiteral("%1 clips, not %2").arg(a.clips.size()).arg(b.clips.size());
        return false;
    }
    for (size_t c = 0; c < a.clips.size(); ++c)
        if (!sameClip(a.clips[c], b.clips[c], why))
            return false;
    return true;
}

QPoint boxCentre(PoseTreeGraphView* graph, PoseTreeNodeId node)
{
    GraphNodeItem* box = graph->item(node);
    return box ? graph->mapFromScene(box->sceneBoundingRect().center()) : QPoint();
}

// Calls `act` with the first widget `find` returns, polling every 20 ms
// (menus and dialogs run their own event loops, so the test cannot wait).
void whenShown(std::function<QWidget*()> find, std::function<void(QWidget*)> act)
{
    auto* poll = new QTimer(qApp);
    poll->setInterval(20);
    QObject::connect(poll, &QTimer::timeout, poll, [poll, find, act] {
        if (QWidget* widget = find()) {
            poll->stop();
            poll->deleteLater();
            act(widget);
        }
    });
    poll->start();
}

// Answers the next popup menu by choosing the entry `text`, then the dialog
// it opens with `answer` (when given).
void chooseFromNextMenu(const QString& text, std::function<void(QWidget*)> answer = {})
{
    whenShown([] { return QApplication::activePopupWidget(); },
              [text, answer](QWidget* popup) {
                  auto* menu = qobject_cast<QMenu*>(popup);
                  for (QAction* action : menu ? menu->actions() : QList<QAction*>())
                      if (action->text() == text) {
                          if (answer)
                              whenShown([] { return QApplication::activeModalWidget(); }, answer);
                          menu->setActiveAction(action);
                          QTest::keyClick(menu, Qt::Key_Return);
                          return;
                      }
                  popup->close();
              });
}

}  // namespace

class TestSupervisorSession : public QObject {
    Q_OBJECT

private slots:
    // Mesa's driver must stay mapped for the exit-time leak check (gltestsupport.h).
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }

    void aSessionUndoesToTheOpenedTreeAndReopensAsSaved()
    {
        QTemporaryDir folder;
        writeThreeLevelTree(folder.path());
        QTemporaryDir stateFolder;
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        QVERIFY(app->files().openAny(window, QDir(folder.path()).filePath(QStringLiteral("walk.kptree.json"))));
        Document& document = app->document();
        const PoseTreeId treeId = document.treeIds().front();
        const SpatialPoseTree& tree = document.tree(treeId)->tree;
        const ClipId walk = document.clipIds().front();
        const DocumentState opened = stateOf(document, stateFolder.path());
        const int openedIndex = document.undoStack().index();
        MainWindow* second = app->newWindow();
        QVERIFY(QTest::qWaitForWindowExposed(second));
        window->activateWindow();

        auto* graph = graphOf(window);
        auto* space = window->findChild<ControlSpaceView*>(QStringLiteral("controlSpaceView"));
        auto* otherGraph = graphOf(second);
        auto* otherSpace = second->findChild<ControlSpaceView*>(QStringLiteral("controlSpaceView"));
        QVERIFY(graph && space && otherGraph && otherSpace);
        auto raise = [](MainWindow* w, const char* dock) {
            w->findChild<QDockWidget*>(QString::fromLatin1(dock))->raise();
            settle();
        };
        raise(window, "poseTreeDock");

        // 1. Pick "arms" (the subtree file's node) in the Pose Tree dock.
        const PoseTreeNodeId arms = 1;
        QTest::mouseClick(graph->viewport(), Qt::LeftButton, {}, boxCentre(graph, arms));
        QCOMPARE(document.selection().node(), arms);
        raise(window, "controlSpaceDock");
        QCOMPARE(space->shownNode(), arms);
        QCOMPARE(space->markerCount(), 2);
        raise(second, "controlSpaceDock");
        QCOMPARE(otherSpace->shownNode(), arms);  // one selection, every window

        // 2. Drag its target 1 with the mouse: one move-target.
        int steps = document.undoStack().count();
        const Eigen::Vector3d wasAt = tree.node(arms)->targets[1].at;
        const QPoint marker = space->projectedTarget(1).toPoint();
        dragWithMouse(space, marker, marker + QPoint(40, 25), 6);
        QCOMPARE(document.undoStack().count(), steps + 1);
        QCOMPARE(editScript(document).last().toObject()["action"].toString(), QStringLiteral("move-target"));
        QVERIFY(tree.node(arms)->targets[1].at != wasAt);
        settle();
        QVERIFY(std::hypot(otherSpace->projectedMarker(1).x() - otherSpace->projectedTarget(1).x(),
                           otherSpace->projectedMarker(1).y() - otherSpace->projectedTarget(1).y()) < 0.01);

        // 3. The timeline's current frame, typed in its frame field, becomes
        // a target at a place the cursor was dragged to.
        auto* frameField = window->findChild<QWidget*>(QStringLiteral("timelineView"))->findChild<QSpinBox*>();
        QVERIFY(frameField);
        frameField->selectAll();
        QTest::keyClicks(frameField, QStringLiteral("150"));
        QTest::keyClick(frameField, Qt::Key_Return);
        QCOMPARE(document.selection().currentFrame(), 150);
        const QPoint free = freePoint(*space, *tree.node(arms), 40.0);
        dragWithMouse(space, free, free + QPoint(4, 3), 2);
        steps = document.undoStack().count();
        space->action(ControlSpaceView::Action::AddTarget)->trigger();
        QCOMPARE(document.undoStack().count(), steps + 1);
        QCOMPARE(tree.node(arms)->targets.size(), size_t(3));
        QCOMPARE(tree.node(arms)->targets[2].sourceFrame, 150);
        settle();
        QCOMPARE(otherSpace->markerCount(), 3);

        // 4. Split "arms" in three from its box's context menu.
        raise(window, "poseTreeDock");
        steps = document.undoStack().count();
        chooseFromNextMenu(QStringLiteral("Split by Similar Poses…"), [](QWidget* modal) {
            auto* dialog = qobject_cast<QInputDialog*>(modal);
            QVERIFY(dialog);
            dialog->setIntValue(3);
            dialog->accept();
        });
        const QPoint box = boxCentre(graph, arms);
        QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, box, graph->viewport()->mapToGlobal(box));
        QApplication::sendEvent(graph->viewport(), &menuEvent);
        QTRY_COMPARE(document.undoStack().count(), steps + 1);
        QCOMPARE(tree.node(arms)->children.size(), size_t(4));  // "left" and the three clusters
        settle();
        QVERIFY(otherGraph->item(tree.node(arms)->children.back()));

        // 5. Record a cursor path on the root by dragging with Record on.
        const PoseTreeNodeId root = tree.root();
        QTest::mouseClick(graph->viewport(), Qt::LeftButton, {}, boxCentre(graph, root));
        QCOMPARE(document.selection().node(), root);
        raise(window, "controlSpaceDock");
        space->action(ControlSpaceView::Action::Record)->trigger();
        QVERIFY(space->isRecording());
        const QPoint start = freePoint(*space, *tree.node(root), 30.0);
        const QPoint corners[] = {start, start + QPoint(70, 0), start + QPoint(70, 60), start + QPoint(0, 60),
                                  start + QPoint(35, 100)};
        steps = document.undoStack().count();
        QTest::mousePress(space, Qt::LeftButton, {}, corners[0]);
        for (size_t c = 1; c < std::size(corners); ++c)
            for (int s = 1; s <= 5; ++s) {
                QTest::mouseMove(
                    space,
                    (QPointF(corners[c - 1]) + (QPointF(corners[c]) - QPointF(corners[c - 1])) * (s / 5.0)).toPoint());
                QTest::qWait(30);
            }
        QTest::mouseRelease(space, Qt::LeftButton, {}, corners[std::size(corners) - 1]);
        QCOMPARE(document.undoStack().count(), steps + 1);
        QCOMPARE(editScript(document).last().toObject()["action"].toString(), QStringLiteral("cursor-path"));
        const int keys = tree.node(root)->cursor.keyCount();
        QVERIFY2(keys >= 5, qPrintable(QString::number(keys)));
        if (space->isRecording())
            space->action(ControlSpaceView::Action::Record)->trigger();
        window->raise();
        settle();
        saveScreenshot(window, QStringLiteral("supervisor-recorded"));

        // -- the rest of the session: re-time, bake, undo, redo, save, reopen --
        DocumentState saved;
        finishSession(*app, window, second, treeId, root, walk, opened, openedIndex, folder.path(), stateFolder.path(),
                      &saved);
        if (QTest::currentTestFailed())
            return;

        // A new session opens the project to the same trees and clips.
        app.reset();
        app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        const QString project = QDir(folder.path()).filePath(QStringLiteral("session.kinema"));
        QVERIFY(app->files().openAny(app->windows().front(), project));
        QString why;
        QVERIFY2(sameState(stateOf(app->document(), stateFolder.path()), saved, &why), qPrintable(why));
        // And the tree files on disk are the saved ones.
        QCOMPARE(PoseTreeFile::read(QDir(folder.path()).filePath(QStringLiteral("walk.kptree.json")).toStdString())
                     .node(1)
                     ->children.size(),
                 size_t(4));
    }

private:
    void finishSession(Application& app, MainWindow* window, MainWindow* second, PoseTreeId treeId, PoseTreeNodeId root,
                       ClipId walk, const DocumentState& opened, int openedIndex, const QString& folder,
                       const QString& stateFolder, DocumentState* saved);
};

void TestSupervisorSession::finishSession(Application& app, MainWindow* window, MainWindow* second, PoseTreeId treeId,
                                          PoseTreeNodeId root, ClipId walk, const DocumentState& opened,
                                          int openedIndex, const QString& folder, const QString& stateFolder,
                                          DocumentState* saved)
{
    Document& document = app.document();
    const SpatialPoseTree& tree = document.tree(treeId)->tree;

    // 6. Re-time one key of the recorded path in the curve editor, where the
    // root's cursor timing is a channel: the key keeps its place on the path.
    window->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"))->raise();
    settle();
    auto* curve = window->findChild<CurveEditorView*>(QStringLiteral("curveEditorView"));
    QVERIFY(curve && curve->showsCursorTiming());
    QCOMPARE(curve->timingNode(), root);
    const CursorTrack recorded = tree.node(root)->cursor;
    QCOMPARE(curve->timingKeyCount(), recorded.keyCount());
    int key = 1;
    for (int k = 1; k + 1 < recorded.keyCount(); ++k)
        if (curve->timingKeyPoint(k + 1).x() - curve->timingKeyPoint(k).x() >
            curve->timingKeyPoint(key + 1).x() - curve->timingKeyPoint(key).x())
            key = k;
    const QPoint handle = curve->timingKeyPoint(key).toPoint();
    const int gap = int(curve->timingKeyPoint(key + 1).x() - handle.x());
    QVERIFY2(gap >= 8, qPrintable(QStringLiteral("%1 px between keys").arg(gap)));
    int steps = document.undoStack().count();
    dragWithMouse(curve, handle, handle + QPoint(gap / 2, 0), 5);
    QCOMPARE(document.undoStack().count(), steps + 1);
    QCOMPARE(editScript(document).last().toObject()["action"].toString(), QStringLiteral("cursor-timing"));
    const CursorTrack& retimed = tree.node(root)->cursor;
    QVERIFY(retimed.times() == recorded.times() && retimed.positions() == recorded.positions());
    const double keyTime = recorded.times()[size_t(key)];
    QVERIFY(retimed.playTime(keyTime) > recorded.playTime(keyTime) + tree.frameTime());
    for (int k = 0; k < recorded.keyCount(); ++k)
        if (k != key)
            QVERIFY(std::abs(retimed.playTime(recorded.times()[size_t(k)]) -
                             recorded.playTime(recorded.times()[size_t(k)])) < 1e-9);
    window->raise();
    settle();
    saveScreenshot(window, QStringLiteral("supervisor-retimed"));
    second->raise();
    settle();
    saveScreenshot(second, QStringLiteral("supervisor-second-window"));

    // 7. Bake the re-timed path into a clip of the document (Control Space >
    // Motion > Bake to Clip, the main path chosen): the new clip is selected.
    window->findChild<QDockWidget*>(QStringLiteral("controlSpaceDock"))->raise();
    settle();
    auto* space = window->findChild<ControlSpaceView*>(QStringLiteral("controlSpaceView"));
    QCOMPARE(space->findChild<QComboBox*>(QStringLiteral("playedPathChooser"))->currentIndex(), 0);
    QAction* bake = space->action(ControlSpaceView::Action::BakeToClip);
    QVERIFY(bake->isEnabled());
    steps = document.undoStack().count();
    bake->trigger();
    QCOMPARE(document.undoStack().count(), steps + 1);
    QCOMPARE(document.clipIds().size(), size_t(2));
    const Motion played = tree.play(root);
    const Clip& baked = *document.clip(document.clipIds().back());
    QCOMPARE(document.selection().clip(), document.clipIds().back());
    QCOMPARE(baked.motion.frameCount(), played.frameCount());
    QVERIFY(baked.motion.rotations() == played.rotations());
    const double end = retimed.endTime();
    QCOMPARE(baked.motion.frameCount(), int(std::floor(end / tree.frameTime() + 1e-9)) + 1);

    // 8. Edit > Save Edit Script, replayed headless: the same tree files.
    const QString script = QDir(folder).filePath(QStringLiteral("session.json"));
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(script));
        window->findChild<QAction*>(QStringLiteral("actionSaveEditScript"))->trigger();
        QVERIFY(answer.answered());
    }
    const QString replayFolder = QDir(folder).filePath(QStringLiteral("replay"));
    QVERIFY(QDir().mkpath(replayFolder));
    QProcess cli;
    cli.setProgram(cliExecutable());
    cli.setArguments({QStringLiteral("posetree"), QStringLiteral("apply"),
                      QDir(folder).filePath(QStringLiteral("walk.kptree.json")), QStringLiteral("--script"), script,
                      QStringLiteral("-o"), QDir(replayFolder).filePath(QStringLiteral("walk.kptree.json")),
                      QStringLiteral("--baked"), replayFolder});
    cli.start();
    QVERIFY(cli.waitForFinished(120000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    PoseTreeFile::WriteOptions options;
    options.clipBase = folder.toStdString();
    const PoseTreeFile::Staged staged = PoseTreeFile::stage(
        tree, QDir(replayFolder).filePath(QStringLiteral("walk.kptree.json")).toStdString(), options);
    QCOMPARE(staged.files.size(), size_t(2));  // the root's file and the subtree's
    for (const auto& [path, text] : staged.files) {
        QFile written(QString::fromStdString(path));
        QVERIFY2(written.open(QIODevice::ReadOnly), path.c_str());
        QVERIFY2(written.readAll() == QByteArray::fromStdString(text), path.c_str());
    }

    // 9. Undo everything: the opened state, bit for bit; redo it all.
    const DocumentState edited = stateOf(document, stateFolder);
    while (document.undoStack().index() > openedIndex)
        document.undoStack().undo();
    QString why;
    QVERIFY2(sameState(stateOf(document, stateFolder), opened, &why), qPrintable(why));
    QCOMPARE(document.clipIds(), std::vector<ClipId>{walk});
    settle();
    QCOMPARE(graphOf(second)->item(root)->info().targets, 2);
    while (document.undoStack().canRedo())
        document.undoStack().redo();
    QVERIFY2(sameState(stateOf(document, stateFolder), edited, &why), qPrintable(why));

    // 10. Save, reopen in a new session, compare.
    const QString project = QDir(folder).filePath(QStringLiteral("session.kinema"));
    QVERIFY(app.files().saveProject(window, project));
    *saved = stateOf(document, stateFolder);
    QVERIFY2(sameState(*saved, edited, &why), qPrintable(why));
}

QTEST_MAIN(TestSupervisorSession)
#include "test_supervisorsession.moc"
