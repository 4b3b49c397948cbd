#include "treefiles.h"

#include "application.h"
#include "mainwindow.h"
#include "progresstask.h"

#include <document/documentcommand.h>
#include <document/treecommands.h>
#include <formats/formaterror.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

namespace kinema {

PoseTreeFiles::PoseTreeFiles(Application& application) : QObject(nullptr), m_app(application)
{
    connect(&m_watcher, &QFileSystemWatcher::fileChanged, this, &PoseTreeFiles::fileChanged);
    connect(&m_app.document(), &Document::changed, this, [this](const DocumentChange& change) {
        if (change.kinds & (DocumentChange::TreeAdded | DocumentChange::TreeRemoved | DocumentChange::Reset))
            watchTrees();
    });
}

void PoseTreeFiles::watchTrees()
{
    if (!m_watcher.files().isEmpty())
        m_watcher.removePaths(m_watcher.files());
    m_watched.clear();
    const Document& document = m_app.document();
    for (PoseTreeId id : document.treeIds()) {
        const DocumentTree& tree = *document.tree(id);
        if (tree.filePath.isEmpty())
            continue;
        for (PoseTreeNodeId node : tree.tree.nodeIds()) {
            const PoseTreeNode* n = tree.tree.node(node);
            if (node != tree.tree.root() && n->subtreeFile.empty())
                continue;
            const QString path = node == tree.tree.root() ? tree.filePath : nodeFile(tree, node);
            const QFileInfo info(path);
            if (!info.isFile())
                continue;
            m_watched[path] = Watched{id, node, info.lastModified(), info.size()};
            m_watcher.addPath(path);
        }
    }
}

void PoseTreeFiles::fileChanged(const QString& path)
{
    const auto it = m_watched.find(path);
    if (it == m_watched.end())
        return;
    const QFileInfo info(path);
    // A save replaces the file (a rename), which ends its watch: watch the new one.
    if (info.isFile() && !m_watcher.files().contains(path))
        m_watcher.addPath(path);
    if (!info.isFile() || (info.lastModified() == it->second.modified && info.size() == it->second.size))
        return;
    Watched watched = it->second;
    it->second.modified = info.lastModified();
    it->second.size = info.size();
    const DocumentTree* tree = m_app.document().tree(watched.tree);
    if (!tree || !tree->tree.node(watched.node))
        return;
    QWidget* parent = QApplication::activeWindow();
    QMessageBox box(QMessageBox::Question, tr("Pose Tree Changed on Disk"),
                    tr("“%1” was changed by someone else. Reload the subtree “%2” from it?")
                        .arg(QFileInfo(path).fileName(), QString::fromStdString(tree->tree.node(watched.node)->name)),
                    QMessageBox::Yes | QMessageBox::No, parent);
    box.setObjectName(QStringLiteral("reloadSubtreeMessage"));
    box.setInformativeText(tr("Your unsaved edits elsewhere in the tree are kept; reloading can be undone."));
    box.setDefaultButton(QMessageBox::Yes);
    emit reloadOffered(path);
    if (box.exec() == QMessageBox::Yes)
        reloadSubtree(parent, watched.tree, watched.node);
}

bool PoseTreeFiles::reloadSubtree(QWidget* parent, PoseTreeId id, PoseTreeNodeId node)
{
    Document& document = m_app.document();
    const DocumentTree* tree = document.tree(id);
    if (!tree || !tree->tree.node(node))
        return false;
    const QString path = node == tree->tree.root() ? tree->filePath : nodeFile(*tree, node);
    SpatialPoseTree source;
    try {
        source = PoseTreeFile::read(path.toStdString());
    } catch (const FormatError& e) {
        showError(parent, tr("Reload Subtree"),
                  tr("Could not read “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') +
                      QString::fromStdString(e.what()) + QLatin1Char('\n') + tr("The tree was left as it was."));
        return false;
    }
    // Its clip paths as the tree writes its own: relative to the tree's file.
    const QDir treeFolder = QFileInfo(tree->filePath).absoluteDir();
    const QDir subtreeFolder = QFileInfo(path).absoluteDir();
    for (int c = 0; c < static_cast<int>(source.clips().size()); ++c) {
        const QString absolute = QDir::cleanPath(
            subtreeFolder.absoluteFilePath(QString::fromStdString(source.clips()[static_cast<size_t>(c)].path)));
        source.setClipPath(c, treeFolder.relativeFilePath(absolute).toStdString());
    }
    std::string error;
    auto command = PoseTreeEditCommand::run(
        document, id, tr("Reload “%1”").arg(QFileInfo(path).fileName()),
        [&](SpatialPoseTree& t) { return t.replaceSubtree(node, source); }, {}, &error);
    if (!command) {
        showError(parent, tr("Reload Subtree"), QString::fromStdString(error));
        return false;
    }
    document.undoStack().push(command.release());
    const QFileInfo info(path);
    m_watched[path] = Watched{id, node, info.lastModified(), info.size()};
    return true;
}

void PoseTreeFiles::showTreeDocks()
{
    // A tree just arrived: every window shows its graph and control space
    // (docks a user closed come back, as opening a clip brings its views).
    for (MainWindow* window : m_app.windows())
        for (const char* name : {"poseTreeDock", "controlSpaceDock"})
            if (auto* dock = window->findChild<QDockWidget*>(QLatin1String(name))) {
                dock->show();
                dock->raise();
            }
}

bool PoseTreeFiles::isTreeFile(const QString& path)
{
    return path.endsWith(QLatin1String(".kptree.json"), Qt::CaseInsensitive);
}

QString PoseTreeFiles::nameFilter()
{
    return tr("Pose trees (*.kptree.json)");
}

void PoseTreeFiles::showError(QWidget* parent, const QString& title, const QString& text)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    box.setObjectName(QStringLiteral("errorMessage"));
    box.exec();
}

std::optional<PoseTreeFiles::Loaded> PoseTreeFiles::read(QWidget* parent, const QString& path)
{
    Loaded loaded;
    QString error;
    ProgressTask task(parent, tr("Reading “%1”…").arg(QFileInfo(path).fileName()));
    const bool done = task.run([&](const ProgressTask::Report& report) {
        report(-1.0);
        try {
            loaded.tree.tree = PoseTreeFile::read(QFileInfo(path).absoluteFilePath().toStdString());
        } catch (const FormatError& e) {
            error = QString::fromStdString(e.what());
            return;
        }
        // The tree's clips as clips of the document: the timeline and the
        // editors show them (and the tree keeps its own copy of each, as
        // read: a tree's poses are its targets, not links into a clip).
        const QString folder = QFileInfo(path).absolutePath();
        for (const PoseTreeClip& c : loaded.tree.tree.clips()) {
            const QString source = QDir::cleanPath(QDir(folder).absoluteFilePath(QString::fromStdString(c.path)));
            loaded.clips.push_back(prepareClip(*c.motion, QFileInfo(source).completeBaseName(), source, report));
        }
    });
    if (!done)
        return std::nullopt;
    if (!error.isEmpty()) {
        showError(parent, tr("Open Pose Tree"),
                  tr("Could not open “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') + error);
        return std::nullopt;
    }
    loaded.tree.name = QFileInfo(path).fileName();
    // In the window a subtree someone else owns (a file that cannot be
    // written) is shown locked and its edits are refused.
    loaded.tree.refuseReadOnlyFiles = true;
    loaded.tree.filePath = QFileInfo(path).absoluteFilePath();
    return loaded;
}

bool PoseTreeFiles::openTree(QWidget* parent, const QString& path)
{
    std::optional<Loaded> loaded = read(parent, path);
    if (!loaded)
        return false;
    std::vector<DocumentTree> trees;
    trees.push_back(std::move(loaded->tree));
    Document& document = m_app.document();
    document.reset(std::move(loaded->clips), std::move(trees), {}, QFileInfo(path).absoluteFilePath());
    const DocumentTree* tree = document.tree(document.treeIds().front());
    document.selection().setNode(tree->tree.root());
    showTreeDocks();
    return true;
}

bool PoseTreeFiles::importTree(QWidget* parent, const QString& path)
{
    std::optional<Loaded> loaded = read(parent, path);
    if (!loaded)
        return false;
    Document& document = m_app.document();
    QUndoStack& stack = document.undoStack();
    stack.beginMacro(tr("Import Pose Tree “%1”").arg(loaded->tree.name));
    for (Clip& clip : loaded->clips)
        stack.push(new AddClipCommand(document, std::move(clip)));
    auto* add = new AddTreeCommand(document, std::move(loaded->tree));
    const PoseTreeId id = add->treeId();
    stack.push(add);
    stack.endMacro();
    document.selection().setTree(id);
    document.selection().setNode(document.tree(id)->tree.root());
    showTreeDocks();
    return true;
}

bool PoseTreeFiles::importTreeDialog(QWidget* parent)
{
    const QString path = QFileDialog::getOpenFileName(parent, tr("Import Pose Tree"), {}, nameFilter());
    return !path.isEmpty() && importTree(parent, path);
}

DocumentTree PoseTreeFiles::emptyTreeOf(const Clip& clip)
{
    DocumentTree entry;
    entry.name = tr("%1 poses").arg(clip.name);
    entry.refuseReadOnlyFiles = true;
    entry.tree = SpatialPoseTree(clip.motion.skeleton());
    entry.tree.setFrameTime(clip.motion.frameTime());
    return entry;
}

bool PoseTreeFiles::newTree(QWidget* parent)
{
    Document& document = m_app.document();
    const Clip* clip = document.clip(document.selection().clip());
    if (!clip) {
        showError(parent, tr("New Pose Tree"),
                  tr("A pose tree takes its skeleton from a clip; open or import one first."));
        return false;
    }
    DocumentTree entry = emptyTreeOf(*clip);
    // The clip's file as the tree's first clip: a tree file takes its
    // skeleton from its clips, and targets from it are saved as its frames.
    // The file as it is on disk, not the document's copy, which may hold
    // edits the file does not.
    if (QFileInfo(clip->sourcePath).isFile()) {
        try {
            entry.tree.addClip(
                PoseTreeClip{QFileInfo(clip->sourcePath).absoluteFilePath().toStdString(),
                             std::make_shared<const Motion>(readMotion(clip->sourcePath.toStdString()))});
        } catch (const FormatError&) {
            // Without it the tree still works; its file then lists joint names only.
        }
    }
    entry.tree.addNode(tr("root").toStdString(), 2, kNoPoseTreeNode);
    auto* add = new AddTreeCommand(document, std::move(entry));
    const PoseTreeId id = add->treeId();
    document.undoStack().push(add);
    document.selection().setTree(id);
    document.selection().setNode(document.tree(id)->tree.root());
    showTreeDocks();
    return true;
}

QString PoseTreeFiles::askTreeFile(QWidget* parent, const QString& suggestion)
{
    QFileDialog dialog(parent, tr("Save Pose Tree As"));
    dialog.setObjectName(QStringLiteral("fileDialog"));
    dialog.setNameFilters({nameFilter()});
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setFileMode(QFileDialog::AnyFile);
    dialog.setDefaultSuffix(QStringLiteral("kptree.json"));
    dialog.selectFile(suggestion);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return {};
    return QFileInfo(dialog.selectedFiles().constFirst()).absoluteFilePath();
}

bool PoseTreeFiles::saveTrees(QWidget* parent)
{
    Document& document = m_app.document();
    for (PoseTreeId id : document.treeIds()) {
        const DocumentTree* tree = document.tree(id);
        QString path = tree->filePath;
        if (path.isEmpty()) {
            QString suggestion = tree->name;
            if (!isTreeFile(suggestion))
                suggestion += QLatin1String(".kptree.json");
            if (!document.fileName().isEmpty())
                suggestion = QFileInfo(document.fileName()).dir().filePath(suggestion);
            path = askTreeFile(parent, suggestion);
            if (path.isEmpty())
                return false;
        }
        try {
            PoseTreeFile::WriteOptions options;
            // Clip paths read from the tree's own file are relative to it.
            options.clipBase = QFileInfo(tree->filePath.isEmpty() ? path : tree->filePath).absolutePath().toStdString();
            PoseTreeFile::write(tree->tree, path.toStdString(), options);
        } catch (const FormatError& e) {
            showError(parent, tr("Save Pose Tree"),
                      tr("Could not save “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') +
                          QString::fromStdString(e.what()) + QLatin1Char('\n') +
                          tr("None of the tree's files were changed."));
            return false;
        }
        document.setTreeFilePath(id, path);
    }
    // What this session wrote is not a change by someone else.
    watchTrees();
    return true;
}

}  // namespace kinema
