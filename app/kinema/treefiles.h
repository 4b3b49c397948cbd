#pragma once

#include <document/clip.h>
#include <document/documenttree.h>

#include <QDateTime>
#include <QFileSystemWatcher>
#include <QObject>
#include <QString>

#include <map>
#include <optional>
#include <vector>

class QWidget;

namespace kinema {

class Application;

// The File menu's work on pose trees (.kptree.json, Spatial pose trees §3):
// open one as a document, import one into the document (its clips become
// clips of the document, so the timeline, pose and curve editors show them),
// make a new one from the selected clip's skeleton, and write every tree
// back to its files when the project is saved (each subtree to its own file,
// all of a tree's files or none). DocumentController hands tree files here.
//
// Every open tree's files are watched: when one changes on disk and this
// session did not write it (another person saved their subtree), the user
// is offered to reload that subtree alone, an undoable step that keeps the
// unsaved edits elsewhere in the tree.
class PoseTreeFiles : public QObject {
    Q_OBJECT

public:
    explicit PoseTreeFiles(Application& application);

    static bool isTreeFile(const QString& path);
    static QString nameFilter();

    // A new document of the tree and its clips (no save question).
    bool openTree(QWidget* parent, const QString& path);
    // The tree and its clips as one undoable step.
    bool importTree(QWidget* parent, const QString& path);
    bool importTreeDialog(QWidget* parent);
    // A tree of the selected clip's skeleton with one 2D root node.
    bool newTree(QWidget* parent);
    // A tree of `clip`'s skeleton and frame time, without nodes or clips,
    // named after it and guarding read-only files as a tree a user edits.
    static DocumentTree emptyTreeOf(const Clip& clip);
    // A tree just arrived: every window shows its graph and control space.
    void showTreeDocks();
    // Writes every tree that has a file (asking for one for trees made in
    // Kinema); false after telling the user what was not written.
    bool saveTrees(QWidget* parent);

    // Reads `node`'s file again and puts its subtree in place (undoable);
    // false after telling the user why not.
    bool reloadSubtree(QWidget* parent, PoseTreeId tree, PoseTreeNodeId node);
    // The files being watched, for tests.
    QStringList watchedFiles() const { return m_watcher.files(); }

signals:
    // A watched file changed on disk and the user was asked about it.
    void reloadOffered(const QString& path);

private:
    struct Watched {
        PoseTreeId tree = kNoPoseTree;
        PoseTreeNodeId node = kNoPoseTreeNode;  // whose subtree the file holds
        QDateTime modified;                     // as this session last wrote or read it
        qint64 size = -1;
    };
    // Re-lists every tree's files after they were opened or saved.
    void watchTrees();
    void fileChanged(const QString& path);

    struct Loaded {
        DocumentTree tree;
        std::vector<Clip> clips;
    };
    std::optional<Loaded> read(QWidget* parent, const QString& path);
    QString askTreeFile(QWidget* parent, const QString& suggestion);
    void showError(QWidget* parent, const QString& title, const QString& text);

    Application& m_app;
    QFileSystemWatcher m_watcher;
    std::map<QString, Watched> m_watched;
};

}  // namespace kinema
