// Its plugin.json lacks "version" and "compatVersion".

#include <editing/edittechnique.h>

#include <QObject>

namespace kinema::test {

class MissingFieldsTechnique : public QObject, public EditTechnique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    QString techniqueId() const override { return QStringLiteral("test-missing-fields"); }
    RunResult run(Document&, ClipId, const QJsonObject&) override { return RunResult::success(); }
};

}  // namespace kinema::test

#include "missingfieldstechnique.moc"
