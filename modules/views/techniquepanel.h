#pragma once

#include "workbench.h"

#include <views/viewsexport.h>

#include <QString>
#include <QtPlugin>

class QWidget;

namespace kinema {

// The GUI side of a technique, implemented by the same plugin object as its
// EditTechnique when it has one. createPanel() runs once per window, for that
// window's dock. (Gestures need no GUI hook: the registry routes them to the
// technique that claims them, GestureClaimant.)
class KINEMA_VIEWS_EXPORT TechniquePanelProvider {
public:
    virtual ~TechniquePanelProvider() = default;
    virtual QString panelTitle() const = 0;
    virtual QWidget* createPanel(Workbench& workbench, QWidget* parent) = 0;
};

}  // namespace kinema

#define KINEMA_TECHNIQUE_PANEL_IID "org.kinema.TechniquePanel/1"
Q_DECLARE_INTERFACE(kinema::TechniquePanelProvider, KINEMA_TECHNIQUE_PANEL_IID)
