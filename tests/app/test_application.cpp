// Application: the session's start (sample, file argument, recovery offer),
// autosave and its removal on a clean quit, recovery after a killed kinema.

#include "apptestsupport.h"
#include "gltestsupport.h"
#include "testdata.h"

#include <documentcontroller.h>

#include <document/autosave.h>
#include <document/projectfile.h>

#include <testpaths.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSettings>

using namespace kinema;
using namespace kinema::test;

namespace {

QStringList autosaveProjects(const QString& folder)
{
    return QDir(folder).entryList({QStringLiteral("*.kinema")}, QDir::Files);
}

void clearFolder(const QString& folder)
{
    QDir(folder).removeRecursively();
}

}  // namespace

class TestApplication : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void init();
    void autosaveIntervalComesFromSettings();
    void startOpensAFileArgument_data();
    void startOpensAFileArgument();
    void cleanQuitRemovesTheAutosave();
    void recoversAfterAKilledProcess();
    void declinedRecoveryCanWaitOrGo();
};

void TestApplication::initTestCase()
{
    setApplicationIdentity();
}

void TestApplication::init()
{
    QSettings().clear();
    clearFolder(Autosave::defaultFolder());
}

void TestApplication::autosaveIntervalComesFromSettings()
{
    QCOMPARE(Application::autosaveIntervalSeconds(), 120);
    QSettings().setValue(QLatin1String(Application::kAutosaveIntervalKey), 7);
    QCOMPARE(Application::autosaveIntervalSeconds(), 7);
    QSettings().setValue(QLatin1String(Application::kAutosaveIntervalKey), QStringLiteral("soon"));
    QCOMPARE(Application::autosaveIntervalSeconds(), 120);
    QSettings().setValue(QLatin1String(Application::kAutosaveIntervalKey), 7);

    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    QCOMPARE(app.autosave().intervalSeconds(), 7);
    QVERIFY(app.autosave().isActive());
    QCOMPARE(app.autosave().folder(), Autosave::defaultFolder());
    QVERIFY(Autosave::defaultFolder().startsWith(testHome().path()));
    app.quit(app.windows().front());
}

void TestApplication::startOpensAFileArgument_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("clipName");
    QTest::addColumn<bool>("modified");
    QTest::newRow("bvh") << dataFile("mocap/run_cmu_02_03_iclone.bvh") << QStringLiteral("run_cmu_02_03_iclone")
                         << true;
    QTest::newRow("fbx") << dataFile("interchange/walk_cmu_05_01_100_blender.fbx")
                         << QStringLiteral("walk_cmu_05_01_100_blender") << true;
    QTest::newRow("project") << QString() << QStringLiteral("walk") << false;
}

void TestApplication::startOpensAFileArgument()
{
    QFETCH(QString, file);
    QFETCH(QString, clipName);
    QFETCH(bool, modified);
    QTemporaryDir folder;
    if (file.isEmpty()) {
        // A project saved from the sample.
        file = folder.filePath(QStringLiteral("sample.kinema"));
        Application first;
        first.loadPlugins();
        QVERIFY(first.start());
        QVERIFY(first.files().saveProject(first.windows().front(), file));
        first.quit(first.windows().front());
    }
    Application app;
    app.loadPlugins();
    QVERIFY(app.start(file));
    QCOMPARE(app.document().clipIds().size(), size_t(1));
    QCOMPARE(app.document().clip(app.document().firstClip())->name, clipName);
    QCOMPARE(app.document().isModified(), modified);
    // An imported clip is an undoable step of a new document, not a project.
    QCOMPARE(app.document().undoStack().canUndo(), modified);
    QCOMPARE(app.document().fileName().isEmpty(), modified);
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app.quit(app.windows().front());
}

void TestApplication::cleanQuitRemovesTheAutosave()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start(dataFile("mocap/jump_cmu_01_01.bvh")));
    QVERIFY(app.document().isModified());
    QString error;
    QVERIFY2(app.autosave().saveNow(&error), qPrintable(error));
    QCOMPARE(autosaveProjects(app.autosave().folder()).size(), 1);
    // A running session's autosave is not offered to anyone.
    QVERIFY(Autosave::findRecoverable(app.autosave().folder()).empty());

    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app.quit(app.windows().front()));
    QVERIFY(discard.answered());
    QVERIFY(autosaveProjects(app.autosave().folder()).isEmpty());
}

void TestApplication::recoversAfterAKilledProcess()
{
    // The real kinema, with this test's XDG folders (inherited) and a one
    // second autosave interval: it imports a clip from its command line
    // (an unsaved, modified document), autosaves it, and is killed.
    QSettings settings;
    settings.setValue(QLatin1String(Application::kAutosaveIntervalKey), 1);
    settings.sync();
    const QString folder = Autosave::defaultFolder();
    const QString clip = dataFile("mocap/jump_cmu_01_01.bvh");

    QProcess kinema;
    kinema.setProgram(kinemaExecutable());
    kinema.setArguments({clip});
    kinema.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    kinema.start();
    QVERIFY2(kinema.waitForStarted(), qPrintable(kinema.errorString()));
    const qint64 pid = kinema.processId();
    QTRY_VERIFY_WITH_TIMEOUT(!autosaveProjects(folder).isEmpty(), 120000);
    // Let the write finish (QSaveFile renames into place, so the file is
    // whole once it is there), then the kill: no chance to clean up.
    QTest::qWait(300);
    QCOMPARE(kinema.state(), QProcess::Running);
    kinema.kill();
    QVERIFY(kinema.waitForFinished());
    QCOMPARE(kinema.exitStatus(), QProcess::CrashExit);

    const std::vector<RecoverableAutosave> candidates = Autosave::findRecoverable(folder);
    QCOMPARE(candidates.size(), size_t(1));
    QCOMPARE(candidates.front().ownerPid, pid);

    // The next start offers it; the user recovers.
    Application app;
    app.loadPlugins();
    ModalAnswer offer(QStringLiteral("recoveryMessage"), clickNamed(QStringLiteral("recoverButton")));
    QVERIFY(app.start());
    QVERIFY(offer.answered());
    QVERIFY2(offer.text().contains(QLatin1String("untitled")), qPrintable(offer.text()));
    QCOMPARE(app.document().clipIds().size(), size_t(1));
    const Clip* recovered = app.document().clip(app.document().firstClip());
    QCOMPARE(recovered->name, QStringLiteral("jump_cmu_01_01"));
    QCOMPARE(recovered->motion.frameCount(), loadClip("jump_cmu_01_01.bvh").frameCount());
    QVERIFY(app.document().isModified());  // not saved anywhere yet
    QVERIFY(app.document().fileName().isEmpty());
    QVERIFY(app.windows().front()->isWindowModified());
    // The old autosave is gone; this session's own holds the work now.
    QVERIFY(Autosave::findRecoverable(folder).empty());
    QCOMPARE(autosaveProjects(folder).size(), 1);
    QCOMPARE(QFileInfo(autosaveProjects(folder).front()).fileName(),
             QFileInfo(app.autosave().sessionPath()).fileName());
    settle(500);
    saveScreenshot(app.windows().front(), QStringLiteral("mainwindow_recovered"));

    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app.quit(app.windows().front());
    QVERIFY(autosaveProjects(folder).isEmpty());
}

void TestApplication::declinedRecoveryCanWaitOrGo()
{
    // An autosave left by a session that is gone, made quicker than by killing
    // a kinema: a real autosave copied under another name, its owner record
    // naming a process that is not running.
    const QString folder = Autosave::defaultFolder();
    {
        Application crashed;
        crashed.loadPlugins();
        QVERIFY(crashed.start(dataFile("mocap/jump_cmu_01_01.bvh")));
        QVERIFY(crashed.autosave().saveNow());
        crashed.autosave().stop();
        // Copy it under another session's name, whose owner record names a
        // dead process: what a killed session leaves.
        const QString base = QStringLiteral("session-999999-00000000deadbeef");
        QVERIFY(QFile::copy(crashed.autosave().sessionPath(), QDir(folder).filePath(base + QStringLiteral(".kinema"))));
        QString ownerRecord = crashed.autosave().sessionPath();
        ownerRecord.replace(QLatin1String(".kinema"), QLatin1String(".owner.json"));
        QFile source(ownerRecord);
        QVERIFY2(source.open(QIODevice::ReadOnly), qPrintable(ownerRecord));
        QJsonObject record = QJsonDocument::fromJson(source.readAll()).object();
        QVERIFY(record.contains(QStringLiteral("pid")));
        record.insert(QStringLiteral("pid"), 999999);
        record.insert(QStringLiteral("startTime"), QStringLiteral("1"));
        record.insert(QStringLiteral("data"), base + QStringLiteral(".kinema"));
        QFile copy(QDir(folder).filePath(base + QStringLiteral(".owner.json")));
        QVERIFY(copy.open(QIODevice::WriteOnly));
        copy.write(QJsonDocument(record).toJson());
        copy.close();
        ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
        crashed.quit(crashed.windows().front());
    }
    QCOMPARE(Autosave::findRecoverable(folder).size(), size_t(1));

    {
        // "Later": the sample opens, the autosave stays for the next start.
        Application app;
        app.loadPlugins();
        ModalAnswer later(QStringLiteral("recoveryMessage"), clickNamed(QStringLiteral("laterButton")));
        QVERIFY(app.start());
        QVERIFY(later.answered());
        QCOMPARE(app.document().clip(app.document().firstClip())->name, QStringLiteral("walk"));
        app.quit(app.windows().front());
    }
    QCOMPARE(Autosave::findRecoverable(folder).size(), size_t(1));
    {
        // "Discard": gone for good.
        Application app;
        app.loadPlugins();
        ModalAnswer discard(QStringLiteral("recoveryMessage"), clickNamed(QStringLiteral("discardButton")));
        QVERIFY(app.start());
        QVERIFY(discard.answered());
        app.quit(app.windows().front());
    }
    QVERIFY(Autosave::findRecoverable(folder).empty());
    QVERIFY(autosaveProjects(folder).isEmpty());
}

QTEST_MAIN(TestApplication)
#include "test_application.moc"
