#include "treecommands.h"

#include "mergeids.h"

#include <QCoreApplication>

#include <algorithm>

namespace kinema {

// ---------------------------------------------------------------- AddTreeCommand

AddTreeCommand::AddTreeCommand(Document& document, DocumentTree tree, QUndoCommand* parent)
    : DocumentCommand(document,
                      QCoreApplication::translate("kinema::AddTreeCommand", "Add Pose Tree \"%1\"").arg(tree.name),
                      parent),
      m_id(document.reserveTreeId(key())), m_detached(std::make_unique<DocumentTree>(std::move(tree)))
{
}

void AddTreeCommand::redo()
{
    if (m_detached)
        document().insertTree(key(), m_id, std::move(m_detached));
}

void AddTreeCommand::undo()
{
    m_detached = document().takeTree(key(), m_id);
}

// ---------------------------------------------------------------- RemoveTreeCommand

RemoveTreeCommand::RemoveTreeCommand(Document& document, PoseTreeId tree, QUndoCommand* parent)
    : DocumentCommand(document,
                      QCoreApplication::translate("kinema::RemoveTreeCommand", "Remove Pose Tree \"%1\"")
                          .arg(document.tree(tree) ? document.tree(tree)->name : QString()),
                      parent),
      m_id(tree)
{
}

void RemoveTreeCommand::redo()
{
    m_detached = document().takeTree(key(), m_id);
}

void RemoveTreeCommand::undo()
{
    if (m_detached)
        document().insertTree(key(), m_id, std::move(m_detached));
}

// ---------------------------------------------------------------- PoseTreeEditCommand

PoseTreeEditCommand::PoseTreeEditCommand(Document& document, PoseTreeId tree, const QString& text,
                                         QJsonObject operation)
    : DocumentCommand(document, text), m_tree(tree), m_operation(std::move(operation))
{
}

std::unique_ptr<PoseTreeEditCommand> PoseTreeEditCommand::run(Document& document, PoseTreeId tree, const QString& text,
                                                              const Edit& edit, QJsonObject operation,
                                                              std::string* error, quint64 dragId)
{
    const DocumentTree* entry = document.tree(tree);
    if (!entry) {
        if (error)
            *error = "there is no pose tree " + std::to_string(tree) + " in the document";
        return nullptr;
    }
    // Which nodes an edit touches is known only once it ran (the tree
    // reports them), so every node is kept until then: a copy of the data,
    // no solves, cheap beside what a structural edit costs.
    PoseTreeSnapshot whole = entry->tree.snapshot(entry->tree.nodeIds());
    std::vector<PoseTreeChange> reported;
    const std::string problem = document.editTree(key(), tree, edit, &reported);
    if (!problem.empty()) {
        // An edit may take a clip before its node edit is refused (a target
        // from a new clip file): the tree's clips go back too.
        PoseTreeSnapshot clipsOnly;
        clipsOnly.root = whole.root;
        clipsOnly.nextId = whole.nextId;
        clipsOnly.clips = whole.clips;
        document.editTree(key(), tree, [&clipsOnly](SpatialPoseTree& t) {
            t.restore(clipsOnly);
            return std::string();
        });
    }
    if (!problem.empty() || reported.empty()) {
        if (error)
            *error = problem.empty() ? "the edit changed nothing" : problem;
        return nullptr;
    }
    std::vector<PoseTreeNodeId> touched;
    for (const PoseTreeChange& c : reported)
        touched.push_back(c.node);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());

    std::unique_ptr<PoseTreeEditCommand> command(new PoseTreeEditCommand(document, tree, text, std::move(operation)));
    PoseTreeSnapshot& before = command->m_before;
    before.root = whole.root;
    before.nextId = whole.nextId;
    before.clips = std::move(whole.clips);
    for (PoseTreeNode& n : whole.nodes)
        if (std::binary_search(touched.begin(), touched.end(), n.id))
            before.nodes.push_back(std::move(n));
    for (PoseTreeNodeId id : touched)
        if (std::none_of(before.nodes.begin(), before.nodes.end(), [id](const PoseTreeNode& n) { return n.id == id; }))
            before.absent.push_back(id);
    command->m_after = document.tree(tree)->tree.snapshot(touched);
    command->m_dragId = dragId;
    return command;
}

const PoseTreeEditCommand* PoseTreeEditCommand::continuedDrag(const Document& document, PoseTreeId tree, quint64 dragId)
{
    const QUndoStack& stack = document.undoStack();
    // As MotionEditCommand::continuedDrag: push merges with the command just
    // below the index, never into the clean state.
    if (dragId == 0 || stack.index() < 1 || stack.index() == stack.cleanIndex())
        return nullptr;
    const auto* top = dynamic_cast<const PoseTreeEditCommand*>(stack.command(stack.index() - 1));
    return top && top->m_tree == tree && top->m_dragId == dragId ? top : nullptr;
}

namespace {

std::vector<PoseTreeNodeId> snapshotIds(const PoseTreeSnapshot& s)
{
    std::vector<PoseTreeNodeId> ids = s.absent;
    for (const PoseTreeNode& n : s.nodes)
        ids.push_back(n.id);
    std::sort(ids.begin(), ids.end());
    return ids;
}

}  // namespace

int PoseTreeEditCommand::id() const
{
    return m_dragId != 0 ? mergeid::kPoseTreeEditDrag : -1;
}

bool PoseTreeEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const PoseTreeEditCommand*>(other);
    if (!newer || &newer->document() != &document() || newer->m_tree != m_tree || m_dragId == 0 ||
        newer->m_dragId != m_dragId || snapshotIds(newer->m_after) != snapshotIds(m_after))
        return false;
    m_after = newer->m_after;
    m_operation = newer->m_operation;
    setText(newer->text());
    return true;
}

void PoseTreeEditCommand::redo()
{
    if (m_done) {
        m_done = false;
        return;
    }
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) {
        t.restore(m_after);
        return std::string();
    });
}

void PoseTreeEditCommand::undo()
{
    m_done = false;
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) {
        t.restore(m_before);
        return std::string();
    });
}

// ---------------------------------------------------------------- MoveTargetCommand

MoveTargetCommand::MoveTargetCommand(Document& document, PoseTreeId tree, PoseTreeNodeId node, int target,
                                     const QString& text)
    : DocumentCommand(document, text), m_tree(tree), m_node(node), m_target(target)
{
}

std::unique_ptr<MoveTargetCommand> MoveTargetCommand::run(Document& document, PoseTreeId tree, PoseTreeNodeId node,
                                                          int target, const Eigen::Vector3d& to, quint64 dragId,
                                                          QJsonObject operation, std::string* error)
{
    auto fail = [error](std::string why) {
        if (error)
            *error = std::move(why);
        return nullptr;
    };
    const DocumentTree* entry = document.tree(tree);
    if (!entry)
        return fail("there is no pose tree " + std::to_string(tree) + " in the document");
    const PoseTreeNode* n = entry->tree.node(node);
    if (!n)
        return fail("there is no node " + std::to_string(node));
    if (target < 0 || target >= static_cast<int>(n->targets.size()))
        return fail("node " + std::to_string(node) + " has no target " + std::to_string(target));
    const Eigen::Vector3d from = n->targets[static_cast<size_t>(target)].at;
    const std::string problem =
        document.editTree(key(), tree, [&](SpatialPoseTree& t) { return t.moveTarget(node, target, to); });
    if (!problem.empty())
        return fail(problem);
    std::unique_ptr<MoveTargetCommand> command(
        new MoveTargetCommand(document, tree, node, target,
                              QCoreApplication::translate("kinema::MoveTargetCommand", "Move Target %1 of \"%2\"")
                                  .arg(target)
                                  .arg(QString::fromStdString(n->name))));
    command->m_from = from;
    command->m_to = document.tree(tree)->tree.node(node)->targets[static_cast<size_t>(target)].at;
    command->m_dragId = dragId;
    command->m_operation = std::move(operation);
    command->setObsolete(command->m_to == command->m_from);
    return command;
}

void MoveTargetCommand::redo()
{
    if (m_done) {
        m_done = false;
        return;
    }
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) { return t.moveTarget(m_node, m_target, m_to); });
}

void MoveTargetCommand::undo()
{
    m_done = false;
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) { return t.moveTarget(m_node, m_target, m_from); });
}

int MoveTargetCommand::id() const
{
    return m_dragId != 0 ? mergeid::kPoseTreeTargetDrag : -1;
}

bool MoveTargetCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const MoveTargetCommand*>(other);
    if (!newer || &newer->document() != &document() || newer->m_tree != m_tree || newer->m_node != m_node ||
        newer->m_target != m_target || newer->m_dragId != m_dragId || m_dragId == 0)
        return false;
    m_to = newer->m_to;
    m_operation = newer->m_operation;
    setObsolete(m_to == m_from);
    return true;
}

// ---------------------------------------------------------------- CursorTrackCommand

bool sameTrack(const CursorTrack& a, const CursorTrack& b)
{
    return a.times() == b.times() && a.positions() == b.positions() && a.timingPlayTimes() == b.timingPlayTimes() &&
           a.timingPathTimes() == b.timingPathTimes();
}

CursorTrackCommand::CursorTrackCommand(Document& document, PoseTreeId tree, PoseTreeNodeId node, const QString& text)
    : DocumentCommand(document, text), m_tree(tree), m_node(node)
{
}

std::unique_ptr<CursorTrackCommand> CursorTrackCommand::run(Document& document, PoseTreeId tree, PoseTreeNodeId node,
                                                            CursorTrack track, const QString& text, quint64 dragId,
                                                            QJsonObject operation, std::string* error)
{
    const DocumentTree* entry = document.tree(tree);
    const PoseTreeNode* n = entry ? entry->tree.node(node) : nullptr;
    if (!n) {
        if (error)
            *error = entry ? "there is no node " + std::to_string(node)
                           : "there is no pose tree " + std::to_string(tree) + " in the document";
        return nullptr;
    }
    std::unique_ptr<CursorTrackCommand> command(new CursorTrackCommand(document, tree, node, text));
    command->m_before = n->cursor;
    command->m_after = std::move(track);
    command->m_dragId = dragId;
    command->m_operation = std::move(operation);
    if (sameTrack(command->m_before, command->m_after)) {
        command->setObsolete(true);
        return command;
    }
    const CursorTrack& after = command->m_after;
    const std::string problem =
        document.editTree(key(), tree, [&](SpatialPoseTree& t) { return t.setCursor(node, after); });
    if (!problem.empty()) {
        if (error)
            *error = problem;
        return nullptr;
    }
    return command;
}

void CursorTrackCommand::redo()
{
    if (m_done) {
        m_done = false;
        return;
    }
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) { return t.setCursor(m_node, m_after); });
}

void CursorTrackCommand::undo()
{
    m_done = false;
    document().editTree(key(), m_tree, [this](SpatialPoseTree& t) { return t.setCursor(m_node, m_before); });
}

int CursorTrackCommand::id() const
{
    return m_dragId != 0 ? mergeid::kPoseTreeCursorDrag : -1;
}

bool CursorTrackCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const CursorTrackCommand*>(other);
    if (!newer || &newer->document() != &document() || newer->m_tree != m_tree || newer->m_node != m_node ||
        newer->m_dragId != m_dragId || m_dragId == 0)
        return false;
    m_after = newer->m_after;
    m_operation = newer->m_operation;
    setText(newer->text());
    setObsolete(sameTrack(m_before, m_after));
    return true;
}

}  // namespace kinema
