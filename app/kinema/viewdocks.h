#pragma once

#include <QCborMap>
#include <QCoreApplication>
#include <QList>
#include <QString>

#include <functional>
#include <vector>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace kinema {

class TechniquePanelProvider;
class Workbench;

// A plugin's panel provider with the id of the plugin that gave it.
struct PanelPlugin {
    QString id;
    TechniquePanelProvider* provider = nullptr;
};

// The dock widgets of one main window: the views, the undo history, the clip
// list and one dock per technique panel. Every dock has a stable objectName
// ("timelineDock", "panelDock.pose-propagation", ...), which QMainWindow's
// saveState/restoreState and the GUI tests rely on; the view inside has one
// too ("timelineView", ...).
class ViewDocks {
    Q_DECLARE_TR_FUNCTIONS(ViewDocks)

public:
    ViewDocks(QMainWindow& window, Workbench& workbench, const std::vector<PanelPlugin>& panels);

    const QList<QDockWidget*>& docks() const { return m_docks; }
    QDockWidget* dock(const QString& objectName) const;

    // The views' own state (cameras, zoom, which channels show), keyed by
    // view; layouts of the docks themselves are QMainWindow::saveState's job.
    QCborMap saveViewStates() const;
    void restoreViewStates(const QCborMap& states);

    // The arrangement of a window with no saved layout.
    void arrangeDefault();
    // The default share of the window each dock gets; MainWindow calls it
    // again when a window without a saved layout is first shown.
    void applyDefaultSizes();

private:
    struct ViewEntry {
        QString key;
        QDockWidget* dock = nullptr;
        std::function<QCborMap()> save;
        std::function<void(const QCborMap&)> restore;
    };

    QDockWidget* addDock(const QString& name, const QString& title, QWidget* content);
    template <typename View> void addView(const QString& key, const QString& title, Workbench& workbench);

    QMainWindow& m_window;
    QList<QDockWidget*> m_docks;
    std::vector<ViewEntry> m_views;
    QList<QDockWidget*> m_panelDocks;
};

}  // namespace kinema
