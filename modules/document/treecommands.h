#pragma once

#include "documentcommand.h"

#include <document/documentexport.h>

#include <QJsonObject>

#include <functional>
#include <memory>
#include <string>

namespace kinema {

// The commands of pose tree edits. Every one is made by running its edit on
// the document's tree at once (a refused edit makes no command and changes
// nothing), so its first redo(), when it is pushed, does nothing; undo and
// redo then put the tree back and forth bit for bit.

// A tree arrives (a tree file imported, a new tree); undo takes it out.
class KINEMA_DOCUMENT_EXPORT AddTreeCommand : public DocumentCommand {
public:
    AddTreeCommand(Document& document, DocumentTree tree, QUndoCommand* parent = nullptr);
    PoseTreeId treeId() const { return m_id; }
    void redo() override;
    void undo() override;

private:
    PoseTreeId m_id;
    std::unique_ptr<DocumentTree> m_detached;
};

class KINEMA_DOCUMENT_EXPORT RemoveTreeCommand : public DocumentCommand {
public:
    RemoveTreeCommand(Document& document, PoseTreeId tree, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    PoseTreeId m_id;
    std::unique_ptr<DocumentTree> m_detached;
};

// Any edit of a tree's nodes (add, remove, rename, re-parent, split, embed,
// targets added or removed, branches): the nodes the edit reported, as they
// were and as it left them, without their solves. Memory follows the nodes
// touched, not the tree.
class KINEMA_DOCUMENT_EXPORT PoseTreeEditCommand : public DocumentCommand {
public:
    using Edit = std::function<std::string(SpatialPoseTree&)>;
    // Runs `edit` on tree `tree` now. nullptr and *error when the tree
    // refused it (nothing changed) or it changed nothing.
    // Steps of one drag (a non-zero dragId: markers that follow a dragged
    // one) merge while they touch the same nodes.
    static std::unique_ptr<PoseTreeEditCommand> run(Document& document, PoseTreeId tree, const QString& text,
                                                    const Edit& edit, QJsonObject operation, std::string* error,
                                                    quint64 dragId = 0);
    // The command on top of the stack when a step of drag `dragId` on
    // `tree` merges into it, else nullptr: its before() is the drag's origin.
    static const PoseTreeEditCommand* continuedDrag(const Document& document, PoseTreeId tree, quint64 dragId);

    PoseTreeId tree() const { return m_tree; }
    QJsonObject operation() const override { return m_operation; }
    const PoseTreeSnapshot& before() const { return m_before; }
    const PoseTreeSnapshot& after() const { return m_after; }
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    PoseTreeEditCommand(Document& document, PoseTreeId tree, const QString& text, QJsonObject operation);
    PoseTreeId m_tree;
    QJsonObject m_operation;
    PoseTreeSnapshot m_before, m_after;
    quint64 m_dragId = 0;
    bool m_done = true;  // the edit is in place when the command is made
};

// Moves one target (a marker dragged in a control space). Redo and undo move
// it by the tree's low-rank update of the kept solve, not a solve: a
// 1,000-target node stays interactive, and moving back plays bit for bit
// what it played before. Steps of one drag (same tree, node, target and
// non-zero dragId) merge; a drag that ends where it began is dropped.
class KINEMA_DOCUMENT_EXPORT MoveTargetCommand : public DocumentCommand {
public:
    static std::unique_ptr<MoveTargetCommand> run(Document& document, PoseTreeId tree, PoseTreeNodeId node, int target,
                                                  const Eigen::Vector3d& to, quint64 dragId, QJsonObject operation,
                                                  std::string* error);
    QJsonObject operation() const override { return m_operation; }
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    MoveTargetCommand(Document& document, PoseTreeId tree, PoseTreeNodeId node, int target, const QString& text);
    PoseTreeId m_tree;
    PoseTreeNodeId m_node;
    int m_target;
    Eigen::Vector3d m_from, m_to;
    quint64 m_dragId = 0;
    QJsonObject m_operation;
    bool m_done = true;
};

// Replaces a node's main cursor track (a key set, moved or re-timed; a
// recorded path). Steps of one drag merge.
class KINEMA_DOCUMENT_EXPORT CursorTrackCommand : public DocumentCommand {
public:
    static std::unique_ptr<CursorTrackCommand> run(Document& document, PoseTreeId tree, PoseTreeNodeId node,
                                                   CursorTrack track, const QString& text, quint64 dragId,
                                                   QJsonObject operation, std::string* error);
    QJsonObject operation() const override { return m_operation; }
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    CursorTrackCommand(Document& document, PoseTreeId tree, PoseTreeNodeId node, const QString& text);
    PoseTreeId m_tree;
    PoseTreeNodeId m_node;
    CursorTrack m_before, m_after;
    quint64 m_dragId = 0;
    QJsonObject m_operation;
    bool m_done = true;
};

// Bit for bit: keys, positions and timing of two tracks.
KINEMA_DOCUMENT_EXPORT bool sameTrack(const CursorTrack& a, const CursorTrack& b);

}  // namespace kinema
