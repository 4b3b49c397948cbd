#include "documenttree.h"

#include <QDir>
#include <QFileInfo>

#include <vector>

namespace kinema {

QString nodeFile(const DocumentTree& tree, PoseTreeNodeId node)
{
    if (tree.filePath.isEmpty())
        return {};
    std::vector<const PoseTreeNode*> chain;
    for (const PoseTreeNode* up = tree.tree.node(node); up; up = tree.tree.node(up->parent))
        chain.push_back(up);
    QString file = tree.filePath;
    // From the root down: each subtree file is relative to the one above it.
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        if (!(*it)->subtreeFile.empty())
            file = QDir::cleanPath(
                QFileInfo(file).absoluteDir().absoluteFilePath(QString::fromStdString((*it)->subtreeFile)));
    return file;
}

bool isReadOnlyFile(const QString& path)
{
    const QFileInfo info(path);
    // A file nobody may write (its mode says so) counts as read-only even to
    // a user whom the system would let write it (root): the owner meant it.
    if (info.exists())
        return !info.isWritable() ||
               !(info.permissions() & (QFile::WriteOwner | QFile::WriteGroup | QFile::WriteOther));
    const QFileInfo folder(info.absolutePath());
    return folder.exists() && !folder.isWritable();
}

}  // namespace kinema
