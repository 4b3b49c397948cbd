#pragma once

#include "edittechnique.h"
#include "gesture.h"
#include "parameterreader.h"

#include <document/documentcommand.h>
#include <editing/editingexport.h>

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

namespace kinema {

// One run of a technique, as Technique::build() sees it: the document and
// clip, the parameters being read, and the drag the run continues.
class KINEMA_EDITING_EXPORT TechniqueEdit {
public:
    TechniqueEdit(Document& document, ClipId clip, const QString& technique, ParameterReader& parameters);

    Document& document() const { return m_document; }
    ClipId clipId() const { return m_clip; }
    const Clip& clip() const { return m_parameters.clip(); }
    const Motion& motion() const { return clip().motion; }
    ParameterReader& parameters() const { return m_parameters; }
    const QString& technique() const { return m_technique; }

    // The "dragId" parameter (0 without one): steps with the same id merge.
    quint64 dragId() const { return m_dragId; }
    // The clip as the drag began (the clip now when this run starts none).
    // Compute every step from it: N steps then end, bit for bit, where one
    // run with the last step's parameters would.
    const DragOrigin& origin() const { return m_origin; }

    // `joints` over `spans`, before = the clip now and after = the drag's
    // origin: write the edited values into after(); slots left alone go back
    // to where the drag began.
    MotionDelta captureFromOrigin(std::vector<FrameSpan> spans, const JointMask& joints) const;

    // The command for `delta`: it carries the technique id and the drag, the
    // explicit operation the parameters recorded, and `focus` (where undo
    // brings the selection back to).
    std::unique_ptr<MotionEditCommand> motionCommand(MotionDelta delta, const QString& text,
                                                     std::optional<EditFocus> focus = std::nullopt) const;

private:
    Document& m_document;
    ClipId m_clip;
    QString m_technique;
    ParameterReader& m_parameters;
    quint64 m_dragId = 0;
    DragOrigin m_origin;
};

// Base of an edit technique: a plugin derives from it (and QObject), names
// its id and parameters, and writes build(). run() reads the parameters with
// a ParameterReader, continues a drag through DragOrigin, pushes the command
// build() returns, and refuses bad parameters with the reader's message,
// pushing nothing. Techniques that take gestures also override
// claimedGestures() and gestureOperation().
class KINEMA_EDITING_EXPORT Technique : public EditTechnique, public GestureClaimant {
public:
    // `parameters`: every key an operation may have besides "technique";
    // "dragId" is added, every step of a drag may carry it.
    Technique(QString id, QStringList parameters);

    QString techniqueId() const final { return m_id; }
    RunResult run(Document& document, ClipId clip, const QJsonObject& parameters) final;
    // The same without pushing (tests and benches inspect and time it);
    // nullptr and *error on failure.
    std::unique_ptr<DocumentCommand> buildCommand(Document& document, ClipId clip, const QJsonObject& parameters,
                                                  QString* error);

    std::vector<GestureKind> claimedGestures() const override { return {}; }
    std::optional<QJsonObject> gestureOperation(const Document& document, const Gesture& gesture,
                                                QString* error) const override;

protected:
    // Reads the parameters from edit.parameters() and returns the command;
    // returns nullptr when the reader failed (or calls its fail()).
    virtual std::unique_ptr<DocumentCommand> build(const TechniqueEdit& edit) = 0;

private:
    QString m_id;
    QStringList m_parameters;
};

}  // namespace kinema
