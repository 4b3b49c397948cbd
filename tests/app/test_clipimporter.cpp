// ClipImporter: BVH in this process, Assimp formats through kinema-cli in a
// child process, and every way the child can fail reported without harm.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <clipimporter.h>
#include <documentcontroller.h>

#include <formats/bvhreader.h>
#include <formats/motionio.h>

#include <testpaths.h>

#include <QSettings>

using namespace kinema;
using namespace kinema::test;

namespace {

// A stand-in for kinema-cli that behaves as `script` says.
QString fakeImporter(const QTemporaryDir& folder, const QByteArray& script)
{
    const QString path = folder.filePath(QStringLiteral("fake-kinema-cli"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return {};
    file.write("#!/bin/sh\n" + script);
    file.close();
    file.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    return path;
}

struct ScopedEnvironment {
    ScopedEnvironment(const char* name, const QString& value) : m_name(name) { qputenv(name, value.toLocal8Bit()); }
    ~ScopedEnvironment() { qunsetenv(m_name); }
    const char* m_name;
};

const QString kFbx = dataFile("interchange/walk_cmu_05_01_100_blender.fbx");

}  // namespace

class TestClipImporter : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void readsBvhInProcess();
    void readsAssimpFormatsThroughTheChild_data();
    void readsAssimpFormatsThroughTheChild();
    void childFailureIsReported_data();
    void childFailureIsReported();
    void missingImporterIsReported();
    void unsupportedFileIsRefused();
    void truncatedBvhCarriesItsCounts();
    void truncationReachesTheParentFromTheChild();
    void crashInTheWindowKeepsTheSession();
};

void TestClipImporter::initTestCase()
{
    setApplicationIdentity();
    QSettings().clear();
}

void TestClipImporter::readsBvhInProcess()
{
    const QString path = dataFile("mocap/walk_cmu_05_01.bvh");
    // A path no importer lives at: a BVH import must not need one.
    ScopedEnvironment cli("KINEMA_CLI", QStringLiteral("/nonexistent/kinema-cli"));
    ClipImporter::Result result = ClipImporter(nullptr).import(path);
    QVERIFY2(result.clip, qPrintable(result.error));
    const Motion expected = BvhReader::readFile(path.toStdString());
    QCOMPARE(result.clip->name, QStringLiteral("walk_cmu_05_01"));
    QCOMPARE(result.clip->sourcePath, QFileInfo(path).absoluteFilePath());
    QCOMPARE(result.clip->motion.frameCount(), expected.frameCount());
    QVERIFY(result.clip->motion.rotations() == expected.rotations());
    QVERIFY(!result.clip->keyPoses.frames.empty());
}

void TestClipImporter::readsAssimpFormatsThroughTheChild_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("fbx") << kFbx;
    QTest::newRow("glb") << dataFile("interchange/walk_cmu_05_01_100_blender.glb");
    QTest::newRow("dae") << dataFile("interchange/walk_cmu_05_01_100_blender.dae");
}

void TestClipImporter::readsAssimpFormatsThroughTheChild()
{
    QFETCH(QString, file);
    QVERIFY(ClipImporter::needsChildProcess(file));
    // The real kinema-cli of this build tree, named explicitly.
    ScopedEnvironment cli("KINEMA_CLI", cliExecutable());
    ClipImporter::Result result = ClipImporter(nullptr).import(file);
    QVERIFY2(result.clip, qPrintable(result.error));
    QCOMPARE(result.clip->name, QFileInfo(file).completeBaseName());
    QCOMPARE(result.clip->sourcePath, QFileInfo(file).absoluteFilePath());

    // What Assimp reads in process, to the BVH writer's 6 decimals.
    const Motion direct = readMotion(file.toStdString());
    const Motion& imported = result.clip->motion;
    QCOMPARE(imported.frameCount(), direct.frameCount());
    QCOMPARE(imported.jointCount(), direct.jointCount());
    for (int j = 0; j < direct.jointCount(); ++j)
        QCOMPARE(imported.skeleton().joint(j).name, direct.skeleton().joint(j).name);
    double worst = 0.0;
    for (int f = 0; f < direct.frameCount(); ++f) {
        for (int j = 0; j < direct.jointCount(); ++j)
            worst = std::max(worst, imported.rotation(f, j).angularDistance(direct.rotation(f, j)));
    }
    QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));
    QVERIFY(!result.clip->keyPoses.frames.empty());
}

void TestClipImporter::childFailureIsReported_data()
{
    QTest::addColumn<QByteArray>("script");
    QTest::addColumn<QStringList>("expected");
    QTest::newRow("crash") << QByteArray("echo 'fake importer: simulated crash in the FBX parser' >&2\nkill -SEGV $$\n")
                           << QStringList{QStringLiteral("crashed"),
                                          QStringLiteral("simulated crash in the FBX parser"),
                                          QStringLiteral("session is not affected")};
    QTest::newRow("abort") << QByteArray("echo 'assertion failed in importer' >&2\nkill -ABRT $$\n")
                           << QStringList{QStringLiteral("crashed"), QStringLiteral("assertion failed in importer")};
    QTest::newRow("bad input") << QByteArray("echo 'kinema-cli: walk.fbx: no animation in the file' >&2\nexit 65\n")
                               << QStringList{QStringLiteral("exit code 65"),
                                              QStringLiteral("no animation in the file")};
    QTest::newRow("no output") << QByteArray("exit 0\n") << QStringList{QStringLiteral("without writing")};
}

void TestClipImporter::childFailureIsReported()
{
    QFETCH(QByteArray, script);
    QFETCH(QStringList, expected);
    QTemporaryDir folder;
    ScopedEnvironment cli("KINEMA_CLI", fakeImporter(folder, script));
    ClipImporter::Result result = ClipImporter(nullptr).import(kFbx);
    QVERIFY(!result.clip);
    QVERIFY(!result.cancelled);
    QVERIFY2(result.error.contains(QFileInfo(kFbx).fileName()), qPrintable(result.error));
    for (const QString& part : expected)
        QVERIFY2(result.error.contains(part), qPrintable(result.error));
}

void TestClipImporter::missingImporterIsReported()
{
    ScopedEnvironment cli("KINEMA_CLI", QStringLiteral("/nonexistent/kinema-cli"));
    ClipImporter::Result result = ClipImporter(nullptr).import(kFbx);
    QVERIFY(!result.clip);
    QVERIFY2(result.error.contains(QLatin1String("KINEMA_CLI")), qPrintable(result.error));
}

void TestClipImporter::unsupportedFileIsRefused()
{
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("notes.txt"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("hello\n");
    file.close();
    ClipImporter::Result result = ClipImporter(nullptr).import(path);
    QVERIFY(!result.clip);
    QVERIFY2(result.error.contains(QLatin1String("notes.txt")), qPrintable(result.error));
    result = ClipImporter(nullptr).import(folder.filePath(QStringLiteral("missing.bvh")));
    QVERIFY(!result.clip);
    QVERIFY2(result.error.contains(QLatin1String("does not exist")), qPrintable(result.error));
}

void TestClipImporter::truncatedBvhCarriesItsCounts()
{
    // The walk cut in the middle of its frame 300.
    QFile walk(dataFile("mocap/walk_cmu_05_01.bvh"));
    QVERIFY(walk.open(QIODevice::ReadOnly));
    const QByteArray text = walk.readAll();
    qsizetype cut = text.indexOf('\n', text.indexOf("Frame Time:")) + 1;
    for (int f = 0; f < 300; ++f)
        cut = text.indexOf('\n', cut) + 1;
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("cut.bvh"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(text.left(cut + 200));
    file.close();

    ClipImporter::Result refused = ClipImporter(nullptr).import(path);
    QVERIFY(!refused.clip);
    QVERIFY(refused.truncation);
    QCOMPARE(refused.truncation->completeFrames, 300);
    QCOMPARE(refused.truncation->declaredFrames, int64_t(599));
    QVERIFY2(refused.error.startsWith(QStringLiteral("Cannot import “cut.bvh”, line 488: the file ends after 300 of "
                                                     "the 599 frames")),
             qPrintable(refused.error));

    ClipImporter::Result kept = ClipImporter(nullptr).import(path, true);
    QVERIFY2(kept.clip, qPrintable(kept.error));
    QCOMPARE(kept.clip->motion.frameCount(), 300);
    QCOMPARE(kept.warnings.size(), qsizetype(1));
    QVERIFY2(kept.warnings[0].startsWith(QStringLiteral("“cut.bvh”, line 488: ")), qPrintable(kept.warnings[0]));
}

void TestClipImporter::truncationReachesTheParentFromTheChild()
{
    // A child that refuses as kinema-cli refuses a truncated file, and with
    // --allow-truncated writes the complete frames (here, the shipped walk).
    QTemporaryDir folder;
    const QByteArray script =
        "case \"$*\" in *--allow-truncated*) cp '" + dataFile("mocap/walk_cmu_05_01.bvh").toUtf8() +
        "' \"$3\"; exit 0;; esac\n"
        "echo 'kinema-cli: walk.fbx: the file ends after 599 of the 700 frames that Frames: declares' >&2\n"
        "echo 'kinema-cli: --allow-truncated reads its 599 complete frames' >&2\n"
        "exit 65\n";
    ScopedEnvironment cli("KINEMA_CLI", fakeImporter(folder, script));
    ClipImporter::Result refused = ClipImporter(nullptr).import(kFbx);
    QVERIFY(!refused.clip);
    QVERIFY(refused.truncation);
    QCOMPARE(refused.truncation->completeFrames, 599);
    QCOMPARE(refused.truncation->declaredFrames, int64_t(700));
    ClipImporter::Result kept = ClipImporter(nullptr).import(kFbx, true);
    QVERIFY2(kept.clip, qPrintable(kept.error));
    QCOMPARE(kept.clip->motion.frameCount(), 599);
}

void TestClipImporter::crashInTheWindowKeepsTheSession()
{
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    QTemporaryDir folder;
    {
        ScopedEnvironment cli("KINEMA_CLI",
                              fakeImporter(folder, "echo 'fake importer: segfault in aiScene' >&2\nkill -SEGV $$\n"));
        ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
        QVERIFY(!app.files().importFile(window, kFbx));
        QVERIFY(error.answered());
        QVERIFY2(error.text().contains(QLatin1String("segfault in aiScene")), qPrintable(error.text()));
    }
    QVERIFY(window->isVisible());
    QCOMPARE(app.document().clipIds().size(), size_t(1));
    QVERIFY(!app.document().isModified());

    // The session goes on: the real importer now brings the same file in.
    ScopedEnvironment cli("KINEMA_CLI", cliExecutable());
    QVERIFY(app.files().importFile(window, kFbx));
    QCOMPARE(app.document().clipIds().size(), size_t(2));
    QCOMPARE(app.document().clip(app.document().selection().clip())->name,
             QStringLiteral("walk_cmu_05_01_100_blender"));
    settle(500);
    saveScreenshot(window, QStringLiteral("mainwindow_fbx_imported"));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app.quit(window);
}

QTEST_MAIN(TestClipImporter)
#include "test_clipimporter.moc"
