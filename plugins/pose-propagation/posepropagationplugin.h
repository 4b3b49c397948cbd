#pragma once

#include "posepropagation.h"

#include <views/techniquepanel.h>

#include <QObject>

namespace kinema {

// The pose propagation plugin: the technique (PosePropagationTechnique, which
// also takes the pose edit gestures the registry routes to it) and the panel
// that shows and edits what an edit propagates to.
class PosePropagationPlugin : public QObject, public PosePropagationTechnique, public TechniquePanelProvider {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique kinema::TechniquePanelProvider)
public:
    PosePropagationPlugin() = default;

    // TechniquePanelProvider
    QString panelTitle() const override;
    QWidget* createPanel(Workbench& workbench, QWidget* parent) override;
};

}  // namespace kinema
