// A Qt plugin of some other application's interface.

#include <QObject>
#include <QtPlugin>

namespace kinema::test {

class WrongInterfacePlugin : public QObject {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.example.SomethingElse/1" FILE "plugin.json")
};

}  // namespace kinema::test

#include "wrongiid.moc"
