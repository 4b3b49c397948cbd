#pragma once

#include <QCborMap>
#include <QByteArray>
#include <QMainWindow>

#include <memory>

namespace kinema {

class Application;
class MainMenus;
class ViewDocks;

// One window on the session's document. Its views live in docks that float,
// tabify and hide; every window has its own arrangement, saved per window
// index in QSettings and in the project file. Menus, file operations and dock
// setup live in their own classes (MainMenus, DocumentController, ViewDocks).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(Application& application);
    ~MainWindow() override;

    Application& application() const { return m_app; }
    ViewDocks& docks() const { return *m_docks; }
    MainMenus& menus() const { return *m_menus; }

    // {"geometry", "state" (QMainWindow::saveState), "views" (each view's own)}.
    QCborMap saveLayout() const;
    // False when the layout is unusable (then the window keeps its arrangement).
    bool restoreLayout(const QCborMap& layout);
    // The title names the document and, when several windows are open, the
    // window's number.
    void updateTitle();

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    Application& m_app;
    std::unique_ptr<ViewDocks> m_docks;
    MainMenus* m_menus = nullptr;
    bool m_layoutRestored = false;
    bool m_shown = false;
    // A dock state restored before the window is shown waits for its first
    // show: applied to a window not yet at its size, QMainWindow shares out
    // the difference when it is, and the right column grew 30 px a launch.
    QByteArray m_pendingState;
    QCborMap m_pendingSizes;
    // QMainWindow::restoreState does not give docks back their exact sizes
    // (with no central widget it rounds through the docks' size hints), so
    // the layout keeps each dock's size too and sets it after the state.
    void applyDockSizes(const QCborMap& sizes);
};

}  // namespace kinema
