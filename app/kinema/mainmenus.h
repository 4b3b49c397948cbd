#pragma once

#include <QKeySequence>
#include <QObject>

class QAction;
class QMenu;

namespace kinema {

class Application;
class MainWindow;
class ViewDocks;

// The menu bar of one main window and its actions. Each action has an
// objectName ("actionSave", "actionNewWindow", ...) so tests and the end-to-end
// GUI scripts trigger exactly what a user's click does.
class MainMenus : public QObject {
    Q_OBJECT
public:
    MainMenus(Application& application, MainWindow& window, ViewDocks& docks);

    QMenu* recentMenu() const { return m_recent; }

private:
    QAction* addAction(QMenu* menu, const QString& name, const QString& text, const QKeySequence& shortcut = {});
    void buildFileMenu();
    void buildEditMenu();
    void buildTreeMenu();
    void buildViewMenu();
    void buildWindowMenu();
    void buildHelpMenu();
    void rebuildRecent();
    void showAbout();

    Application& m_app;
    MainWindow& m_window;
    ViewDocks& m_docks;
    QMenu* m_recent = nullptr;
};

}  // namespace kinema
