// MainWindow: docks, several windows on one document, layouts that come back.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <mainmenus.h>
#include <viewdocks.h>

#include <formats/bvhreader.h>
#include <views/curveeditorview.h>
#include <views/poseeditorview.h>
#include <views/timelineview.h>

#include <testpaths.h>

#include <QDockWidget>
#include <QListWidget>
#include <QMenuBar>
#include <QSettings>
#include <QUndoView>

using namespace kinema;
using namespace kinema::test;

namespace {

const QStringList kViewDocks = {QStringLiteral("timelineDock"), QStringLiteral("poseEditorDock"),
                                QStringLiteral("curveEditorDock"), QStringLiteral("undoHistoryDock"),
                                QStringLiteral("clipListDock")};

QAction* action(QWidget* window, const char* name)
{
    auto* found = window->findChild<QAction*>(QLatin1String(name));
    if (!found)
        qWarning("no action %s", name);
    return found;
}

}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void init();
    void startsOnTheSample();
    void viewMenuShowsAndHidesDocks();
    void newWindowSharesTheDocument();
    void closingOneWindowKeepsTheSession();
    void layoutsComeBackFromSettings();
    void layoutsComeBackFromTheProject();
};

void TestMainWindow::initTestCase()
{
    setApplicationIdentity();
}

void TestMainWindow::init()
{
    QSettings().clear();
}

void TestMainWindow::startsOnTheSample()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    QCOMPARE(app.windows().size(), size_t(1));
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));

    // The bundled walk, as the BVH reader reads it, unmodified and untitled.
    const Motion sample = BvhReader::readFile(app.samplePath().toStdString());
    QCOMPARE(app.document().clipIds().size(), size_t(1));
    const Clip* clip = app.document().clip(app.document().firstClip());
    QVERIFY(clip);
    QCOMPARE(clip->motion.frameCount(), sample.frameCount());
    QCOMPARE(clip->name, QStringLiteral("walk"));
    QVERIFY(!clip->keyPoses.frames.empty());
    QVERIFY(!app.document().isModified());
    QCOMPARE(app.document().selection().clip(), app.document().firstClip());

    for (const QString& name : kViewDocks) {
        auto* dock = window->findChild<QDockWidget*>(name);
        QVERIFY2(dock, qPrintable(name));
        QVERIFY2(dock->isVisible(), qPrintable(name));
        QVERIFY(dock->features().testFlag(QDockWidget::DockWidgetFloatable));
        QVERIFY(dock->features().testFlag(QDockWidget::DockWidgetMovable));
        QVERIFY(dock->widget());
        QVERIFY(!dock->widget()->objectName().isEmpty());
    }
    // The views, each in its dock.
    auto* timeline = window->findChild<TimelineView*>();
    QVERIFY(timeline);
    QCOMPARE(timeline->parentWidget(), window->findChild<QDockWidget*>(QStringLiteral("timelineDock")));
    auto* poseEditor = window->findChild<PoseEditorView*>();
    QVERIFY(poseEditor);
    QCOMPARE(poseEditor->parentWidget(), window->findChild<QDockWidget*>(QStringLiteral("poseEditorDock")));
    auto* curveEditor = window->findChild<CurveEditorView*>();
    QVERIFY(curveEditor);
    QCOMPARE(curveEditor->parentWidget(), window->findChild<QDockWidget*>(QStringLiteral("curveEditorDock")));
    auto* undo = window->findChild<QUndoView*>(QStringLiteral("undoView"));
    QVERIFY(undo);
    QCOMPARE(undo->stack(), &app.document().undoStack());
    auto* clips = window->findChild<QListWidget*>(QStringLiteral("clipList"));
    QVERIFY(clips);
    QCOMPARE(clips->count(), 1);
    QCOMPARE(clips->currentRow(), 0);

    // The technique's panel has a dock of its own.
    QVERIFY(!app.panels().empty());
    QCOMPARE(app.panels().front().id, QStringLiteral("pose-propagation"));
    auto* panelDock = window->findChild<QDockWidget*>(QStringLiteral("panelDock.pose-propagation"));
    QVERIFY(panelDock);
    QVERIFY(panelDock->widget());

    for (const char* name : {"actionNew", "actionOpen", "actionImportClip", "actionSave", "actionSaveAs",
                             "actionExport", "actionQuit", "actionUndo", "actionRedo", "actionSaveEditScript",
                             "actionNewWindow", "actionCloseWindow", "actionPlugins", "actionAbout"})
        QVERIFY2(action(window, name), name);
    QVERIFY(!action(window, "actionUndo")->isEnabled());
    QVERIFY(window->windowTitle().startsWith(QStringLiteral("Untitled")));

    settle(800);
    const QString shot = saveScreenshot(window, QStringLiteral("mainwindow_sample"));
    QVERIFY(QFileInfo::exists(shot));
    app.quit(window);
}

void TestMainWindow::viewMenuShowsAndHidesDocks()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    auto* dock = window->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"));
    QAction* toggle = action(window, "actionShow.curveEditorDock");
    QVERIFY(toggle);
    QVERIFY(toggle->isChecked());
    toggle->trigger();
    QVERIFY(!dock->isVisible());
    QVERIFY(!toggle->isChecked());
    toggle->trigger();
    QVERIFY(dock->isVisible());

    dock->setFloating(true);
    action(window, "actionResetLayout")->trigger();
    QVERIFY(!dock->isFloating());
    QVERIFY(dock->isVisible());
    app.quit(window);
}

void TestMainWindow::newWindowSharesTheDocument()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* first = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(first));

    action(first, "actionNewWindow")->trigger();
    QCOMPARE(app.windows().size(), size_t(2));
    MainWindow* second = app.windows().back();
    QVERIFY(second != first);
    QVERIFY(QTest::qWaitForWindowExposed(second));
    QVERIFY(second->windowTitle().contains(QLatin1String("2")));
    for (const QString& name : kViewDocks)
        QVERIFY2(second->findChild<QDockWidget*>(name), qPrintable(name));

    // An edit made in one window shows in the other: import a clip through
    // the first window's controller, undo it from the second's menu.
    auto* clipsInSecond = second->findChild<QListWidget*>(QStringLiteral("clipList"));
    auto* undoInSecond = second->findChild<QUndoView*>(QStringLiteral("undoView"));
    QCOMPARE(clipsInSecond->count(), 1);
    QVERIFY(app.files().importFile(first, dataFile("mocap/jump_cmu_01_01.bvh")));
    QCOMPARE(clipsInSecond->count(), 2);
    QCOMPARE(clipsInSecond->currentItem()->text(), QStringLiteral("jump_cmu_01_01"));
    QCOMPARE(undoInSecond->model()->rowCount(), 2);  // "<Opened>" and the import
    QVERIFY(app.document().isModified());
    QVERIFY(second->isWindowModified());
    QVERIFY(first->isWindowModified());

    QAction* undoSecond = action(second, "actionUndo");
    QVERIFY(undoSecond->isEnabled());
    QVERIFY(undoSecond->text().size() > QStringLiteral("&Undo").size());  // names the command
    undoSecond->trigger();
    auto* clipsInFirst = first->findChild<QListWidget*>(QStringLiteral("clipList"));
    QCOMPARE(clipsInFirst->count(), 1);
    QVERIFY(!app.document().isModified());
    action(first, "actionRedo")->trigger();
    QCOMPARE(clipsInSecond->count(), 2);

    // Each window has its own layout.
    second->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->hide();
    QVERIFY(first->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->isVisible());

    settle(500);
    saveScreenshot(second, QStringLiteral("mainwindow_second_window"));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app.quit(first));
    QVERIFY(discard.answered());
}

void TestMainWindow::closingOneWindowKeepsTheSession()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* first = app.windows().front();
    MainWindow* second = app.newWindow();
    QVERIFY(QTest::qWaitForWindowExposed(second));
    QPointer<MainWindow> watched(second);
    action(second, "actionCloseWindow")->trigger();
    settle();
    QVERIFY(watched.isNull());
    QCOMPARE(app.windows().size(), size_t(1));
    QCOMPARE(app.windows().front(), first);
    QCOMPARE(app.document().clipIds().size(), size_t(1));
    QVERIFY(!first->windowTitle().contains(QLatin1String("(")));

    // Closing the last window ends the session, asking first when modified.
    QVERIFY(app.files().importFile(first, dataFile("mocap/jump_cmu_01_01.bvh")));
    {
        ModalAnswer cancel(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Cancel));
        QVERIFY(!first->close());
        QVERIFY(cancel.answered());
        QVERIFY(cancel.text().contains(QLatin1String("Untitled")));
    }
    QCOMPARE(app.windows().size(), size_t(1));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(first->close());
    QVERIFY(discard.answered());
    QVERIFY(app.windows().empty());
}

void TestMainWindow::layoutsComeBackFromSettings()
{
    {
        Application app;
        app.loadPlugins();
        QVERIFY(app.start());
        MainWindow* first = app.windows().front();
        MainWindow* second = app.newWindow();
        QVERIFY(QTest::qWaitForWindowExposed(second));
        first->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"))->hide();
        second->findChild<QDockWidget*>(QStringLiteral("undoHistoryDock"))->setFloating(true);
        second->resize(1100, 700);
        settle();
        QVERIFY(app.quit(first));
    }
    settle();
    QCOMPARE(QSettings().value(QStringLiteral("windows/count")).toInt(), 2);

    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    QCOMPARE(app.windows().size(), size_t(2));
    MainWindow* first = app.windows()[0];
    MainWindow* second = app.windows()[1];
    QVERIFY(QTest::qWaitForWindowExposed(second));
    settle();
    QVERIFY(!first->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"))->isVisible());
    QVERIFY(first->findChild<QDockWidget*>(QStringLiteral("timelineDock"))->isVisible());
    QVERIFY(second->findChild<QDockWidget*>(QStringLiteral("curveEditorDock"))->isVisible());
    QVERIFY(second->findChild<QDockWidget*>(QStringLiteral("undoHistoryDock"))->isFloating());
    QVERIFY(!first->findChild<QDockWidget*>(QStringLiteral("undoHistoryDock"))->isFloating());
    QCOMPARE(second->size(), QSize(1100, 700));
    app.quit(first);
}

void TestMainWindow::layoutsComeBackFromTheProject()
{
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("layout.kinema"));
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* first = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(first));
    app.newWindow();
    first->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->hide();
    QVERIFY(app.files().saveProject(first, path));

    // Back to the default arrangement and one window, then reopen.
    action(first, "actionResetLayout")->trigger();
    QVERIFY(first->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->isVisible());
    app.windows().back()->close();
    settle();
    QCOMPARE(app.windows().size(), size_t(1));
    QVERIFY(app.files().openFile(first, path));
    QCOMPARE(app.windows().size(), size_t(2));  // the project had two windows
    QVERIFY(!first->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->isVisible());
    QVERIFY(app.windows().back()->findChild<QDockWidget*>(QStringLiteral("poseEditorDock"))->isVisible());
    QCOMPARE(app.document().fileName(), QFileInfo(path).absoluteFilePath());
    QVERIFY(first->windowTitle().startsWith(QStringLiteral("layout.kinema")));
    app.quit(first);
}

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
