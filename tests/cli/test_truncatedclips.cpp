// kinema-cli on a BVH file cut short and on one whose header undercounts, made
// at test time from a shipped clip: every command that reads a clip refuses
// the cut file unless --allow-truncated, and then says on stderr how many
// frames it kept; an undercounting header reads whole with a warning.

#include "clirun.h"

#include <testdata.h>

#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = kinema::test::CliRun;

constexpr int kComplete = 208;
constexpr int kDeclared = 599;  // walk_cmu_05_01.bvh

QByteArray walkText()
{
    QFile file(QString::fromStdString(kinema::test::mocapPath("walk_cmu_05_01.bvh")));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

qsizetype frameStart(const QByteArray& text, int frame)
{
    qsizetype p = text.indexOf('\n', text.indexOf("Frame Time:")) + 1;
    for (int f = 0; f < frame; ++f)
        p = text.indexOf('\n', p) + 1;
    return p;
}

// Cut after kComplete frames and half of the next line.
QByteArray truncatedWalk()
{
    const QByteArray text = walkText();
    const qsizetype cut = frameStart(text, kComplete);
    return text.left(cut + (frameStart(text, kComplete + 1) - cut) / 2);
}

QByteArray undercountingWalk(int declared)
{
    return walkText().replace("Frames: 599", "Frames: " + QByteArray::number(declared));
}

bool write(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

}  // namespace

class TestTruncatedClips : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void everyClipCommand_data();
    void everyClipCommand();
    void convertKeepsTheCompleteFrames();
    void treeClipsFollowTheSwitch();
    void undercountingHeaderReadsWholeWithAWarning();

private:
    QTemporaryDir m_folder;
    QString m_cut;
};

void TestTruncatedClips::initTestCase()
{
    QVERIFY(m_folder.isValid());
    m_cut = m_folder.filePath(QStringLiteral("cut.bvh"));
    QVERIFY(write(m_cut, truncatedWalk()));
}

void TestTruncatedClips::everyClipCommand_data()
{
    QTest::addColumn<QStringList>("args");  // FILE stands for the cut clip, OUT for an output path
    QTest::newRow("info") << QStringList{"info", "FILE", "--json"};
    QTest::newRow("convert") << QStringList{"convert", "FILE", "OUT.bvh"};
    QTest::newRow("keyposes") << QStringList{"keyposes", "FILE", "--count", "6", "--json"};
    QTest::newRow("similar") << QStringList{"similar", "FILE", "--frame", "20", "--json"};
    QTest::newRow("intervals") << QStringList{"intervals", "FILE", "--from", "20", "--to", "60", "--json"};
    QTest::newRow("period") << QStringList{"period", "FILE", "--from", "0", "--to", "200", "--json"};
    QTest::newRow("timewarp") << QStringList{"timewarp", "FILE", "0", "100", "FILE", "50", "150", "--json"};
    QTest::newRow("posetree embed") << QStringList{"posetree", "embed", "FILE", "--layout", "pca2", "-o",
                                                   "OUT.kptree.json", "--json"};
}

void TestTruncatedClips::everyClipCommand()
{
    QFETCH(QStringList, args);
    QStringList filled;
    for (const QString& arg : args) {
        if (arg == QLatin1String("FILE"))
            filled << m_cut;
        else if (arg.startsWith(QLatin1String("OUT")))
            filled << m_folder.filePath(QString(arg).replace(QLatin1String("OUT"), QTest::currentDataTag()));
        else
            filled << arg;
    }

    const Run refused = kinema::test::runCli(filled);
    QCOMPARE(refused.exitCode, 65);
    const QString said = QString::fromUtf8(refused.err);
    QVERIFY2(said.contains(QStringLiteral("cut.bvh:%1: the file ends after %2 of the %3 frames")
                               .arg(188 + kComplete)
                               .arg(kComplete)
                               .arg(kDeclared)),
             qPrintable(said));
    QVERIFY2(said.contains(QStringLiteral("--allow-truncated reads its %1 complete frames").arg(kComplete)),
             qPrintable(said));

    const Run read = kinema::test::runCli(filled << QStringLiteral("--allow-truncated"));
    QVERIFY2(read.exitCode == 0, read.err.constData());
    const QString warned = QString::fromUtf8(read.err);
    QVERIFY2(warned.contains(QStringLiteral("kinema-cli: warning: ")), qPrintable(warned));
    QVERIFY2(warned.contains(QStringLiteral("the %1 complete frames were read").arg(kComplete)), qPrintable(warned));
    if (args.first() == QLatin1String("info"))
        QCOMPARE(read.json().value(QStringLiteral("frames")).toInt(), kComplete);
}

void TestTruncatedClips::convertKeepsTheCompleteFrames()
{
    const QString out = m_folder.filePath(QStringLiteral("kept.bvh"));
    const Run run = kinema::test::runCli({"convert", m_cut, out, "--allow-truncated"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const kinema::Motion kept = kinema::BvhReader::readFile(out.toStdString());
    const kinema::Motion full = kinema::test::loadClip("walk_cmu_05_01.bvh");
    QCOMPARE(kept.frameCount(), kComplete);
    for (int f : {0, kComplete / 2, kComplete - 1}) {
        for (int j = 0; j < full.jointCount(); ++j)
            QVERIFY(kept.rotation(f, j).angularDistance(full.rotation(f, j)) < 1e-5);
    }
}

void TestTruncatedClips::treeClipsFollowTheSwitch()
{
    // A tree made from the cut clip reads it again for every later command.
    const QString tree = m_folder.filePath(QStringLiteral("cut.kptree.json"));
    Run run = kinema::test::runCli({"posetree", "embed", m_cut, "--layout", "pca2", "-o", tree, "--allow-truncated"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    run = kinema::test::runCli({"posetree", "info", tree, "--json"});
    QCOMPARE(run.exitCode, 65);
    QVERIFY2(run.err.contains("--allow-truncated"), run.err.constData());
    run = kinema::test::runCli({"posetree", "info", tree, "--json", "--allow-truncated"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QVERIFY2(run.err.contains("complete frames were read"), run.err.constData());
}

void TestTruncatedClips::undercountingHeaderReadsWholeWithAWarning()
{
    for (const int declared : {598, 100, 0}) {
        const QString path = m_folder.filePath(QStringLiteral("undercount%1.bvh").arg(declared));
        QVERIFY(write(path, undercountingWalk(declared)));
        const Run run = kinema::test::runCli({"info", path, "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json().value(QStringLiteral("frames")).toInt(), kDeclared);
        const QString warned = QString::fromUtf8(run.err);
        QVERIFY2(warned.contains(QStringLiteral("warning: %1:186: Frames: on line 186 says %2, but the file holds "
                                                "599 complete frame lines")
                                     .arg(path)
                                     .arg(declared)),
                 qPrintable(warned));
    }
}

QTEST_GUILESS_MAIN(TestTruncatedClips)
#include "test_truncatedclips.moc"
