// RecentFiles: newest first, no repeats (by canonical path), at most eight,
// shared through QSettings; names that collide show their folders.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <recentfiles.h>

#include <testpaths.h>

#include <QFile>
#include <QSettings>
#include <QSignalSpy>

using namespace kinema;

class TestRecentFiles : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void init();
    void keepsTheNewestFirst();
    void dropsTheOldestPastEight();
    void isSharedBetweenInstances();
    void removesAndClears();
    void listsAFileOnceWhateverItsPath();
    void collidingNamesShowTheirFolders();
};

void TestRecentFiles::initTestCase()
{
    setApplicationIdentity();
}

void TestRecentFiles::init()
{
    QSettings().clear();
}

void TestRecentFiles::keepsTheNewestFirst()
{
    RecentFiles recent;
    QSignalSpy changed(&recent, &RecentFiles::changed);
    recent.add(QStringLiteral("/data/a.kinema"));
    recent.add(QStringLiteral("/data/b.bvh"));
    recent.add(QStringLiteral("/data/a.kinema"));
    QCOMPARE(recent.files(), (QStringList{"/data/a.kinema", "/data/b.bvh"}));
    QCOMPARE(changed.size(), 3);
}

void TestRecentFiles::dropsTheOldestPastEight()
{
    RecentFiles recent;
    for (int i = 0; i < 11; ++i)
        recent.add(QStringLiteral("/data/%1.kinema").arg(i));
    const QStringList files = recent.files();
    QCOMPARE(files.size(), RecentFiles::kMaxCount);
    QCOMPARE(files.first(), QStringLiteral("/data/10.kinema"));
    QCOMPARE(files.last(), QStringLiteral("/data/3.kinema"));
}

void TestRecentFiles::isSharedBetweenInstances()
{
    RecentFiles one;
    RecentFiles other;
    one.add(QStringLiteral("relative.bvh"));
    QCOMPARE(other.files(), QStringList{QDir::current().absoluteFilePath(QStringLiteral("relative.bvh"))});
}

void TestRecentFiles::removesAndClears()
{
    RecentFiles recent;
    recent.add(QStringLiteral("/data/a.kinema"));
    recent.add(QStringLiteral("/data/b.kinema"));
    recent.remove(QStringLiteral("/data/a.kinema"));
    QCOMPARE(recent.files(), QStringList{"/data/b.kinema"});
    recent.clear();
    QVERIFY(recent.files().isEmpty());
}

void TestRecentFiles::listsAFileOnceWhateverItsPath()
{
    QTemporaryDir folder;
    QVERIFY(QDir(folder.path()).mkpath(QStringLiteral("mocap/a")));
    const QString clip = folder.filePath(QStringLiteral("mocap/a/walk.bvh"));
    QVERIFY(QFile::copy(kinema::test::dataFile("mocap/walk_cmu_05_01.bvh"), clip));
    const QString link = folder.filePath(QStringLiteral("linked.bvh"));
    QVERIFY(QFile::link(clip, link));

    RecentFiles recent;
    recent.add(clip);
    recent.add(folder.filePath(QStringLiteral("mocap/a/../a/./walk.bvh")));
    recent.add(link);
    QCOMPARE(recent.files(), QStringList{QFileInfo(clip).canonicalFilePath()});

    // A list stored before paths were canonical reads with each file once.
    QSettings().setValue(QStringLiteral("recentFiles"), QStringList{clip, link, folder.filePath("mocap/./a/walk.bvh")});
    QCOMPARE(recent.files(), QStringList{QFileInfo(clip).canonicalFilePath()});
    recent.remove(link);
    QVERIFY(recent.files().isEmpty());
}

void TestRecentFiles::collidingNamesShowTheirFolders()
{
    const QStringList names = RecentFiles::displayNames({
        QStringLiteral("/data/mocap/a/walk.bvh"),
        QStringLiteral("/data/run.bvh"),
        QStringLiteral("/data/mocap/b/walk.bvh"),
        QStringLiteral("/home/x/shoot/take/session.kinema"),
        QStringLiteral("/home/y/shoot/take/session.kinema"),
        QStringLiteral("/p/jump.bvh"),
        QStringLiteral("/q/jump.bvh"),
    });
    QCOMPARE(names, (QStringList{
                        QStringLiteral("walk.bvh — mocap/a"),
                        QStringLiteral("run.bvh"),
                        QStringLiteral("walk.bvh — mocap/b"),
                        QStringLiteral("session.kinema — x/shoot/take"),  // the last two are the same: a third
                        QStringLiteral("session.kinema — y/shoot/take"),
                        QStringLiteral("jump.bvh — /p"),  // the whole folder is shorter than two
                        QStringLiteral("jump.bvh — /q"),
                    }));
}

QTEST_MAIN(TestRecentFiles)
#include "test_recentfiles.moc"
