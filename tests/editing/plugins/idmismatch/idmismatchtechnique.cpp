// Its technique's id is not the id its plugin.json gives, so operations could
// not find it by the name the user sees.

#include <editing/edittechnique.h>

#include <QObject>

namespace kinema::test {

class IdMismatchTechnique : public QObject, public EditTechnique {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KINEMA_EDIT_TECHNIQUE_IID FILE "plugin.json")
    Q_INTERFACES(kinema::EditTechnique)

public:
    QString techniqueId() const override { return QStringLiteral("test-id-in-code"); }
    RunResult run(Document&, ClipId, const QJsonObject&) override { return RunResult::success(); }
};

}  // namespace kinema::test

#include "idmismatchtechnique.moc"
