#include "mainwindow.h"

#include "application.h"
#include "mainmenus.h"
#include "viewdocks.h"

#include <QCborArray>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QStatusBar>

namespace kinema {

namespace {
// Bumped when dock names change so an old saved state is not applied to
// docks it does not describe.
constexpr int kLayoutVersion = 1;
}  // namespace

MainWindow::MainWindow(Application& application) : m_app(application)
{
    setObjectName(QStringLiteral("mainWindow"));
    setAttribute(Qt::WA_DeleteOnClose);
    resize(1280, 800);
    m_docks = std::make_unique<ViewDocks>(*this, application.workbench(), application.panels());
    m_menus = new MainMenus(application, *this, *m_docks);
    statusBar()->setObjectName(QStringLiteral("statusBar"));

    Document& document = application.document();
    connect(&document, &Document::fileNameChanged, this, &MainWindow::updateTitle);
    connect(&document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(&document, &Document::changed, this, [this](const DocumentChange& change) {
        if (change.has(DocumentChange::Reset))
            updateTitle();
    });
    connect(&document.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&application.workbench(), &Workbench::operationFailed, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    updateTitle();
}

MainWindow::~MainWindow()
{
    m_app.forgetWindow(this);
}

QCborMap MainWindow::saveLayout() const
{
    QCborMap layout;
    layout.insert(QStringLiteral("version"), kLayoutVersion);
    layout.insert(QStringLiteral("geometry"), saveGeometry());
    layout.insert(QStringLiteral("state"), saveState(kLayoutVersion));
    layout.insert(QStringLiteral("views"), m_docks->saveViewStates());
    QCborMap sizes;
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        if (dock->isVisible() && !dock->isFloating() && !dock->objectName().isEmpty())
            sizes.insert(dock->objectName(), QCborArray{dock->width(), dock->height()});
    layout.insert(QStringLiteral("dockSizes"), sizes);
    return layout;
}

bool MainWindow::restoreLayout(const QCborMap& layout)
{
    if (layout.value(QStringLiteral("version")).toInteger() != kLayoutVersion)
        return false;
    const QByteArray geometry = layout.value(QStringLiteral("geometry")).toByteArray();
    const QByteArray state = layout.value(QStringLiteral("state")).toByteArray();
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    const QCborMap sizes = layout.value(QStringLiteral("dockSizes")).toMap();
    bool restored = true;
    if (isVisible()) {
        if (!state.isEmpty())
            restored = restoreState(state, kLayoutVersion);
        if (restored)
            applyDockSizes(sizes);
    } else {
        m_pendingState = state;
        m_pendingSizes = sizes;
    }
    m_docks->restoreViewStates(layout.value(QStringLiteral("views")).toMap());
    m_layoutRestored = m_layoutRestored || restored;
    return restored;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (m_app.windowMayClose(this))
        event->accept();
    else
        event->ignore();
}

void MainWindow::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    if (!m_shown && m_layoutRestored) {
        if (!m_pendingState.isEmpty() && !restoreState(m_pendingState, kLayoutVersion))
            m_layoutRestored = false;
        else
            applyDockSizes(m_pendingSizes);
        m_pendingState.clear();
        m_pendingSizes = {};
    }
    if (!m_shown && !m_layoutRestored)
        // Once the layout has the window's size: resizeDocks shares out what is there.
        QMetaObject::invokeMethod(
            this, [this] { m_docks->applyDefaultSizes(); }, Qt::QueuedConnection);
    m_shown = true;
}

void MainWindow::applyDockSizes(const QCborMap& sizes)
{
    QList<QDockWidget*> docks;
    QList<int> widths, heights;
    for (auto it = sizes.begin(); it != sizes.end(); ++it) {
        auto* dock = findChild<QDockWidget*>(it.key().toString());
        const QCborArray size = it.value().toArray();
        if (!dock || dock->isFloating() || dock->isHidden() || size.size() != 2)
            continue;
        const qint64 w = size.at(0).toInteger(-1), h = size.at(1).toInteger(-1);
        if (w <= 0 || h <= 0 || w > 100000 || h > 100000)
            continue;
        docks << dock;
        widths << int(w);
        heights << int(h);
    }
    if (docks.isEmpty())
        return;
    resizeDocks(docks, widths, Qt::Horizontal);
    resizeDocks(docks, heights, Qt::Vertical);
}

void MainWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        updateTitle();
    QMainWindow::changeEvent(event);
}

void MainWindow::updateTitle()
{
    const Document& document = m_app.document();
    const QString fileName = document.fileName();
    // A project by its file name; a document opened from a clip by the clip's
    // name ("walk", not "walk.bvh", which Save As would not write to).
    const QFileInfo file(fileName);
    const bool project = file.suffix().compare(QLatin1String("kinema"), Qt::CaseInsensitive) == 0;
    const QString name = fileName.isEmpty() ? tr("Untitled") : project ? file.fileName() : file.completeBaseName();
    setWindowFilePath(fileName);
    setWindowModified(document.isModified());
    const int number = m_app.windowNumber(this);
    // "[*]" is where Qt shows the modified mark; Qt appends the application's
    // display name ("— Kinema").
    if (number > 1)
        setWindowTitle(tr("%1[*] (window %2)").arg(name).arg(number));
    else
        setWindowTitle(name + QStringLiteral("[*]"));
}

}  // namespace kinema
