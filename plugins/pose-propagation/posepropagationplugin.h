#pragma once

#include <editing/edittechnique.h>
#include <views/techniquepanel.h>
#include <views/workbench.h>

#include <QObject>
#include <QPointer>

namespace kinema {

// The pose propagation plugin: the headless technique (PosePropagation), the
// handler that turns the pose editor's gestures into its operations, and the
// panel that shows and edits what an edit propagates to.
class PosePropagationPlugin : public QObject,
                              public EditTechnique,
                              public TechniquePanelProvider,
                              public PoseEditHandler {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique kinema::TechniquePanelProvider)
public:
    PosePropagationPlugin() = default;

    // EditTechnique
    QString techniqueId() const override;
    RunResult run(Document& document, ClipId clip, const QJsonObject& parameters) override;

    // TechniquePanelProvider
    QString panelTitle() const override;
    void attach(Workbench& workbench) override;
    void detach(Workbench& workbench) override;
    QWidget* createPanel(Workbench& workbench, QWidget* parent) override;

    // PoseEditHandler: the gesture as an explicit operation (the clip's key
    // poses, the document's selection and bars, the exact quaternion, the
    // gesture's dragId), run on the attached workbench's document.
    RunResult editPose(const PoseEditRequest& request) override;

private:
    QPointer<Workbench> m_workbench;
};

}  // namespace kinema
