#include "technique.h"

#include <QCoreApplication>

namespace kinema {

TechniqueEdit::TechniqueEdit(Document& document, ClipId clip, const QString& technique, ParameterReader& parameters)
    : m_document(document), m_clip(clip), m_technique(technique), m_parameters(parameters),
      m_dragId(parameters.dragId()), m_origin(document, clip, technique, m_dragId)
{
}

MotionDelta TechniqueEdit::captureFromOrigin(std::vector<FrameSpan> spans, const JointMask& joints) const
{
    MotionDelta delta = MotionDelta::capture(motion(), std::move(spans), joints);
    if (!m_origin.continuesDrag())
        return delta;
    for (int js = 0; js < delta.maskedJointCount(); ++js) {
        const int joint = delta.jointOfSlot(js);
        const int ts = delta.translationSlot(joint);
        delta.frameSlots().forEachFrame([&](int slot, int frame) {
            delta.after(slot, js) = m_origin.rotation(frame, joint);
            if (ts >= 0)
                delta.afterTranslation(slot, ts) = m_origin.translation(frame, joint);
        });
    }
    return delta;
}

std::unique_ptr<MotionEditCommand> TechniqueEdit::motionCommand(MotionDelta delta, const QString& text,
                                                                std::optional<EditFocus> focus) const
{
    auto command = std::make_unique<MotionEditCommand>(m_document, m_clip, std::move(delta), text, m_technique,
                                                       m_dragId, m_parameters.operation());
    if (focus)
        command->setFocus(std::move(*focus));
    return command;
}

Technique::Technique(QString id, QStringList parameters) : m_id(std::move(id)), m_parameters(std::move(parameters))
{
    if (!m_parameters.contains(QStringLiteral("dragId")))
        m_parameters << QStringLiteral("dragId");
}

std::unique_ptr<DocumentCommand> Technique::buildCommand(Document& document, ClipId clip, const QJsonObject& parameters,
                                                         QString* error)
{
    ParameterReader reader(document, clip, parameters, m_id, m_parameters);
    std::unique_ptr<DocumentCommand> command;
    if (reader.ok()) {
        const TechniqueEdit edit(document, clip, m_id, reader);
        if (reader.ok())
            command = build(edit);
    }
    if (command && reader.ok())
        return command;
    if (error)
        *error = reader.ok() ? QCoreApplication::translate("kinema::Technique", "the technique made no edit")
                             : reader.error();
    return nullptr;
}

RunResult Technique::run(Document& document, ClipId clip, const QJsonObject& parameters)
{
    QString error;
    std::unique_ptr<DocumentCommand> command = buildCommand(document, clip, parameters, &error);
    if (!command)
        return RunResult::failure(error);
    document.undoStack().push(command.release());
    return RunResult::success();
}

std::optional<QJsonObject> Technique::gestureOperation(const Document&, const Gesture& gesture, QString* error) const
{
    if (error)
        *error = QCoreApplication::translate("kinema::Technique", "technique \"%1\" takes no %2 gesture")
                     .arg(m_id, gestureKindName(gesture.kind));
    return std::nullopt;
}

}  // namespace kinema
