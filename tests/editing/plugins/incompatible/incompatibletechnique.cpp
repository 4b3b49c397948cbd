// Built against a plugin interface 2.0 this Kinema does not provide
// (plugin.json "compatVersion": "2.0"): the loader must refuse it from its
// metadata, without loading it.

#include <editing/edittechnique.h>

#include <QObject>

namespace kinema::test {

class IncompatibleTechnique : public QObject, public EditTechnique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    QString techniqueId() const override { return QStringLiteral("test-incompatible"); }
    RunResult run(Document&, ClipId, const QJsonObject&) override
    {
        return RunResult::failure(QStringLiteral("an incompatible plugin must never run"));
    }
};

}  // namespace kinema::test

#include "incompatibletechnique.moc"
