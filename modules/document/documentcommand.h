#pragma once

#include "document.h"
#include "motiondelta.h"

#include <document/documentexport.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QUndoCommand>

#include <memory>
#include <optional>
#include <vector>

namespace kinema {

// Where an edit was made: the clip, the key pose it was made at, the key
// poses it reached and the joint. Undo and redo bring the selection back to
// it (Document follows its stack), so a user sees the edit undone or redone
// where it was made, with the same key pose and joint picked.
struct EditFocus {
    ClipId clip = kNoClip;
    int keyFrame = -1;
    std::vector<int> keyFrames;
    int joint = -1;
};

// Base of every command that changes a document. It holds the document (never
// a view, never the selection) and hands derived commands the EditKey.
//
// `operation()` is the JSON operation that reproduces the command headless
// (the edit technique's parameters); commands a script cannot express return
// an empty object. Document::editScript() collects them.
class KINEMA_DOCUMENT_EXPORT DocumentCommand : public QUndoCommand {
public:
    explicit DocumentCommand(Document& document, const QString& text = {}, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), m_document(document)
    {
    }
    Document& document() const { return m_document; }
    virtual QJsonObject operation() const { return {}; }
    // Where the edit was made, when it was made at a key pose and joint.
    const std::optional<EditFocus>& focus() const { return m_focus; }
    void setFocus(EditFocus focus) { m_focus = std::move(focus); }

protected:
    static EditKey key() { return EditKey(); }

private:
    Document& m_document;
    std::optional<EditFocus> m_focus;
};

// Any change to a clip's frames: one MotionDelta, applied on redo, reverted on
// undo, bit-exact. Commands of one continuous drag merge into one: the first
// one's before, the last one's after and operation. They merge when they have
// the same clip, the same non-zero dragId, deltas over the same spans and
// mask, and either the same core merge id (mergeids.h) or the same technique
// id: a technique's commands carry its id (the plugin.json "id"), so two
// techniques' drags never merge and no table of ids is edited for a plugin.
// A drag that ends exactly where it began (after == before, bit for bit)
// makes the merged command obsolete, and QUndoStack drops it.
class KINEMA_DOCUMENT_EXPORT MotionEditCommand : public DocumentCommand {
public:
    MotionEditCommand(Document& document, ClipId clip, MotionDelta delta, const QString& text, int mergeId = -1,
                      quint64 dragId = 0, QJsonObject operation = {});
    // A technique's command: merges with the steps of the same drag of the
    // same technique.
    MotionEditCommand(Document& document, ClipId clip, MotionDelta delta, const QString& text, const QString& technique,
                      quint64 dragId, QJsonObject operation);

    ClipId clip() const { return m_clip; }
    const MotionDelta& delta() const { return m_delta; }
    quint64 dragId() const { return m_dragId; }
    const QString& technique() const { return m_technique; }  // empty for core commands
    QJsonObject operation() const override { return m_operation; }

    void redo() override;
    void undo() override;
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override;

    // The command on top of the document's stack when it continues drag
    // `dragId` of kind `mergeId` on `clip`, else nullptr. A technique computes
    // the next step of a drag from this command's before values, so the whole
    // drag is one edit of the state the drag started from (DragOrigin does
    // that for techniques).
    //
    // "On top" is the command just below the stack's index, which is the one
    // QUndoStack::push merges with (it drops redoable commands first). It is
    // nullptr when the stack's clean index is at the top (the user saved
    // mid-drag): push never merges into the clean state, so the next step
    // must be computed from the document as it is, as a new command.
    static const MotionEditCommand* continuedDrag(const Document& document, ClipId clip, int mergeId, quint64 dragId);
    // The same for a technique's drag.
    static const MotionEditCommand* continuedDrag(const Document& document, ClipId clip, const QString& technique,
                                                  quint64 dragId);

    // Whether a step of drag `dragId` (core `mergeId`, or a technique's) on
    // `clip` merges into this command.
    bool continues(ClipId clip, int mergeId, const QString& technique, quint64 dragId) const;

private:
    ClipId m_clip;
    MotionDelta m_delta;
    int m_mergeId;
    quint64 m_dragId;
    QString m_technique;
    QJsonObject m_operation;
};

// The clip as a technique's drag found it: each step of a drag is computed
// from this state, so N steps end bit for bit where one edit with the last
// step's parameters would, and the merged command's before is the state the
// drag began from. Without a drag (dragId 0, or nothing on the stack to
// continue) it is the clip as it is.
//
// A step whose frames or joints differ from the one before cannot merge and
// starts a new command of the same drag; the commands below it still hold the
// drag's origin for what they cover, so the whole run of them is read, the
// oldest first.
class KINEMA_DOCUMENT_EXPORT DragOrigin {
public:
    DragOrigin(const Document& document, ClipId clip, const QString& technique, quint64 dragId);

    bool continuesDrag() const { return !m_chain.empty(); }
    // The explicit operation the drag's first step recorded (empty without a
    // drag): what a step keeps of the choices its first step made.
    QJsonObject firstOperation() const;
    // Local rotation and translation of `joint` at `frame` before the drag.
    Eigen::Quaterniond rotation(int frame, int joint) const;
    Eigen::Vector3d translation(int frame, int joint) const;

private:
    const Motion* m_motion = nullptr;
    std::vector<const MotionEditCommand*> m_chain;  // the oldest first
};

// Adds a clip (Import, or a clip an operation made, such as a baked pose
// tree path); undo removes it. Owns the detached clip while undone. An
// import has no operation (a script runs on clips it is given); a made clip
// carries the operation that makes it again.
class KINEMA_DOCUMENT_EXPORT AddClipCommand : public DocumentCommand {
public:
    AddClipCommand(Document& document, Clip clip, QUndoCommand* parent = nullptr);
    ClipId clipId() const { return m_id; }
    void setOperation(QJsonObject operation) { m_operation = std::move(operation); }
    QJsonObject operation() const override { return m_operation; }
    void redo() override;
    void undo() override;

private:
    ClipId m_id;
    std::unique_ptr<Clip> m_detached;
    QJsonObject m_operation;
};

class KINEMA_DOCUMENT_EXPORT RemoveClipCommand : public DocumentCommand {
public:
    RemoveClipCommand(Document& document, ClipId clip, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    ClipId m_id;
    std::unique_ptr<Clip> m_detached;
};

// Replaces a clip's key pose set (re-extraction, added or removed key poses,
// moved interval bars). Interval bar drags merge (mergeid::kIntervalBarDrag),
// keeping the last step's operation.
class KINEMA_DOCUMENT_EXPORT SetKeyPosesCommand : public DocumentCommand {
public:
    SetKeyPosesCommand(Document& document, ClipId clip, KeyPoseSet keyPoses, const QString& text, int mergeId = -1,
                       quint64 dragId = 0, QJsonObject operation = {});
    QJsonObject operation() const override { return m_operation; }
    void redo() override;
    void undo() override;
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    ClipId m_clip;
    KeyPoseSet m_before, m_after;
    int m_mergeId;
    quint64 m_dragId;
    QJsonObject m_operation;
};

class KINEMA_DOCUMENT_EXPORT SetJointLimitsCommand : public DocumentCommand {
public:
    SetJointLimitsCommand(Document& document, ClipId clip, JointLimits limits, quint64 dragId = 0,
                          QJsonObject operation = {});
    QJsonObject operation() const override { return m_operation; }
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    ClipId m_clip;
    JointLimits m_before, m_after;
    quint64 m_dragId;
    QJsonObject m_operation;
};

// A fresh id for one continuous drag (process-wide counter, never 0).
KINEMA_DOCUMENT_EXPORT quint64 newDragId();

}  // namespace kinema

namespace kinema {

// The operations of the commands on the stack below its index (what undo has
// not taken back), oldest first, children of macros included: the edit script
// that replays the session's surviving edits headless. A command with a
// non-empty operation stands for itself and its children; one without (a
// plain macro) contributes its children's; empty operations are skipped.
KINEMA_DOCUMENT_EXPORT QJsonArray editScript(const Document& document);

}  // namespace kinema
