// File ▸ Open of a clip in a real window: a new document titled by the clip,
// unmodified, listed once in Open Recent; a truncated BVH offered partially
// (Yes imports exactly the complete frames, No leaves the document as it
// was); a header that undercounts loads whole with a warning in the status bar.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <documentcontroller.h>
#include <mainmenus.h>

#include <formats/bvhreader.h>

#include <testpaths.h>

#include <QMenu>
#include <QSettings>
#include <QStatusBar>

#include <cstring>

using namespace kinema;
using namespace kinema::test;

namespace {

const QString kWalk = dataFile("mocap/walk_cmu_05_01.bvh");
const QString kJump = dataFile("mocap/jump_cmu_01_01.bvh");
constexpr int kWalkFrames = 599;
constexpr int kComplete = 208;

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

// The walk cut after kComplete frames and the first part of the next line.
QByteArray truncatedWalk()
{
    const QByteArray text = readAll(kWalk);
    qsizetype p = text.indexOf('\n', text.indexOf("Frame Time:")) + 1;
    for (int f = 0; f < kComplete; ++f)
        p = text.indexOf('\n', p) + 1;
    return text.left(p + 120);
}

// Chooses `path` in the file dialog the action opens.
void triggerWithFile(MainWindow* window, const char* action, const QString& path)
{
    ModalAnswer answer(QStringLiteral("fileDialog"), chooseFile(path));
    window->findChild<QAction*>(QLatin1String(action))->trigger();
    QVERIFY(answer.answered());
}

QList<QAction*> recentEntries(MainWindow* window)
{
    QTest::qWait(50);  // the menu rebuilds on a queued signal
    QList<QAction*> entries;
    for (QAction* a : window->menus().recentMenu()->actions()) {
        if (a->data().isValid())
            entries << a;
    }
    return entries;
}

}  // namespace

class TestOpenClip : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase() { setApplicationIdentity(); }
    void init() { QSettings().clear(); }
    void openingABvhMakesANewDocument();
    void openRecentListsEachFileOnce();
    void truncatedBvhIsOfferedPartially_data();
    void truncatedBvhIsOfferedPartially();
    void miscountedHeaderWarnsInTheStatusBar();
};

void TestOpenClip::openingABvhMakesANewDocument()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    Document& document = app->document();
    // Work in progress: opening a clip asks about it first, as opening a project does.
    QVERIFY(app->files().importFile(window, kWalk));
    QVERIFY(document.isModified());
    {
        ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
        triggerWithFile(window, "actionOpen", kJump);
        QVERIFY(discard.answered());
    }
    QCOMPARE(document.clipIds().size(), size_t(1));
    const Clip* clip = document.clip(document.firstClip());
    QCOMPARE(clip->name, QStringLiteral("jump_cmu_01_01"));
    QCOMPARE(clip->motion.frameCount(), 2752);
    QCOMPARE(document.selection().clip(), document.firstClip());
    QCOMPARE(document.fileName(), QFileInfo(kJump).canonicalFilePath());
    QVERIFY(!document.isModified());
    QVERIFY(!document.undoStack().canUndo());
    // Titled by the clip ("[*]" is where Qt shows the modified mark).
    QCOMPARE(window->windowTitle(), QStringLiteral("jump_cmu_01_01[*]"));
    QVERIFY(!window->isWindowModified());
    settle(300);
    saveScreenshot(window, QStringLiteral("openclip_jump"));

    // Opened again under another spelling of its path: still one entry.
    triggerWithFile(window, "actionOpen", dataFile("mocap/../mocap/jump_cmu_01_01.bvh"));
    QVERIFY(!document.isModified());
    const QList<QAction*> entries = recentEntries(window);
    int jumps = 0;
    for (QAction* entry : entries)
        jumps += entry->text().contains(QLatin1String("jump_cmu_01_01.bvh")) ? 1 : 0;
    QCOMPARE(jumps, 1);
    QCOMPARE(entries.first()->data().toString(), QFileInfo(kJump).canonicalFilePath());

    // Nothing to save: quitting asks nothing.
    ModalAnswer unexpected(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app->quit(window));
    settle(100);
    QVERIFY(!unexpected.answered());
}

void TestOpenClip::openRecentListsEachFileOnce()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    // Two takes of the same name in two folders.
    QTemporaryDir folder;
    QDir root(folder.path());
    QVERIFY(root.mkpath(QStringLiteral("mocap/a")) && root.mkpath(QStringLiteral("mocap/b")));
    const QString a = root.filePath(QStringLiteral("mocap/a/walk.bvh"));
    const QString b = root.filePath(QStringLiteral("mocap/b/walk.bvh"));
    QVERIFY(QFile::copy(kWalk, a));
    QVERIFY(QFile::copy(kWalk, b));
    triggerWithFile(window, "actionOpen", a);
    triggerWithFile(window, "actionOpen", b);
    triggerWithFile(window, "actionOpen", a);

    QList<QAction*> entries = recentEntries(window);
    QCOMPARE(entries.size(), 2);
    QCOMPARE(entries[0]->text(), QStringLiteral("&1 walk.bvh — mocap/a"));
    QCOMPARE(entries[1]->text(), QStringLiteral("&2 walk.bvh — mocap/b"));

    // Choosing an entry opens that file as its own document.
    entries[1]->trigger();
    QCOMPARE(app->document().fileName(), QFileInfo(b).canonicalFilePath());
    QCOMPARE(app->document().clipIds().size(), size_t(1));
    QVERIFY(!app->document().isModified());
    entries = recentEntries(window);
    QCOMPARE(entries.size(), 2);
    QCOMPARE(entries[0]->text(), QStringLiteral("&1 walk.bvh — mocap/b"));
    app->quit(window);
}

void TestOpenClip::truncatedBvhIsOfferedPartially_data()
{
    QTest::addColumn<QString>("action");
    QTest::addColumn<bool>("yes");
    QTest::newRow("import, yes") << "actionImportClip" << true;
    QTest::newRow("import, no") << "actionImportClip" << false;
    QTest::newRow("open, yes") << "actionOpen" << true;
    QTest::newRow("open, no") << "actionOpen" << false;
}

void TestOpenClip::truncatedBvhIsOfferedPartially()
{
    QFETCH(QString, action);
    QFETCH(bool, yes);
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    Document& document = app->document();
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("cut_walk.bvh"));
    QVERIFY(writeAll(path, truncatedWalk()));
    const std::vector<ClipId> before = document.clipIds();
    const ClipId sample = document.firstClip();
    const int undoCount = document.undoStack().count();

    ModalAnswer question(QStringLiteral("truncatedMessage"), clickButton(yes ? QMessageBox::Yes : QMessageBox::No));
    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    triggerWithFile(window, action.toLatin1().constData(), path);
    QVERIFY(question.answered());
    QVERIFY2(question.text().contains(QStringLiteral("“cut_walk.bvh” ends after %1 of %2 frames. Import the %1 "
                                                     "complete frames?")
                                          .arg(kComplete)
                                          .arg(kWalkFrames)),
             qPrintable(question.text()));
    QVERIFY2(question.text().contains(QLatin1String("partial frame")), qPrintable(question.text()));
    QVERIFY(!error.answered());

    if (!yes) {
        QVERIFY(document.clipIds() == before);
        QCOMPARE(document.firstClip(), sample);
        QVERIFY(!document.isModified());
        QCOMPARE(document.undoStack().count(), undoCount);
        app->quit(window);
        return;
    }
    const bool opened = action == QLatin1String("actionOpen");
    QCOMPARE(document.clipIds().size(), opened ? size_t(1) : before.size() + 1);
    QCOMPARE(document.isModified(), !opened);
    const Clip* clip = document.clip(document.selection().clip());
    QVERIFY(clip);
    QCOMPARE(clip->name, QStringLiteral("cut_walk"));
    // Exactly the complete frames, bit for bit the walk's first ones.
    const Motion full = BvhReader::readFile(kWalk.toStdString());
    QCOMPARE(clip->motion.frameCount(), kComplete);
    const size_t values = size_t(kComplete) * size_t(full.jointCount());
    QCOMPARE(clip->motion.rotations().size(), values);
    QVERIFY(std::memcmp(clip->motion.rotations().data(), full.rotations().data(),
                        values * sizeof(Eigen::Quaterniond)) == 0);
    // What was dropped is said in the status bar.
    QVERIFY2(window->statusBar()->currentMessage().contains(QLatin1String("208 complete frames were read")),
             qPrintable(window->statusBar()->currentMessage()));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app->quit(window);
}

void TestOpenClip::miscountedHeaderWarnsInTheStatusBar()
{
    auto app = startApplication();
    QVERIFY(app);
    MainWindow* window = app->windows().front();
    // As Assimp's Boxing_Toes.bvh: the header counts one frame fewer than the file holds.
    QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("miscounted.bvh"));
    QVERIFY(writeAll(path, readAll(kWalk).replace("Frames: 599", "Frames: 598")));
    ModalAnswer error(QStringLiteral("errorMessage"), clickButton(QMessageBox::Ok));
    triggerWithFile(window, "actionOpen", path);
    QVERIFY(!error.answered());
    const Document& document = app->document();
    QCOMPARE(document.clip(document.firstClip())->motion.frameCount(), kWalkFrames);
    QVERIFY(!document.isModified());
    const QString status = window->statusBar()->currentMessage();
    QVERIFY2(status.contains(QLatin1String("Opened miscounted.bvh")), qPrintable(status));
    QVERIFY2(status.contains(QStringLiteral("“miscounted.bvh”, line 186: Frames: on line 186 says 598, but the file "
                                            "holds 599 complete frame lines")),
             qPrintable(status));
    app->quit(window);
}

QTEST_MAIN(TestOpenClip)
#include "test_openclip.moc"
