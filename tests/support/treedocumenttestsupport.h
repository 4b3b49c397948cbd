#pragma once

// What tests of pose tree edits through a Document share, in whichever
// folder they live (editing's technique tests, the views' Control Space):
// a document reset to one empty tree, and that tree's file text as the
// byte-exact witness of its state.

#include <document/document.h>
#include <posetree/posetreefile.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>

#include <utility>
#include <vector>

namespace kinema::test {

// `document` holding nothing but one empty tree `name` of `clip`'s skeleton
// and frame time, filed at `filePath`: where a test's recorded operations
// start, and where their replay starts again.
inline void resetToEmptyTree(Document& document, const Motion& clip, const QString& name, const QString& filePath)
{
    DocumentTree entry;
    entry.name = name;
    entry.filePath = filePath;
    entry.tree = SpatialPoseTree(clip.skeleton());
    entry.tree.setFrameTime(clip.frameTime());
    std::vector<DocumentTree> trees;
    trees.push_back(std::move(entry));
    document.reset({}, std::move(trees), {}, {});
}

// The bytes of the document's first tree as its file would be written, clip
// paths relative to `folder`: every position, pose and key bit for bit (the
// file writes every double by its shortest exact decimal). Empty when the
// file cannot be read back.
inline QByteArray firstTreeText(const Document& document, const QString& folder)
{
    // In a folder of its own: a tree with subtree files writes them beside it.
    QDir(folder).mkpath(QStringLiteral("state"));
    const QString path = QDir(folder).filePath(QStringLiteral("state/state.kptree.json"));
    PoseTreeFile::WriteOptions options;
    options.clipBase = folder.toStdString();
    PoseTreeFile::write(document.tree(document.treeIds().front())->tree, path.toStdString(), options);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

}  // namespace kinema::test
