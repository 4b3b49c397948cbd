#include "application.h"

#include "apppaths.h"
#include "mainwindow.h"

#include <document/projectfile.h>
#include <views/techniquepanel.h>

#include <QCborArray>
#include <QCborValue>
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

namespace kinema {

namespace {

constexpr int kMaxRestoredWindows = 8;
const QString kWindowCountKey = QStringLiteral("windows/count");

QString layoutKey(int index)
{
    return QStringLiteral("windows/%1/layout").arg(index);
}

}  // namespace

void setApplicationIdentity()
{
    QCoreApplication::setOrganizationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationName(QStringLiteral("kinema"));
    QCoreApplication::setApplicationVersion(QStringLiteral(KINEMA_VERSION));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("Kinema"));
    // The installed desktop entry's id (resources/, org.kinema.Kinema.desktop),
    // so Wayland compositors link the window to its icon and name.
    QGuiApplication::setDesktopFileName(QStringLiteral("org.kinema.Kinema"));
}

Application::Application(QObject* parent)
    : QObject(parent), m_workbench(m_document, m_registry), m_autosave(m_document), m_files(*this)
{
    connect(&m_files, &DocumentController::statusMessage, this, &Application::showStatus);
    if (QCoreApplication* app = QCoreApplication::instance())
        app->installEventFilter(&m_fieldUndo);
    connect(&m_autosave, &Autosave::failed, this,
            [this](const QString& message) { showStatus(tr("Autosave failed: %1").arg(message)); });
}

Application::~Application()
{
    m_quitting = true;
    m_windows.clear();
    for (const QPointer<MainWindow>& window : std::vector(m_owned))
        delete window.data();
    m_owned.clear();
    m_panels.clear();
    // Commands come from plugins; drop them while the plugins are loaded.
    m_document.undoStack().clear();
}

void Application::loadPlugins(const QStringList& folders)
{
    m_registry.loadPlugins(folders);
    for (const LoadedPlugin& plugin : m_registry.loaded()) {
        auto* provider = qobject_cast<TechniquePanelProvider*>(plugin.instance);
        if (!provider)
            continue;
        m_panels.push_back({plugin.metadata.id, provider});
    }
    m_workbench.notifyTechniquesChanged();
}

bool Application::start(const QString& file)
{
    const int count = std::clamp(QSettings().value(kWindowCountKey, 1).toInt(), 1, kMaxRestoredWindows);
    for (int i = 0; i < count; ++i)
        createWindow(true)->show();
    MainWindow* first = m_windows.front();

    m_autosave.setIntervalSeconds(autosaveIntervalSeconds());
    const bool recovered = offerRecovery(first);
    bool opened = true;
    // A file named on the command line is opened even after a recovery (a
    // project asks to save the recovered work first, a clip joins it).
    if (!file.isEmpty())
        opened = m_files.openFile(first, file);
    else if (!recovered)
        opened = m_files.openSample(first);
    m_autosave.start();
    return opened;
}

std::vector<MainWindow*> Application::windows() const
{
    std::vector<MainWindow*> list;
    for (const QPointer<MainWindow>& window : m_windows) {
        if (window)
            list.push_back(window.data());
    }
    return list;
}

int Application::windowNumber(const MainWindow* window) const
{
    int number = 1;
    for (const QPointer<MainWindow>& w : m_windows) {
        if (w == window)
            return number;
        ++number;
    }
    return 0;
}

MainWindow* Application::newWindow()
{
    MainWindow* window = createWindow(true);
    window->show();
    return window;
}

MainWindow* Application::createWindow(bool restoreSavedLayout)
{
    auto* window = new MainWindow(*this);
    const int index = int(m_windows.size());
    m_windows.emplace_back(window);
    m_owned.emplace_back(window);
    bool restored = false;
    if (restoreSavedLayout) {
        const QByteArray saved = QSettings().value(layoutKey(index)).toByteArray();
        if (!saved.isEmpty())
            restored = window->restoreLayout(QCborValue::fromCbor(saved).toMap());
    }
    // A new window without a layout of its own does not hide the first one.
    if (index > 0 && !restored)
        window->move(m_windows.front()->pos() + QPoint(40, 40) * index);
    for (MainWindow* w : windows())
        w->updateTitle();
    emit windowsChanged();
    return window;
}

void Application::forgetWindow(MainWindow* window)
{
    // Called from ~MainWindow, while the object still is a MainWindow (the
    // destroyed() signal comes too late to look at it as one).
    const auto gone = [window](const QPointer<MainWindow>& w) { return w.isNull() || w.data() == window; };
    std::erase_if(m_windows, gone);
    std::erase_if(m_owned, gone);
    for (MainWindow* w : windows())
        w->updateTitle();
    emit windowsChanged();
}

bool Application::windowMayClose(MainWindow* window)
{
    if (!m_quitting) {
        if (windows().size() <= 1) {
            // The last window: closing it ends the session.
            if (!m_files.maybeSave(window))
                return false;
            saveLayouts();
            m_autosave.stop();
            m_autosave.discard();
            m_quitting = true;
        }
    }
    // Out of the list now: the window is deleted later, and until then it must
    // not count as open (numbers, layouts, "last window").
    std::erase_if(m_windows, [window](const QPointer<MainWindow>& w) { return w.isNull() || w.data() == window; });
    for (MainWindow* w : windows())
        w->updateTitle();
    emit windowsChanged();
    return true;
}

bool Application::quit(QWidget* parent)
{
    if (!m_files.maybeSave(parent))
        return false;
    saveLayouts();
    m_autosave.stop();
    m_autosave.discard();
    m_quitting = true;
    for (MainWindow* window : windows())
        window->close();
    return true;
}

QCborMap Application::collectViewState() const
{
    QCborArray layouts;
    for (MainWindow* window : windows())
        layouts.append(window->saveLayout());
    QCborMap state = m_document.viewState();
    state.insert(QStringLiteral("windows"), layouts);
    return state;
}

void Application::applyViewState(const QCborMap& viewState)
{
    const QCborArray layouts = viewState.value(QStringLiteral("windows")).toArray();
    for (qsizetype i = 0; i < layouts.size() && i < kMaxRestoredWindows; ++i) {
        const std::vector<MainWindow*> open = windows();
        MainWindow* window = size_t(i) < open.size() ? open[size_t(i)] : nullptr;
        if (!window) {
            window = createWindow(false);
            window->show();
        }
        window->restoreLayout(layouts.at(i).toMap());
    }
}

void Application::saveLayouts() const
{
    QSettings settings;
    const std::vector<MainWindow*> open = windows();
    if (open.empty())
        return;
    settings.setValue(kWindowCountKey, int(open.size()));
    for (size_t i = 0; i < open.size(); ++i)
        settings.setValue(layoutKey(int(i)), open[i]->saveLayout().toCborValue().toCbor());
}

QString Application::samplePath() const
{
    return apppaths::sampleClip();
}

int Application::autosaveIntervalSeconds()
{
    bool ok = false;
    const int seconds = QSettings().value(QLatin1String(kAutosaveIntervalKey), kDefaultAutosaveSeconds).toInt(&ok);
    return ok && seconds > 0 ? seconds : kDefaultAutosaveSeconds;
}

bool Application::offerRecovery(QWidget* parent)
{
    const std::vector<RecoverableAutosave> candidates = Autosave::findRecoverable(m_autosave.folder());
    for (const RecoverableAutosave& candidate : candidates) {
        const QString name = candidate.projectFileName.isEmpty()
                                 ? tr("an untitled document")
                                 : tr("“%1”").arg(QFileInfo(candidate.projectFileName).fileName());
        const QString when = QLocale().toString(candidate.savedAt.toLocalTime(), QLocale::ShortFormat);
        QMessageBox box(
            QMessageBox::Question, tr("Recover Unsaved Work"),
            tr("Kinema did not close properly last time. An autosave of %1 from %2 can be recovered.").arg(name, when),
            QMessageBox::NoButton, parent);
        box.setObjectName(QStringLiteral("recoveryMessage"));
        box.setInformativeText(tr("Recover it now? A discarded autosave cannot be brought back; "
                                  "one left for later is offered again at the next start."));
        QPushButton* recover = box.addButton(tr("&Recover"), QMessageBox::AcceptRole);
        recover->setObjectName(QStringLiteral("recoverButton"));
        QPushButton* discard = box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
        discard->setObjectName(QStringLiteral("discardButton"));
        QPushButton* later = box.addButton(tr("&Later"), QMessageBox::RejectRole);
        later->setObjectName(QStringLiteral("laterButton"));
        box.setDefaultButton(recover);
        box.setEscapeButton(later);
        box.exec();

        if (box.clickedButton() == discard) {
            Autosave::removeRecoverable(candidate);
            continue;
        }
        if (box.clickedButton() != recover)
            continue;
        std::vector<Clip> clips;
        std::vector<DocumentTree> trees;
        QCborMap viewState;
        QString error;
        if (!ProjectFile::load(candidate.path, &clips, &trees, &viewState, &error)) {
            QMessageBox failure(
                QMessageBox::Critical, tr("Recover Unsaved Work"),
                tr("The autosave could not be read; it was kept in %1.").arg(QDir::toNativeSeparators(candidate.path)) +
                    QLatin1Char('\n') + error,
                QMessageBox::Ok, parent);
            failure.setObjectName(QStringLiteral("errorMessage"));
            failure.exec();
            continue;
        }
        m_document.reset(std::move(clips), std::move(trees), viewState, candidate.projectFileName);
        // What was recovered is not what is on disk: the document stays
        // modified until the user saves.
        m_document.undoStack().resetClean();
        if (!m_document.clipIds().empty())
            m_document.selection().setClip(m_document.firstClip());
        applyViewState(viewState);
        // This session's autosave holds the work before the old one goes.
        m_autosave.saveNow();
        Autosave::removeRecoverable(candidate);
        showStatus(tr("Recovered the autosave of %1").arg(name));
        // One document per session; other candidates wait for the next start.
        return true;
    }
    return false;
}

void Application::showStatus(const QString& message)
{
    for (MainWindow* window : windows())
        window->statusBar()->showMessage(message, 8000);
}

}  // namespace kinema
