#pragma once

// What the shell's tests share: a private home for settings and data, a
// watcher that answers modal dialogs the way a user would, clip comparison
// and screenshots.

#include <application.h>
#include <mainwindow.h>

#include <document/document.h>

#include <testpaths.h>

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QScreen>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWindow>

#include <bit>
#include <cstring>
#include <functional>
#include <memory>

namespace kinema::test {

// Every test process gets its own XDG folders before Qt reads them, so
// settings, recent files and autosaves never touch the user's and tests do not
// see each other's. A child kinema started by a test inherits them.
inline QTemporaryDir& testHome()
{
    static QTemporaryDir home(QDir::tempPath() + QStringLiteral("/kinema-apptest-XXXXXX"));
    return home;
}

inline bool setUpTestHome()
{
    const QString root = testHome().path();
    for (const char* name : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"}) {
        const QString folder = root + QLatin1Char('/') + QString::fromLatin1(name).toLower();
        QDir().mkpath(folder);
        qputenv(name, folder.toLocal8Bit());
    }
    // The shipped plugins only, unless a test points elsewhere.
    qunsetenv("KINEMA_PLUGIN_PATH");
    qunsetenv("KINEMA_CLI");
    return true;
}

// Runs before QTEST_MAIN's QApplication (static initialisation).
inline const bool kTestHomeReady = setUpTestHome();

// Answers the next modal dialog whose objectName is `name` (a QMessageBox, a
// QFileDialog, ...) with `act`, polling because exec() blocks the caller.
// Records the dialog's text for message boxes.
class ModalAnswer : public QObject {
public:
    ModalAnswer(QString name, std::function<void(QWidget*)> act) : m_name(std::move(name)), m_act(std::move(act))
    {
        connect(&m_timer, &QTimer::timeout, this, &ModalAnswer::poll);
        m_timer.start(30);
    }
    bool answered() const { return m_answered; }
    QString text() const { return m_text; }

private:
    void poll()
    {
        QWidget* modal = QApplication::activeModalWidget();
        if (!modal || modal->objectName() != m_name || !modal->isVisible())
            return;
        m_timer.stop();
        if (auto* box = qobject_cast<QMessageBox*>(modal))
            m_text = box->text() + QLatin1Char('\n') + box->informativeText();
        m_answered = true;
        m_act(modal);
    }

    QString m_name;
    std::function<void(QWidget*)> m_act;
    QTimer m_timer;
    QString m_text;
    bool m_answered = false;
};

// Acts: click a standard button of a message box, or one by objectName.
inline std::function<void(QWidget*)> clickButton(QMessageBox::StandardButton which)
{
    return [which](QWidget* w) {
        auto* box = qobject_cast<QMessageBox*>(w);
        QVERIFY(box);
        QAbstractButton* button = box->button(which);
        QVERIFY(button);
        button->click();
    };
}

inline std::function<void(QWidget*)> clickNamed(const QString& name)
{
    return [name](QWidget* w) {
        auto* button = w->findChild<QAbstractButton*>(name);
        QVERIFY2(button, qPrintable(name));
        button->click();
    };
}

// Fills a file dialog with `path` and accepts it, as typing a name and
// pressing Save does.
inline std::function<void(QWidget*)> chooseFile(const QString& path)
{
    return [path](QWidget* w) {
        auto* dialog = qobject_cast<QFileDialog*>(w);
        QVERIFY(dialog);
        dialog->setOption(QFileDialog::DontConfirmOverwrite);
        dialog->setDirectory(QFileInfo(path).absolutePath());
        dialog->selectFile(QFileInfo(path).fileName());
        // selectFile() leaves the name field alone while it has the keyboard
        // focus (which depends on when the window manager, or Xvfb without
        // one, activates the dialog): type the name in, as a user does.
        if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
            name->setText(QFileInfo(path).fileName());
        static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept, by the virtual call
    };
}

// A session as main() starts it: plugins loaded, the sample open, the first
// window shown (at `size` when given). Null when any step fails.
inline std::unique_ptr<Application> startApplication(QSize size = {})
{
    auto app = std::make_unique<Application>();
    app->loadPlugins();
    if (!app->start())
        return {};
    MainWindow* window = app->windows().front();
    if (size.isValid())
        window->resize(size);
    if (!QTest::qWaitForWindowExposed(window))
        return {};
    return app;
}

// Bit-exact comparison of what a project file must keep.
inline bool sameClip(const Clip& a, const Clip& b, QString* why)
{
    auto fail = [why](const char* what) {
        *why = QString::fromLatin1(what);
        return false;
    };
    if (a.name != b.name)
        return fail("name");
    if (a.sourcePath != b.sourcePath)
        return fail("source path");
    const Motion& ma = a.motion;
    const Motion& mb = b.motion;
    if (ma.frameCount() != mb.frameCount() || ma.jointCount() != mb.jointCount())
        return fail("frame or joint count");
    if (std::bit_cast<quint64>(ma.frameTime()) != std::bit_cast<quint64>(mb.frameTime()))
        return fail("frame time");
    for (int j = 0; j < ma.jointCount(); ++j) {
        const Joint& ja = ma.skeleton().joint(j);
        const Joint& jb = mb.skeleton().joint(j);
        if (ja.name != jb.name || ja.parent != jb.parent || ja.offset != jb.offset ||
            ja.rotationOrder != jb.rotationOrder || ja.translationSlot != jb.translationSlot)
            return fail("joint");
    }
    if (ma.rotations().size() != mb.rotations().size() ||
        std::memcmp(ma.rotations().data(), mb.rotations().data(), ma.rotations().size() * sizeof(Eigen::Quaterniond)))
        return fail("rotations");
    if (ma.translations().size() != mb.translations().size() ||
        std::memcmp(ma.translations().data(), mb.translations().data(),
                    ma.translations().size() * sizeof(Eigen::Vector3d)))
        return fail("translations");
    if (!(a.keyPoses == b.keyPoses))
        return fail("key poses");
    return true;
}

// Lets queued work (deferred deletes, layout, first paints) happen.
inline void settle(int ms = 200)
{
    QTest::qWait(ms);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
}

// A screenshot of a window as the X server shows it (3D views included) to
// artifactsDir().
inline QString saveScreenshot(QWidget* window, const QString& name)
{
    const QString folder = artifactsDir();
    const QString path = folder + QStringLiteral("/app_") + name + QStringLiteral(".png");
    QImage image = window->grab().toImage();
    if (QScreen* screen = window->screen()) {
        // The screen's pixels, so what OpenGL drew is in it for sure.
        const QPixmap shot = screen->grabWindow(window->winId());
        if (!shot.isNull())
            image = shot.toImage();
    }
    image.save(path);
    return path;
}

}  // namespace kinema::test
