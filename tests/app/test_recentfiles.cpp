// RecentFiles: newest first, no repeats, at most eight, shared through QSettings.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <recentfiles.h>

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

QTEST_MAIN(TestRecentFiles)
#include "test_recentfiles.moc"
