#include "posepropagationplugin.h"

#include "posepropagationpanel.h"

namespace kinema {

QString PosePropagationPlugin::panelTitle() const
{
    return tr("Pose Propagation");
}

QWidget* PosePropagationPlugin::createPanel(Workbench& workbench, QWidget* parent)
{
    return new PosePropagationPanel(workbench, parent);
}

}  // namespace kinema
