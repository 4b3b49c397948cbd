#include "documentcommand.h"

#include "mergeids.h"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>

namespace kinema {

// ---------------------------------------------------------------- MotionEditCommand

MotionEditCommand::MotionEditCommand(Document& document, ClipId clip, MotionDelta delta, const QString& text,
                                     int mergeId, quint64 dragId, QJsonObject operation)
    : DocumentCommand(document, text), m_clip(clip), m_delta(std::move(delta)), m_mergeId(mergeId), m_dragId(dragId),
      m_operation(std::move(operation))
{
}

MotionEditCommand::MotionEditCommand(Document& document, ClipId clip, MotionDelta delta, const QString& text,
                                     const QString& technique, quint64 dragId, QJsonObject operation)
    : DocumentCommand(document, text), m_clip(clip), m_delta(std::move(delta)),
      m_mergeId(dragId != 0 ? mergeid::kTechniqueDrag : -1), m_dragId(dragId), m_technique(technique),
      m_operation(std::move(operation))
{
}

void MotionEditCommand::redo()
{
    document().applyDelta(key(), m_clip, m_delta, true);
}

void MotionEditCommand::undo()
{
    document().applyDelta(key(), m_clip, m_delta, false);
}

bool MotionEditCommand::continues(ClipId clip, int mergeId, const QString& technique, quint64 dragId) const
{
    return m_mergeId != -1 && m_mergeId == mergeId && m_technique == technique && m_clip == clip && m_dragId != 0 &&
           m_dragId == dragId;
}

bool MotionEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const MotionEditCommand*>(other);
    if (!newer || &newer->document() != &document() ||
        !continues(newer->m_clip, newer->m_mergeId, newer->m_technique, newer->m_dragId))
        return false;
    if (!m_delta.mergeWith(newer->m_delta))
        return false;
    m_operation = newer->m_operation;
    // The history names the drag's end state ("Rotate RightArm 20° about X").
    setText(newer->text());
    // A drag that ends where it began changed nothing: the stack drops it
    // (the motion already holds the before values, bit for bit).
    setObsolete(m_delta.isIdentity());
    return true;
}

namespace {

// The command just below the stack's index, when push would merge with it.
const MotionEditCommand* topCommand(const Document& document)
{
    const QUndoStack& stack = document.undoStack();
    const int top = stack.index() - 1;
    // QUndoStack::push merges the new command with the one just below the
    // index (dropping anything redoable first), but never into the clean
    // state: a step that will not merge must not be computed as if it would,
    // or its before values would skip the steps already on the stack.
    if (top < 0 || stack.index() == stack.cleanIndex())
        return nullptr;
    return dynamic_cast<const MotionEditCommand*>(stack.command(top));
}

}  // namespace

const MotionEditCommand* MotionEditCommand::continuedDrag(const Document& document, ClipId clip, int mergeId,
                                                          quint64 dragId)
{
    const MotionEditCommand* command = topCommand(document);
    return command && command->m_technique.isEmpty() && command->continues(clip, mergeId, {}, dragId) ? command
                                                                                                      : nullptr;
}

const MotionEditCommand* MotionEditCommand::continuedDrag(const Document& document, ClipId clip,
                                                          const QString& technique, quint64 dragId)
{
    const MotionEditCommand* command = topCommand(document);
    return command && !technique.isEmpty() && command->continues(clip, mergeid::kTechniqueDrag, technique, dragId)
               ? command
               : nullptr;
}

// ---------------------------------------------------------------- DragOrigin

DragOrigin::DragOrigin(const Document& document, ClipId clip, const QString& technique, quint64 dragId)
{
    if (const Clip* c = document.clip(clip))
        m_motion = &c->motion;
    const MotionEditCommand* top = MotionEditCommand::continuedDrag(document, clip, technique, dragId);
    if (!top)
        return;
    m_chain.push_back(top);
    const QUndoStack& stack = document.undoStack();
    for (int i = stack.index() - 2; i >= 0; --i) {
        const auto* below = dynamic_cast<const MotionEditCommand*>(stack.command(i));
        if (!below || !below->continues(clip, mergeid::kTechniqueDrag, technique, dragId))
            break;
        m_chain.push_back(below);
    }
    std::reverse(m_chain.begin(), m_chain.end());
}

QJsonObject DragOrigin::firstOperation() const
{
    return m_chain.empty() ? QJsonObject() : m_chain.front()->operation();
}

Eigen::Quaterniond DragOrigin::rotation(int frame, int joint) const
{
    for (const MotionEditCommand* command : m_chain) {
        const MotionDelta& d = command->delta();
        const int fs = d.frameSlot(frame), js = d.jointSlot(joint);
        if (fs >= 0 && js >= 0)
            return d.before(fs, js);
    }
    return m_motion->rotation(frame, joint);
}

Eigen::Vector3d DragOrigin::translation(int frame, int joint) const
{
    for (const MotionEditCommand* command : m_chain) {
        const MotionDelta& d = command->delta();
        const int fs = d.frameSlot(frame), ts = d.translationSlot(joint);
        if (fs >= 0 && ts >= 0)
            return d.beforeTranslation(fs, ts);
    }
    return m_motion->localTranslation(frame, joint);
}

// ---------------------------------------------------------------- AddClipCommand

AddClipCommand::AddClipCommand(Document& document, Clip clip, QUndoCommand* parent)
    : DocumentCommand(document, QCoreApplication::translate("kinema::AddClipCommand", "Add Clip \"%1\"").arg(clip.name),
                      parent),
      m_id(document.reserveClipId(key())), m_detached(std::make_unique<Clip>(std::move(clip)))
{
}

void AddClipCommand::redo()
{
    if (m_detached)
        document().insertClip(key(), m_id, std::move(m_detached));
}

void AddClipCommand::undo()
{
    m_detached = document().takeClip(key(), m_id);
}

// ---------------------------------------------------------------- RemoveClipCommand

namespace {

QString clipName(const Document& document, ClipId id)
{
    const Clip* clip = document.clip(id);
    return clip ? clip->name : QString();
}

}  // namespace

RemoveClipCommand::RemoveClipCommand(Document& document, ClipId clip, QUndoCommand* parent)
    : DocumentCommand(
          document,
          QCoreApplication::translate("kinema::RemoveClipCommand", "Remove Clip \"%1\"").arg(clipName(document, clip)),
          parent),
      m_id(clip)
{
}

void RemoveClipCommand::redo()
{
    m_detached = document().takeClip(key(), m_id);
}

void RemoveClipCommand::undo()
{
    if (m_detached)
        document().insertClip(key(), m_id, std::move(m_detached));
}

// ---------------------------------------------------------------- SetKeyPosesCommand

SetKeyPosesCommand::SetKeyPosesCommand(Document& document, ClipId clip, KeyPoseSet keyPoses, const QString& text,
                                       int mergeId, quint64 dragId, QJsonObject operation)
    : DocumentCommand(document, text), m_clip(clip), m_after(std::move(keyPoses)), m_mergeId(mergeId), m_dragId(dragId),
      m_operation(std::move(operation))
{
    if (const Clip* c = document.clip(clip))
        m_before = c->keyPoses;
}

void SetKeyPosesCommand::redo()
{
    document().setKeyPoses(key(), m_clip, m_after);
}

void SetKeyPosesCommand::undo()
{
    document().setKeyPoses(key(), m_clip, m_before);
}

bool SetKeyPosesCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const SetKeyPosesCommand*>(other);
    if (!newer || m_mergeId == -1 || newer->m_mergeId != m_mergeId || newer->m_clip != m_clip || m_dragId == 0 ||
        newer->m_dragId != m_dragId || &newer->document() != &document())
        return false;
    m_after = newer->m_after;
    m_operation = newer->m_operation;
    setObsolete(m_after == m_before);
    return true;
}

// ---------------------------------------------------------------- SetJointLimitsCommand

SetJointLimitsCommand::SetJointLimitsCommand(Document& document, ClipId clip, JointLimits limits, quint64 dragId,
                                             QJsonObject operation)
    : DocumentCommand(document, QCoreApplication::translate("kinema::SetJointLimitsCommand", "Edit Joint Limits")),
      m_clip(clip), m_after(std::move(limits)), m_dragId(dragId), m_operation(std::move(operation))
{
    if (const Clip* c = document.clip(clip))
        m_before = c->limits;
}

void SetJointLimitsCommand::redo()
{
    document().setJointLimits(key(), m_clip, m_after);
}

void SetJointLimitsCommand::undo()
{
    document().setJointLimits(key(), m_clip, m_before);
}

int SetJointLimitsCommand::id() const
{
    return m_dragId != 0 ? mergeid::kJointLimitEdit : -1;
}

bool SetJointLimitsCommand::mergeWith(const QUndoCommand* other)
{
    const auto* newer = dynamic_cast<const SetJointLimitsCommand*>(other);
    if (!newer || m_dragId == 0 || newer->m_dragId != m_dragId || newer->m_clip != m_clip ||
        &newer->document() != &document())
        return false;
    m_after = newer->m_after;
    m_operation = newer->m_operation;
    setObsolete(m_after == m_before);
    return true;
}

// ---------------------------------------------------------------- free functions

quint64 newDragId()
{
    static std::atomic<quint64> counter{0};
    return ++counter;
}

namespace {

// A command with an operation stands for itself and its children (a macro
// that knows how it was made); one without hands over to its children.
void collectOperations(const QUndoCommand* command, QJsonArray& script)
{
    if (const auto* documentCommand = dynamic_cast<const DocumentCommand*>(command)) {
        const QJsonObject operation = documentCommand->operation();
        if (!operation.isEmpty()) {
            script.append(operation);
            return;
        }
    }
    for (int i = 0; i < command->childCount(); ++i)
        collectOperations(command->child(i), script);
}

}  // namespace

QJsonArray editScript(const Document& document)
{
    QJsonArray script;
    const QUndoStack& stack = document.undoStack();
    for (int i = 0; i < stack.index(); ++i)
        if (const QUndoCommand* command = stack.command(i))
            collectOperations(command, script);
    return script;
}

}  // namespace kinema
