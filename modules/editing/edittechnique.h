#pragma once

#include <document/document.h>
#include <editing/editingexport.h>

#include <QJsonObject>
#include <QString>
#include <QtPlugin>

namespace kinema {

// The version of the plugin interface this build of Kinema provides. A
// plugin's plugin.json "compatVersion" names the interface version it was
// built against: it loads when the majors match and its minor is not newer.
inline constexpr int kEditTechniqueApiMajor = 1;
inline constexpr int kEditTechniqueApiMinor = 0;

// What a plugin is handed at initialize(): its own folder (for data files it
// ships) and the interface version it runs against.
struct TechniqueContext {
    QString pluginDirectory;
    int apiMajor = kEditTechniqueApiMajor;
    int apiMinor = kEditTechniqueApiMinor;
};

// Outcome of one headless operation.
struct RunResult {
    bool ok = true;
    QString message;  // on failure: what is wrong with the parameters, readable by a user
    static RunResult success() { return {}; }
    static RunResult failure(QString message) { return {false, std::move(message)}; }
};

// One editing technique. Its life is staged: the loader constructs it (the
// constructor does no work), calls initialize() once, and shutdown() before
// unloading. run() is the one entry the GUI, the command line, edit scripts
// and tests share: it reads JSON parameters, builds a command from the
// document's current state and pushes it on the document's undo stack. Bad
// parameters are refused with a message and change nothing.
class KINEMA_EDITING_EXPORT EditTechnique {
public:
    virtual ~EditTechnique() = default;

    virtual bool initialize(const TechniqueContext& context, QString* errorMessage)
    {
        Q_UNUSED(context);
        Q_UNUSED(errorMessage);
        return true;
    }
    virtual void shutdown() {}

    // The "technique" value of the operations this technique runs; equals the
    // plugin.json "id".
    virtual QString techniqueId() const = 0;
    virtual RunResult run(Document& document, ClipId clip, const QJsonObject& parameters) = 0;
};

}  // namespace kinema

#define KINEMA_EDIT_TECHNIQUE_IID "org.kinema.EditTechnique/1"
Q_DECLARE_INTERFACE(kinema::EditTechnique, KINEMA_EDIT_TECHNIQUE_IID)
