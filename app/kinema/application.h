#pragma once

#include "documentcontroller.h"
#include "fieldundorouter.h"
#include "viewdocks.h"

#include <document/autosave.h>
#include <document/document.h>
#include <editing/techniqueregistry.h>
#include <views/workbench.h>

#include <QCborMap>
#include <QObject>
#include <QPointer>

#include <vector>

namespace kinema {

class MainWindow;

// Organisation and application names (QSettings, QStandardPaths: the autosave
// folder is ~/.local/share/Kinema/kinema/autosave) and the version. main()
// and the tests call it right after creating the QApplication.
void setApplicationIdentity();

// One Kinema session: the document every window shows, the techniques, the
// workbench the views share, autosave, and the windows. main() makes one and
// everything else is handed what it needs from it; there is no global.
class Application : public QObject {
    Q_OBJECT
public:
    // Settings keys; the interval is in seconds (default two minutes).
    static constexpr const char* kAutosaveIntervalKey = "autosave/intervalSeconds";
    static constexpr int kDefaultAutosaveSeconds = 120;

    explicit Application(QObject* parent = nullptr);
    ~Application() override;

    // Loads the technique plugins and collects their panel providers (once
    // per session). Call before start().
    void loadPlugins(const QStringList& folders = TechniqueRegistry::defaultSearchPath());

    // Opens the first window(s) with their saved layouts, offers to recover
    // what a crashed or killed session autosaved, then opens `file` (a
    // project, or a clip to import) or, with none, the bundled sample.
    // Returns false when `file` could not be opened (the window stays open).
    bool start(const QString& file = {});

    Document& document() { return m_document; }
    TechniqueRegistry& registry() { return m_registry; }
    Workbench& workbench() { return m_workbench; }
    DocumentController& files() { return m_files; }
    Autosave& autosave() { return m_autosave; }
    const std::vector<PanelPlugin>& panels() const { return m_panels; }
    std::vector<MainWindow*> windows() const;
    // 1-based number of a window in opening order; 0 for one not (yet) listed.
    int windowNumber(const MainWindow* window) const;

    // Window ▸ New Window: another window on the same document, with the
    // layout saved for its number (or the default one).
    MainWindow* newWindow();

    // File ▸ Quit: asks to save, stores every window's layout, removes the
    // autosave and closes the windows. False when the user cancelled.
    bool quit(QWidget* parent);
    // From a window's closeEvent: closing the last window quits.
    bool windowMayClose(MainWindow* window);
    // From ~MainWindow.
    void forgetWindow(MainWindow* window);

    // Every window's layout, for the project file: {"windows": [layout, ...]}.
    QCborMap collectViewState() const;
    // Applies a project's layouts to the open windows by number and opens a
    // window for each further one.
    void applyViewState(const QCborMap& viewState);
    // QSettings: "windows/count" and "windows/N/layout" (CBOR of
    // MainWindow::saveLayout()).
    void saveLayouts() const;

    QString samplePath() const;
    static int autosaveIntervalSeconds();

signals:
    void windowsChanged();

private:
    MainWindow* createWindow(bool restoreSavedLayout);
    bool offerRecovery(QWidget* parent);  // true when the user recovered one
    void showStatus(const QString& message);

    // Declared in this order on purpose: the document's undo stack holds
    // commands whose code lives in plugins, so it must be destroyed before the
    // registry unloads them.
    TechniqueRegistry m_registry;
    Document m_document;
    Workbench m_workbench;
    Autosave m_autosave;
    DocumentController m_files;
    FieldUndoRouter m_fieldUndo;  // Ctrl+Z from a focused field reaches the document
    std::vector<PanelPlugin> m_panels;
    std::vector<QPointer<MainWindow>> m_windows;  // open, in opening order
    // Every window not yet deleted, closed ones included (they are deleted
    // later, and must go before the document and the plugins do).
    std::vector<QPointer<MainWindow>> m_owned;
    bool m_quitting = false;
};

}  // namespace kinema
