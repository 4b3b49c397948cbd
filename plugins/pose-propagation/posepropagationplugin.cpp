#include "posepropagationplugin.h"

#include "posepropagation.h"
#include "posepropagationpanel.h"

namespace kinema {

QString PosePropagationPlugin::techniqueId() const
{
    return QString::fromLatin1(PosePropagation::kTechniqueId);
}

RunResult PosePropagationPlugin::run(Document& document, ClipId clip, const QJsonObject& parameters)
{
    return PosePropagation::run(document, clip, parameters);
}

QString PosePropagationPlugin::panelTitle() const
{
    return tr("Pose Propagation");
}

void PosePropagationPlugin::attach(Workbench& workbench)
{
    m_workbench = &workbench;
    workbench.setPoseEditHandler(this);
}

void PosePropagationPlugin::detach(Workbench& workbench)
{
    if (workbench.poseEditHandler() == this)
        workbench.setPoseEditHandler(nullptr);
    if (m_workbench == &workbench)
        m_workbench = nullptr;
}

QWidget* PosePropagationPlugin::createPanel(Workbench& workbench, QWidget* parent)
{
    return new PosePropagationPanel(workbench, parent);
}

RunResult PosePropagationPlugin::editPose(const PoseEditRequest& request)
{
    if (!m_workbench)
        return RunResult::failure(tr("Pose propagation is not attached to a session."));
    Document& document = m_workbench->document();
    const Clip* clip = document.clip(request.clip);
    if (!clip)
        return RunResult::failure(tr("There is no clip to edit."));
    if (request.keyFrame < 0)
        return RunResult::failure(tr("Choose a key pose to edit first."));
    if (request.joint < 0 || request.joint >= clip->motion.jointCount())
        return RunResult::failure(tr("Pick a joint to rotate first."));
    return PosePropagation::run(document, request.clip,
                                PosePropagation::poseEditOperation(document, request.clip, request.keyFrame,
                                                                   request.joint, request.offset, request.dragId));
}

}  // namespace kinema
