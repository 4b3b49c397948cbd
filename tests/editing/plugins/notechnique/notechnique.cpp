// Declares Kinema's interface id in its metadata but its object does not
// implement EditTechnique: the loader must notice after loading it.

#include <editing/edittechnique.h>

#include <QObject>

namespace kinema::test {

class NoTechniquePlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
};

}  // namespace kinema::test

#include "notechnique.moc"
