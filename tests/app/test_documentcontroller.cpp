// DocumentController: save and reopen bit-exact, failed saves that leave the
// old file alone and say so, export, edit scripts, recent files, import errors.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <documentcontroller.h>
#include <mainmenus.h>

#include <editing/editscript.h>
#include <formats/bvhreader.h>
#include <formats/motionio.h>

#include <testpaths.h>

#include <QJsonArray>
#include <QMenu>
#include <QSettings>

#include <unistd.h>

using namespace kinema;
using namespace kinema::test;

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

std::vector<Clip> copyClips(const Document& document)
{
    std::vector<Clip> clips;
    for (ClipId id : document.clipIds())
        clips.push_back(*document.clip(id));
    return clips;
}

// One real edit through the technique the shell ships: a shoulder rotated at
// a key pose, propagated to the similar ones.
void rotateShoulder(Application& app, double degrees)
{
    Document& document = app.document();
    const ClipId id = document.firstClip();
    const Clip* clip = document.clip(id);
    QVERIFY(clip && clip->keyPoses.frames.size() > 2);
    const int keyFrame = clip->keyPoses.frames[clip->keyPoses.frames.size() / 2];
    const QJsonObject operation{{QStringLiteral("technique"), QStringLiteral("pose-propagation")},
                                {QStringLiteral("keyFrame"), keyFrame},
                                {QStringLiteral("joint"), QStringLiteral("RightArm")},
                                {QStringLiteral("rotation"), QJsonArray{0.0, 0.0, degrees}}};
    const RunResult result = app.registry().runOperation(document, id, operation);
    QVERIFY2(result.ok, qPrintable(result.message));
    QVERIFY(document.isModified());
}

}  // namespace

class TestDocumentController : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void init();
    void saveAndReopenIsBitExact();
    void failedSaveLeavesTheOldFile_data();
    void failedSaveLeavesTheOldFile();
    void corruptProjectIsRefused();
    void exportWritesTheSelectedClip_data();
    void exportWritesTheSelectedClip();
    void exportRefusesAnUnknownFormat();
    void editScriptRecordsTheEdits();
    void recentFilesListWhatWasOpened();
    void importErrorNamesTheLine();
    void newAsksToSaveChanges();
};

void TestDocumentController::initTestCase()
{
    setApplicationIdentity();
}

void TestDocumentController::init()
{
    QSettings().clear();
}

void TestDocumentController::saveAndReopenIsBitExact()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    rotateShoulder(*app, 25.0);
    QVERIFY(app->files().importFile(window, dataFile("mocap/jump_cmu_01_01.bvh")));
    const std::vector<Clip> before = copyClips(app->document());
    QCOMPARE(before.size(), size_t(2));

    // File ▸ Save on an untitled document asks for a name.
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("session.kinema"));
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        window->findChild<QAction*>(QStringLiteral("actionSave"))->trigger();
        QVERIFY(answer.answered());
    }
    QVERIFY(QFileInfo::exists(path));
    QVERIFY(!app->document().isModified());
    QCOMPARE(app->document().fileName(), QFileInfo(path).absoluteFilePath());
    QVERIFY(window->windowTitle().startsWith(QStringLiteral("session.kinema")));
    QVERIFY(!window->isWindowModified());

    // Reopen through File ▸ Open into a fresh document.
    app->document().clear();
    QVERIFY(app->document().isEmpty());
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        window->findChild<QAction*>(QStringLiteral("actionOpen"))->trigger();
        QVERIFY(answer.answered());
    }
    const std::vector<Clip> after = copyClips(app->document());
    QCOMPARE(after.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i) {
        QString why;
        QVERIFY2(sameClip(before[i], after[i], &why), qPrintable(why));
    }
    QVERIFY(!app->document().isModified());
    QVERIFY(!app->document().undoStack().canUndo());
    app->quit(window);
}

void TestDocumentController::failedSaveLeavesTheOldFile_data()
{
    QTest::addColumn<bool>("underAFile");
    QTest::newRow("path under a regular file") << true;
    QTest::newRow("read-only folder") << false;
}

void TestDocumentController::failedSaveLeavesTheOldFile()
{
    QFETCH(bool, underAFile);
    if (!underAFile && ::geteuid() == 0)
        QSKIP("root writes into read-only folders; the path-under-a-file row covers root");

    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QTemporaryDir folder;
    QString target;
    QString old;
    if (underAFile) {
        // The old file is the one the user saved before; the new path cannot
        // be written because its "folder" is a regular file.
        old = folder.filePath(QStringLiteral("old.kinema"));
        QVERIFY(app->files().saveProject(window, old));
        QFile blocker(folder.filePath(QStringLiteral("file.txt")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.write("not a folder\n");
        blocker.close();
        target = folder.filePath(QStringLiteral("file.txt/a.kinema"));
    } else {
        QDir(folder.path()).mkdir(QStringLiteral("locked"));
        old = folder.filePath(QStringLiteral("locked/old.kinema"));
        QVERIFY(app->files().saveProject(window, old));
        QVERIFY(QFile::setPermissions(folder.filePath(QStringLiteral("locked")),
                                      QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup));
        target = old;
    }
    const QByteArray oldBytes = readAll(old);
    QVERIFY(!oldBytes.isEmpty());
    rotateShoulder(*app, -15.0);

    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    QVERIFY(!app->files().saveProject(window, target));
    QVERIFY(error.answered());
    QVERIFY2(error.text().contains(QLatin1String("Could not save")), qPrintable(error.text()));
    QVERIFY2(error.text().contains(QDir::toNativeSeparators(target)), qPrintable(error.text()));
    if (underAFile)
        QVERIFY2(error.text().contains(QLatin1String("Nothing was written")), qPrintable(error.text()));
    else
        QVERIFY2(error.text().contains(QLatin1String("left as it was")), qPrintable(error.text()));

    QCOMPARE(readAll(old), oldBytes);
    QVERIFY(app->document().isModified());
    QCOMPARE(app->document().fileName(), QFileInfo(old).absoluteFilePath());
    QVERIFY(window->isVisible());
    if (!underAFile)
        QFile::setPermissions(folder.filePath(QStringLiteral("locked")),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app->quit(window);
}

void TestDocumentController::corruptProjectIsRefused()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("broken.kinema"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not CBOR at all");
    file.close();
    const size_t clips = app->document().clipIds().size();
    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    QVERIFY(!app->files().openFile(window, path));
    QVERIFY(error.answered());
    QVERIFY2(error.text().contains(QLatin1String("broken.kinema")), qPrintable(error.text()));
    QCOMPARE(app->document().clipIds().size(), clips);  // the session is untouched
    app->quit(window);
}

void TestDocumentController::exportWritesTheSelectedClip_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::newRow("bvh") << QStringLiteral("bvh");
    QTest::newRow("glb") << QStringLiteral("glb");
    QTest::newRow("gltf") << QStringLiteral("gltf");
}

void TestDocumentController::exportWritesTheSelectedClip()
{
    QFETCH(QString, suffix);
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QVERIFY(app->files().importFile(window, dataFile("mocap/jump_cmu_01_01.bvh")));
    Document& document = app->document();
    const ClipId jump = document.selection().clip();
    QCOMPARE(document.clip(jump)->name, QStringLiteral("jump_cmu_01_01"));

    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("out.") + suffix);
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        window->findChild<QAction*>(QStringLiteral("actionExport"))->trigger();
        QVERIFY(answer.answered());
    }
    QVERIFY(QFileInfo::exists(path));
    const Motion written = readMotion(path.toStdString());
    const Motion& original = document.clip(jump)->motion;
    QCOMPARE(written.frameCount(), original.frameCount());
    QCOMPARE(written.jointCount(), original.jointCount());
    if (suffix == QLatin1String("bvh")) {
        // Our own writer: same channels, values to 6 decimals.
        const Motion reread = BvhReader::readFile(path.toStdString());
        for (int f = 0; f < original.frameCount(); f += 37)
            QVERIFY(reread.rotation(f, 3).angularDistance(original.rotation(f, 3)) < 1e-5);
    }
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app->quit(window);
}

void TestDocumentController::exportRefusesAnUnknownFormat()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("out.fbx"));
    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    QVERIFY(!app->files().exportClipTo(window, app->document().firstClip(), path));
    QVERIFY(error.answered());
    QVERIFY2(error.text().contains(QLatin1String(".glb")), qPrintable(error.text()));
    QVERIFY(!QFileInfo::exists(path));
    app->quit(window);
}

void TestDocumentController::editScriptRecordsTheEdits()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    {
        ModalAnswer none(QStringLiteral("noEditsMessage"), clickButton(QMessageBox::Ok));
        window->findChild<QAction*>(QStringLiteral("actionSaveEditScript"))->trigger();
        QVERIFY(none.answered());
    }
    rotateShoulder(*app, 10.0);
    rotateShoulder(*app, -4.0);
    app->document().undoStack().undo();  // taken back: not in the script

    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("edits.json"));
    {
        ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
        window->findChild<QAction*>(QStringLiteral("actionSaveEditScript"))->trigger();
        QVERIFY(answer.answered());
    }
    EditScriptError error;
    const std::optional<EditScript> script = EditScript::readFile(path, &error);
    QVERIFY2(script, qPrintable(error.message()));
    QCOMPARE(script->size(), qsizetype(1));
    const QJsonObject operation = script->operations().at(0).toObject();
    QCOMPARE(operation.value(QStringLiteral("technique")).toString(), QStringLiteral("pose-propagation"));
    QCOMPARE(operation.value(QStringLiteral("joint")).toString(), QStringLiteral("RightArm"));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app->quit(window);
}

void TestDocumentController::recentFilesListWhatWasOpened()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QTemporaryDir folder;
    const QString project = folder.filePath(QStringLiteral("recent.kinema"));
    const QString clip = dataFile("mocap/jump_cmu_01_01.bvh");
    QVERIFY(app->files().importFile(window, clip));
    QVERIFY(app->files().saveProject(window, project));
    const QStringList recent = app->files().recentFiles().files();
    QCOMPARE(recent.value(0), QFileInfo(project).absoluteFilePath());
    QCOMPARE(recent.value(1), QFileInfo(clip).absoluteFilePath());

    // The menu lists them; choosing one opens it.
    QTest::qWait(50);  // the menu rebuilds on a queued signal
    QMenu* menu = window->menus().recentMenu();
    QList<QAction*> entries;
    for (QAction* a : menu->actions()) {
        if (a->data().isValid())
            entries << a;
    }
    QCOMPARE(entries.size(), 2);
    QVERIFY(entries[0]->text().contains(QLatin1String("recent.kinema")));
    app->document().clear();
    entries[0]->trigger();
    QCOMPARE(app->document().clipIds().size(), size_t(2));
    QCOMPARE(app->document().fileName(), QFileInfo(project).absoluteFilePath());

    // A vanished file is reported and dropped from the list.
    QFile::remove(project);
    ModalAnswer gone(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    QVERIFY(!app->files().openRecent(window, project));
    QVERIFY(gone.answered());
    QVERIFY(!app->files().recentFiles().files().contains(QFileInfo(project).absoluteFilePath()));
    app->quit(window);
}

void TestDocumentController::importErrorNamesTheLine()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("bad.bvh"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 4 Xposition Yposition\n}\n");
    file.close();
    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    QVERIFY(!app->files().importFile(window, path));
    QVERIFY(error.answered());
    // The quote closes on the file name, and the line follows it.
    QVERIFY2(error.text().contains(QStringLiteral("Cannot import “bad.bvh”, line 5: CHANNELS says 4")),
             qPrintable(error.text()));
    QCOMPARE(app->document().clipIds().size(), size_t(1));
    QVERIFY(!app->document().isModified());
    app->quit(window);
}

void TestDocumentController::newAsksToSaveChanges()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    rotateShoulder(*app, 5.0);
    {
        ModalAnswer cancel(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Cancel));
        window->findChild<QAction*>(QStringLiteral("actionNew"))->trigger();
        QVERIFY(cancel.answered());
    }
    QCOMPARE(app->document().clipIds().size(), size_t(1));
    {
        ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
        window->findChild<QAction*>(QStringLiteral("actionNew"))->trigger();
        QVERIFY(discard.answered());
    }
    QVERIFY(app->document().isEmpty());
    QVERIFY(!app->document().isModified());
    QVERIFY(!window->findChild<QAction*>(QStringLiteral("actionExport"))->isEnabled());
    app->quit(window);
}

QTEST_MAIN(TestDocumentController)
#include "test_documentcontroller.moc"
