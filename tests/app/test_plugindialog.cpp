// PluginDialog (Help ▸ Plugins): what loaded, with its metadata, and what was
// refused, with the reason.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <plugindialog.h>

#include <testpaths.h>

#include <QDockWidget>
#include <QSettings>
#include <QTreeWidget>

using namespace kinema;
using namespace kinema::test;

namespace {

QTreeWidgetItem* group(QTreeWidget* tree, const QString& kind)
{
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        if (tree->topLevelItem(i)->data(0, Qt::UserRole).toString() == kind)
            return tree->topLevelItem(i);
    }
    return nullptr;
}

QTreeWidgetItem* pluginItem(QTreeWidgetItem* group, const QString& id)
{
    for (int i = 0; group && i < group->childCount(); ++i) {
        if (group->child(i)->data(0, Qt::UserRole).toString() == id)
            return group->child(i);
    }
    return nullptr;
}

PluginDialog* openFromMenu(MainWindow* window)
{
    window->findChild<QAction*>(QStringLiteral("actionPlugins"))->trigger();
    return window->findChild<PluginDialog*>(QStringLiteral("pluginDialog"));
}

}  // namespace

class TestPluginDialog : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void cleanup();
    void listsTheLoadedPlugins();
    void listsRefusedPluginsWithTheirReason();
};

void TestPluginDialog::initTestCase()
{
    setApplicationIdentity();
    QSettings().clear();
}

void TestPluginDialog::cleanup()
{
    qunsetenv("KINEMA_PLUGIN_PATH");
}

void TestPluginDialog::listsTheLoadedPlugins()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    PluginDialog* dialog = openFromMenu(window);
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    QTreeWidgetItem* loaded = group(dialog->tree(), QStringLiteral("loaded"));
    QVERIFY(loaded);
    QTreeWidgetItem* propagation = pluginItem(loaded, QStringLiteral("pose-propagation"));
    QVERIFY(propagation);
    const LoadedPlugin& plugin = app.registry().loaded().front();
    QCOMPARE(propagation->text(0), plugin.metadata.name);
    QCOMPARE(propagation->text(1), plugin.metadata.version);
    QCOMPARE(propagation->text(2), plugin.metadata.category);
    QVERIFY(propagation->text(4).endsWith(QFileInfo(plugin.filePath).fileName()));
    QVERIFY(!plugin.metadata.description.isEmpty());
    QCOMPARE(propagation->child(0)->text(0), plugin.metadata.description);
    QTreeWidgetItem* refused = group(dialog->tree(), QStringLiteral("refused"));
    QVERIFY(refused);
    QCOMPARE(refused->childCount(), 0);
    settle(300);
    saveScreenshot(dialog, QStringLiteral("plugindialog_loaded"));
    dialog->close();
    app.quit(window);
}

void TestPluginDialog::listsRefusedPluginsWithTheirReason()
{
    // The plugin built for an interface this Kinema does not provide.
    qputenv("KINEMA_PLUGIN_PATH", incompatiblePluginDir().toLocal8Bit());
    QVERIFY(QDir(incompatiblePluginDir()).exists());
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));

    PluginDialog* dialog = openFromMenu(window);
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    QVERIFY(pluginItem(group(dialog->tree(), QStringLiteral("loaded")), QStringLiteral("pose-propagation")));
    QTreeWidgetItem* refused =
        pluginItem(group(dialog->tree(), QStringLiteral("refused")), QStringLiteral("test-incompatible"));
    QVERIFY(refused);
    QCOMPARE(refused->text(0), QStringLiteral("Test Incompatible"));
    // The registry's reason, shown as it is.
    QCOMPARE(app.registry().refused().size(), size_t(1));
    const QString reason = app.registry().refused().front().reason;
    QVERIFY(!reason.isEmpty());
    QVERIFY2(reason.contains(QLatin1String("2.0")), qPrintable(reason));
    QVERIFY(refused->text(3).contains(reason));
    QCOMPARE(refused->toolTip(3), reason);
    QVERIFY(refused->text(4).contains(QLatin1String("plugins-incompatible")));
    // The app goes on: the shipped technique still has its panel.
    QVERIFY(window->findChild<QDockWidget*>(QStringLiteral("panelDock.pose-propagation")));
    settle(300);
    saveScreenshot(dialog, QStringLiteral("plugindialog_refused"));
    dialog->close();
    app.quit(window);
}

QTEST_MAIN(TestPluginDialog)
#include "test_plugindialog.moc"
