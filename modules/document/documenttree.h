#pragma once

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
};

}  // namespace kinema
