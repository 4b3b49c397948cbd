#include "mainwindow.h"

#include "application.h"
#include "mainmenus.h"
#include "viewdocks.h"

#include <QCloseEvent>
#include <QDir>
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
    connect(&document, &Document::documentReset, this, &MainWindow::updateTitle);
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
    const bool restored = state.isEmpty() || restoreState(state, kLayoutVersion);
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
    if (!m_shown && !m_layoutRestored)
        m_docks->applyDefaultSizes();
    m_shown = true;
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
    const QString name = fileName.isEmpty() ? tr("Untitled") : QFileInfo(fileName).fileName();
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
