// kinema-cli given what is not a regular file to read, as a clip or as an
// edit script: a pipe (opening it waits for a writer), /dev/zero (reading
// it never ends), a folder, and files that claim nothing to read (an empty
// file, the kernel's /proc files). Each run ends quickly with the file's
// name and what is wrong; a run that would hang is killed after 20 s and
// fails.

#include "clirun.h"

#include <testdata.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using namespace kinema;

namespace {

constexpr int kTimeoutMs = 20000;

QString walk()
{
    return QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"));
}

const char* const kOperation =
    R"({"technique": "pose-propagation", "keyFrame": 0, "joint": "RightArm", "quaternion": [1, 0, 0, 0]})";

}  // namespace

class TestSpecialFiles : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        QCOMPARE(::mkfifo(path("fifo.json").toLocal8Bit().constData(), 0600), 0);
        QCOMPARE(::mkfifo(path("fifo.bvh").toLocal8Bit().constData(), 0600), 0);
        QVERIFY(QFile::link("/dev/zero", path("zero.bvh")));
        QVERIFY(QFile::link("/proc/self/status", path("status.bvh")));
        QVERIFY(QDir().mkpath(path("folder.json")));
        QFile empty(path("empty.bvh"));
        QVERIFY(empty.open(QIODevice::WriteOnly));
    }

    void refusedQuickly_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");  // in stderr

        const QString out = path("out.bvh");
        const QString notRegular = ": is not a regular file (a pipe, a device or a folder)";
        const QString scriptNotRegular = ": it is not a regular file (a pipe, a device or a folder)";
        QTest::newRow("a pipe as the script") << QStringList{"apply", walk(), "--script", path("fifo.json"), "-o", out}
                                              << 74 << path("fifo.json") + scriptNotRegular;
        QTest::newRow("/dev/zero as the script")
            << QStringList{"apply", walk(), "--script", "/dev/zero", "-o", out} << 74 << "/dev/zero" + scriptNotRegular;
        QTest::newRow("a folder as the script")
            << QStringList{"apply", walk(), "--script", path("folder.json"), "-o", out} << 74
            << path("folder.json") + scriptNotRegular;
        QTest::newRow("a pipe as the clip to edit")
            << QStringList{"apply", path("fifo.bvh"), "--op", kOperation, "-o", out} << 74
            << path("fifo.bvh") + notRegular;
        // (apply takes a clip by its extension first, so /dev/zero itself
        // is a usage error before anything is opened.)
        QTest::newRow("a link to /dev/zero as the clip to edit")
            << QStringList{"apply", path("zero.bvh"), "--op", kOperation, "-o", out} << 74
            << path("zero.bvh") + notRegular;
        QTest::newRow("/dev/zero as a clip") << QStringList{"info", "/dev/zero"} << 74 << "/dev/zero" + notRegular;
        QTest::newRow("a link to /dev/zero as a clip")
            << QStringList{"info", path("zero.bvh")} << 74 << path("zero.bvh") + notRegular;
        QTest::newRow("a pipe as a clip")
            << QStringList{"info", path("fifo.bvh")} << 74 << path("fifo.bvh") + notRegular;
        QTest::newRow("an empty clip") << QStringList{"info", path("empty.bvh")} << 65
                                       << path("empty.bvh") + ": the file is empty";
        QTest::newRow("a link to /proc as a clip")
            << QStringList{"info", path("status.bvh")} << 65 << path("status.bvh") + ": the file is empty";
    }

    void refusedQuickly()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        QElapsedTimer clock;
        clock.start();
        const test::CliRun run = test::runCli(args, QProcessEnvironment::systemEnvironment(), kTimeoutMs);
        QVERIFY2(run.exitCode != -1, "kinema-cli did not finish within 20 s");
        QCOMPARE(run.exitCode, exitCode);
        QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
        QVERIFY(!QFile::exists(path("out.bvh")));
        qInfo("refused in %lld ms", static_cast<long long>(clock.elapsed()));
    }

private:
    QString path(const char* name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestSpecialFiles)
#include "test_specialfiles.moc"
