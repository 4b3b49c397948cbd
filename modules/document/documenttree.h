#pragma once

#include <document/documentexport.h>
#include <posetree/spatialposetree.h>

#include <QString>

namespace kinema {

// Stable id of a pose tree in a document; never reused within a document, so
// commands and views hold it across undo and redo.
using PoseTreeId = int;
inline constexpr PoseTreeId kNoPoseTree = -1;

// One pose tree of a document (Spatial pose trees, §3): the engine's tree and
// where it lives on disk. Its subtree files are named by its nodes
// (PoseTreeNode::subtreeFile, relative to the file that refers to them).
struct DocumentTree {
    QString name;      // what views call it: the file's base name, or given when made
    QString filePath;  // the root tree file, absolute; empty until saved. Clip paths
                       // of edits are relative to its folder.
    SpatialPoseTree tree;
    // Set by the window for trees a user edits in place: edits of nodes whose
    // file cannot be written (a subtree someone else owns) are refused. Off
    // headless, where the tree is written elsewhere.
    bool refuseReadOnlyFiles = false;
};

// The file node `node`'s data is saved in: the subtree file of the nearest
// node above it (itself included) that has one, resolved against the file
// that refers to it, else the tree's own file. Empty for a tree without a
// file.
KINEMA_DOCUMENT_EXPORT QString nodeFile(const DocumentTree& tree, PoseTreeNodeId node);
// A file that exists and cannot be written (or whose mode lets nobody write
// it), or a missing one whose folder cannot be written.
KINEMA_DOCUMENT_EXPORT bool isReadOnlyFile(const QString& path);

}  // namespace kinema
