#include "mainmenus.h"

#include "application.h"
#include "documentcontroller.h"
#include "mainwindow.h"
#include "plugindialog.h"
#include "recentfiles.h"
#include "treedialogs.h"
#include "viewdocks.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>

#include <algorithm>

namespace kinema {

MainMenus::MainMenus(Application& application, MainWindow& window, ViewDocks& docks)
    : QObject(&window), m_app(application), m_window(window), m_docks(docks)
{
    buildFileMenu();
    buildEditMenu();
    buildTreeMenu();
    buildViewMenu();
    buildWindowMenu();
    buildHelpMenu();
}

QAction* MainMenus::addAction(QMenu* menu, const QString& name, const QString& text, const QKeySequence& shortcut)
{
    QAction* action = menu->addAction(text);
    action->setObjectName(name);
    if (!shortcut.isEmpty())
        action->setShortcut(shortcut);
    return action;
}

void MainMenus::buildFileMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("&File"));
    menu->setObjectName(QStringLiteral("menuFile"));
    DocumentController& files = m_app.files();
    MainWindow* window = &m_window;

    connect(addAction(menu, QStringLiteral("actionNew"), tr("&New"), QKeySequence::New), &QAction::triggered, window,
            [&files, window] { files.newDocument(window); });
    connect(addAction(menu, QStringLiteral("actionOpen"), tr("&Open…"), QKeySequence::Open), &QAction::triggered,
            window, [&files, window] { files.open(window); });
    m_recent = menu->addMenu(tr("Open &Recent"));
    m_recent->setObjectName(QStringLiteral("menuRecent"));
    connect(m_recent, &QMenu::aboutToShow, this, &MainMenus::rebuildRecent);
    // Queued: the change may come from an action of this very menu, which a
    // rebuild deletes.
    connect(&files.recentFiles(), &RecentFiles::changed, this, &MainMenus::rebuildRecent, Qt::QueuedConnection);
    rebuildRecent();
    connect(addAction(menu, QStringLiteral("actionImportClip"), tr("&Import Clip…"), QKeySequence(tr("Ctrl+I"))),
            &QAction::triggered, window, [&files, window] { files.importClip(window); });
    connect(addAction(menu, QStringLiteral("actionImportPoseTree"), tr("Import &Pose Tree…")), &QAction::triggered,
            window, [&files, window] { files.trees().importTreeDialog(window); });
    QAction* newTree = addAction(menu, QStringLiteral("actionNewPoseTree"), tr("New Pose &Tree"));
    connect(newTree, &QAction::triggered, window, [&files, window] { files.trees().newTree(window); });
    // A tree takes its skeleton from the selected clip.
    auto updateNewTree = [newTree, this] { newTree->setEnabled(m_app.document().selection().clip() != kNoClip); };
    connect(&m_app.document().selection(), &SelectionModel::clipChanged, newTree, updateNewTree);
    updateNewTree();
    menu->addSeparator();
    connect(addAction(menu, QStringLiteral("actionSave"), tr("&Save"), QKeySequence::Save), &QAction::triggered, window,
            [&files, window] { files.save(window); });
    connect(addAction(menu, QStringLiteral("actionSaveAs"), tr("Save &As…"), QKeySequence::SaveAs), &QAction::triggered,
            window, [&files, window] { files.saveAs(window); });
    QAction* exportAction =
        addAction(menu, QStringLiteral("actionExport"), tr("&Export Clip…"), QKeySequence(tr("Ctrl+E")));
    connect(exportAction, &QAction::triggered, window, [&files, window] { files.exportClip(window); });
    Document& document = m_app.document();
    auto updateExport = [exportAction, &document] { exportAction->setEnabled(!document.clipIds().empty()); };
    connect(&document, &Document::changed, exportAction, [updateExport](const DocumentChange& change) {
        if (change.kinds & (DocumentChange::ClipAdded | DocumentChange::ClipRemoved | DocumentChange::Reset))
            updateExport();
    });
    updateExport();
    menu->addSeparator();
    connect(addAction(menu, QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit), &QAction::triggered, window,
            [this] { m_app.quit(&m_window); });
}

void MainMenus::buildEditMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("&Edit"));
    menu->setObjectName(QStringLiteral("menuEdit"));
    QUndoStack& stack = m_app.document().undoStack();
    // Own actions rather than createUndoAction(), so the texts with and
    // without a command are whole translatable phrases ("&Undo Rotate
    // RightArm" / "&Undo"), not a prefix glued to the command's name.
    QAction* undo = addAction(menu, QStringLiteral("actionUndo"), tr("&Undo"), QKeySequence::Undo);
    QAction* redo = addAction(menu, QStringLiteral("actionRedo"), tr("&Redo"), QKeySequence::Redo);
    redo->setShortcuts({QKeySequence(QKeySequence::Redo), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    connect(undo, &QAction::triggered, &stack, &QUndoStack::undo);
    connect(redo, &QAction::triggered, &stack, &QUndoStack::redo);
    auto update = [undo, redo, &stack] {
        undo->setEnabled(stack.canUndo());
        redo->setEnabled(stack.canRedo());
        undo->setText(stack.canUndo() ? tr("&Undo %1").arg(stack.undoText()) : tr("&Undo"));
        redo->setText(stack.canRedo() ? tr("&Redo %1").arg(stack.redoText()) : tr("&Redo"));
    };
    connect(&stack, &QUndoStack::indexChanged, undo, update);
    connect(&stack, &QUndoStack::cleanChanged, undo, update);
    connect(&stack, &QUndoStack::undoTextChanged, undo, update);
    connect(&stack, &QUndoStack::redoTextChanged, undo, update);
    update();
    menu->addSeparator();
    MainWindow* window = &m_window;
    DocumentController& files = m_app.files();
    connect(addAction(menu, QStringLiteral("actionSaveEditScript"), tr("Save Edit &Script…")), &QAction::triggered,
            window, [&files, window] { files.saveEditScript(window); });
}

void MainMenus::buildTreeMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("Pose &Tree"));
    menu->setObjectName(QStringLiteral("menuPoseTree"));
    MainWindow* window = &m_window;
    Application& app = m_app;
    QAction* embed = addAction(menu, QStringLiteral("actionEmbedClip"), tr("&Embed Clip in Tree…"));
    connect(embed, &QAction::triggered, window, [&app, window] {
        auto* dialog = new EmbedClipDialog(app, window);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
    });
    QAction* keyframes =
        addAction(menu, QStringLiteral("actionBuildSpatialKeyframes"), tr("Build &Spatial Keyframes…"));
    connect(keyframes, &QAction::triggered, window, [&app, window] {
        auto* dialog = new SpatialKeyframesDialog(app, window);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
    });
    // Both build from a clip's file: without one there is nothing to build from.
    Document& document = m_app.document();
    auto update = [embed, keyframes, &document] {
        const std::vector<ClipId> clips = document.clipIds();
        const bool usable = std::any_of(clips.begin(), clips.end(), [&document](ClipId id) {
            const QString& path = document.clip(id)->sourcePath;
            return !path.isEmpty() && QFile::exists(path);
        });
        for (QAction* action : {embed, keyframes}) {
            action->setEnabled(usable);
            action->setStatusTip(usable ? QString()
                                        : tr("Open or import a clip first: the node is built from its file."));
        }
    };
    connect(&document, &Document::changed, embed, [update](const DocumentChange& change) {
        if (change.kinds & (DocumentChange::ClipAdded | DocumentChange::ClipRemoved | DocumentChange::Reset))
            update();
    });
    update();
}

void MainMenus::buildViewMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("&View"));
    menu->setObjectName(QStringLiteral("menuView"));
    for (QDockWidget* dock : m_docks.docks()) {
        QAction* toggle = dock->toggleViewAction();
        toggle->setObjectName(QStringLiteral("actionShow.") + dock->objectName());
        menu->addAction(toggle);
    }
    menu->addSeparator();
    connect(addAction(menu, QStringLiteral("actionResetLayout"), tr("&Reset Layout")), &QAction::triggered, this,
            [this] { m_docks.arrangeDefault(); });
}

void MainMenus::buildWindowMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("&Window"));
    menu->setObjectName(QStringLiteral("menuWindow"));
    connect(addAction(menu, QStringLiteral("actionNewWindow"), tr("&New Window"), QKeySequence(tr("Ctrl+Shift+N"))),
            &QAction::triggered, this, [this] { m_app.newWindow(); });
    connect(addAction(menu, QStringLiteral("actionCloseWindow"), tr("&Close Window"), QKeySequence::Close),
            &QAction::triggered, &m_window, &QWidget::close);
}

void MainMenus::buildHelpMenu()
{
    QMenu* menu = m_window.menuBar()->addMenu(tr("&Help"));
    menu->setObjectName(QStringLiteral("menuHelp"));
    connect(addAction(menu, QStringLiteral("actionPlugins"), tr("&Plugins…")), &QAction::triggered, this, [this] {
        auto* dialog = new PluginDialog(m_app.registry(), &m_window);
        dialog->open();
    });
    menu->addSeparator();
    connect(addAction(menu, QStringLiteral("actionAbout"), tr("&About Kinema")), &QAction::triggered, this,
            &MainMenus::showAbout);
    connect(addAction(menu, QStringLiteral("actionAboutQt"), tr("About &Qt")), &QAction::triggered, qApp,
            &QApplication::aboutQt);
}

void MainMenus::rebuildRecent()
{
    m_recent->clear();
    const QStringList files = m_app.files().recentFiles().files();
    const QStringList names = RecentFiles::displayNames(files);
    int number = 1;
    for (const QString& path : files) {
        // "&1 walk.kinema": the digit is the mnemonic.
        // A '&' in a file name is no mnemonic.
        const QString name = QString(names.at(number - 1)).replace(QLatin1Char('&'), QLatin1String("&&"));
        QAction* action = m_recent->addAction(tr("&%1 %2").arg(number++).arg(name));
        action->setToolTip(QDir::toNativeSeparators(path));
        action->setStatusTip(QDir::toNativeSeparators(path));
        action->setData(path);
        MainWindow* window = &m_window;
        DocumentController& controller = m_app.files();
        connect(action, &QAction::triggered, window,
                [&controller, window, path] { controller.openRecent(window, path); });
    }
    if (files.isEmpty()) {
        QAction* none = m_recent->addAction(tr("No Recent Files"));
        none->setEnabled(false);
    } else {
        m_recent->addSeparator();
        QAction* clear = m_recent->addAction(tr("&Clear List"));
        clear->setObjectName(QStringLiteral("actionClearRecent"));
        connect(clear, &QAction::triggered, &m_app.files().recentFiles(), &RecentFiles::clear);
    }
}

void MainMenus::showAbout()
{
    QMessageBox::about(&m_window, tr("About Kinema"),
                       tr("<h3>Kinema %1</h3>"
                          "<p>A suite for editing motion capture: key poses on a 3D timeline, edits that propagate "
                          "to similar poses, and curves for every joint.</p>"
                          "<p>Built with Qt %2 and OpenSceneGraph.</p>")
                           .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

}  // namespace kinema
