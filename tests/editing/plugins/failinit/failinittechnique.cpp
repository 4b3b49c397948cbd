// A technique whose initialize() fails, as one missing a data file would.

#include <editing/edittechnique.h>

#include <QObject>

namespace kinema::test {

class FailInitTechnique : public QObject, public EditTechnique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    bool initialize(const TechniqueContext& context, QString* errorMessage) override
    {
        *errorMessage = QStringLiteral("its data file %1/missing.dat is missing").arg(context.pluginDirectory);
        return false;
    }
    QString techniqueId() const override { return QStringLiteral("test-fail-init"); }
    RunResult run(Document&, ClipId, const QJsonObject&) override
    {
        return RunResult::failure(QStringLiteral("a plugin that failed to initialize must never run"));
    }
};

}  // namespace kinema::test

#include "failinittechnique.moc"
