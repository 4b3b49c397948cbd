// Pose trees in the shell: a three-level tree whose middle level lives in a
// file of its own opens into the document with its clips, shows in the Pose
// Tree dock of every window, saves every file back, a read-only subtree is
// shown locked and refuses edits, and a subtree file someone else changes on
// disk is offered for reload of that subtree alone.

#include "apptestsupport.h"
#include "treetestsupport.h"

#include <document/treecommands.h>
#include <editing/posetreetechnique.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>
#include <views/posetreegraphview.h>

#include "../../modules/views/intern/posetreegraphitems.h"

#include "gltestsupport.h"

#include <QDockWidget>
#include <QFile>
#include <QJsonObject>
#include <QSignalSpy>

using namespace kinema;
using namespace kinema::test;

class TestPoseTreeFiles : public QObject {
    Q_OBJECT

private slots:
    // Mesa's driver must stay mapped for the exit-time leak check (gltestsupport.h).
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void openShowsTheTreeInEveryWindowAndSavesItsFiles()
    {
        QTemporaryDir folder;
        writeThreeLevelTree(folder.path());
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        const QString path = QDir(folder.path()).filePath(QStringLiteral("walk.kptree.json"));
        QVERIFY(app->files().openAny(window, path));
        Document& document = app->document();
        QCOMPARE(document.treeIds().size(), size_t(1));
        QCOMPARE(document.clipIds().size(), size_t(1));  // the tree's clip is a clip of the document
        const PoseTreeId id = document.treeIds().front();
        QCOMPARE(document.tree(id)->tree.nodeIds().size(), size_t(3));
        PoseTreeGraphView* graph = graphOf(window);
        QVERIFY(graph);
        window->findChild<QDockWidget*>(QStringLiteral("poseTreeDock"))->raise();
        settle();
        QVERIFY(graph->item(1));
        QCOMPARE(graph->item(1)->info().file, QStringLiteral("arms.kptree.json"));
        QVERIFY(!graph->item(1)->info().locked);
        saveScreenshot(window, QStringLiteral("pose-tree-dock"));

        // A second window shows the same tree and follows an edit.
        MainWindow* second = app->newWindow();
        QVERIFY(QTest::qWaitForWindowExposed(second));
        PoseTreeGraphView* otherGraph = graphOf(second);
        QVERIFY(otherGraph && otherGraph->item(2));
        QJsonObject rename{{"technique", "posetree"}, {"action", "rename-node"}, {"node", 2}, {"name", "left arm"}};
        QVERIFY(app->registry().runOperation(document, kNoClip, rename).ok);
        QCOMPARE(otherGraph->item(2)->info().name, QStringLiteral("left arm"));
        QCOMPARE(graph->item(2)->info().name, QStringLiteral("left arm"));

        // Save writes the subtree to its own file.
        const QString project = QDir(folder.path()).filePath(QStringLiteral("walk.kinema"));
        QVERIFY(app->files().saveProject(window, project));
        const SpatialPoseTree reread = PoseTreeFile::read(path.toStdString());
        QCOMPARE(reread.node(2)->name, std::string("left arm"));
        QFile arms(QDir(folder.path()).filePath(QStringLiteral("arms.kptree.json")));
        QVERIFY(arms.open(QIODevice::ReadOnly));
        QVERIFY(arms.readAll().contains("left arm"));
    }

    void aReadOnlySubtreeIsLockedAndRefusesEdits()
    {
        QTemporaryDir folder;
        writeThreeLevelTree(folder.path());
        const QString arms = QDir(folder.path()).filePath(QStringLiteral("arms.kptree.json"));
        QVERIFY(QFile::setPermissions(arms, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        QVERIFY(app->files().openAny(window, QDir(folder.path()).filePath(QStringLiteral("walk.kptree.json"))));
        settle();
        PoseTreeGraphView* graph = graphOf(window);
        QVERIFY(graph->item(1)->info().locked && graph->item(2)->info().locked && !graph->item(0)->info().locked);
        Document& document = app->document();
        const int commands = document.undoStack().count();
        QJsonObject rename{{"technique", "posetree"}, {"action", "rename-node"}, {"node", 2}, {"name", "x"}};
        const RunResult refused = app->registry().runOperation(document, kNoClip, rename);
        QVERIFY(!refused.ok);
        QVERIFY2(refused.message.contains("arms.kptree.json"), qPrintable(refused.message));
        QCOMPARE(document.undoStack().count(), commands);
        // The root is the user's own.
        rename["node"] = 0;
        QVERIFY(app->registry().runOperation(document, kNoClip, rename).ok);
        window->findChild<QDockWidget*>(QStringLiteral("poseTreeDock"))->raise();
        settle();
        saveScreenshot(window, QStringLiteral("pose-tree-locked"));
        QFile::setPermissions(arms, QFile::ReadOwner | QFile::WriteOwner);
    }

    void aSubtreeChangedOnDiskIsOfferedForReload()
    {
        QTemporaryDir folder;
        writeThreeLevelTree(folder.path());
        auto app = startApplication(QSize(1280, 800));
        QVERIFY(app);
        MainWindow* window = app->windows().front();
        const QString path = QDir(folder.path()).filePath(QStringLiteral("walk.kptree.json"));
        QVERIFY(app->files().openAny(window, path));
        Document& document = app->document();
        const PoseTreeId id = document.treeIds().front();
        const QString arms = QDir(folder.path()).filePath(QStringLiteral("arms.kptree.json"));
        QVERIFY(app->files().trees().watchedFiles().contains(arms));
        // An unsaved edit of the user's own, outside the subtree.
        QJsonObject rename{{"technique", "posetree"}, {"action", "rename-node"}, {"node", 0}, {"name", "mine"}};
        QVERIFY(app->registry().runOperation(document, kNoClip, rename).ok);

        // Someone else renames their node and adds one, and saves.
        SpatialPoseTree theirs = PoseTreeFile::read(arms.toStdString());
        theirs.renameNode(theirs.root(), "their arms");
        theirs.addNode("right", 2, theirs.root());
        QTest::qWait(1100);  // a new modification time
        PoseTreeFile::write(theirs, arms.toStdString());
        ModalAnswer answer(QStringLiteral("reloadSubtreeMessage"), clickButton(QMessageBox::Yes));
        QSignalSpy offered(&app->files().trees(), &PoseTreeFiles::reloadOffered);
        QVERIFY(offered.wait(5000));
        QTRY_VERIFY(answer.answered());
        const SpatialPoseTree& tree = document.tree(id)->tree;
        QCOMPARE(tree.node(1)->name, std::string("their arms"));
        QCOMPARE(tree.node(1)->children.size(), size_t(2));
        QCOMPARE(tree.node(1)->subtreeFile, std::string("arms.kptree.json"));
        QCOMPARE(tree.node(0)->name, std::string("mine"));  // kept
        QCOMPARE(tree.node(0)->targets.size(), size_t(2));
        // Undo puts the subtree as it was.
        document.undoStack().undo();
        QCOMPARE(document.tree(id)->tree.node(1)->name, std::string("arms"));
        QCOMPARE(document.tree(id)->tree.node(1)->children.size(), size_t(1));
        QCOMPARE(document.tree(id)->tree.node(0)->name, std::string("mine"));
    }
};

QTEST_MAIN(TestPoseTreeFiles)
#include "test_posetreefiles.moc"
