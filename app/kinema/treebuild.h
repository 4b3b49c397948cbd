#pragma once

#include <document/clip.h>
#include <document/documenttree.h>

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

class QWidget;

namespace kinema {

class Document;

// Builds a pose tree node from a clip of the document, the posetree
// technique's "embed" or "keyframe" operation, behind a cancellable progress
// bar, as one undoable step, and selects the new node.
//
// Why the operation runs on a copy, off the GUI thread. Its engine step (key
// selection, the layout, the RBF solve) takes seconds on a long clip, and
// the technique runs it inside Document::editTree, on the document's tree in
// place. A progress dialog must spin the event loop to paint and to take its
// Cancel click; doing that from inside the edit would let views paint, the
// clock play and timers fire over a tree that is half edited, whose solves
// are being made by the same thread. So the operation runs as it is (its
// parameters read, recorded and checked by the technique) over a scratch
// document holding a copy of the tree, on a worker thread (ProgressTask),
// reporting through PoseTreeTechnique::setProgress; the document sees
// nothing until the build is done. The result comes in as one
// PoseTreeEditCommand that restores the scratch command's after-state (the
// nodes it touched, so undo is exact) and then takes the scratch tree
// itself, whose data is the same and whose solves the build already made,
// so the work is not done twice. A cancelled or refused build leaves the
// document as it was, and so does one the document changed under (a
// subtree reloaded meanwhile), which is refused.
class TreeBuild {
    Q_DECLARE_TR_FUNCTIONS(kinema::TreeBuild)

public:
    struct Result {
        bool ok = false;
        bool cancelled = false;
        QString message;  // why not, for a user
        PoseTreeId tree = kNoPoseTree;
        PoseTreeNodeId node = kNoPoseTreeNode;
        bool newTree = false;
    };

    TreeBuild(Document& document, QWidget* parent) : m_document(document), m_parent(parent) {}

    // Runs `operation` (a posetree embed or keyframe without "tree" and
    // "clip") with `clip`'s file as its clip, in `tree`, or with kNoPoseTree
    // in a new tree of the clip's skeleton whose root the node becomes,
    // made in the same undo step. `label` is the progress dialog's.
    Result run(PoseTreeId tree, ClipId clip, QJsonObject operation, const QString& label);

    // Why `clip` cannot be built into `tree` (kNoPoseTree: a new tree),
    // readable by a user; empty when it can.
    static QString refusal(const Document& document, PoseTreeId tree, ClipId clip);
    // The operation's "clip" for a document clip: its file, relative to the
    // folder of the tree's file, absolute for a tree without one.
    static QString clipParameter(const Clip& clip, const QString& treeFilePath);

private:
    Document& m_document;
    QWidget* m_parent;
};

}  // namespace kinema
