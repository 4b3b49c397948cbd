// kinema-cli posetree as a user runs it: a real process, real files, exit
// codes and JSON.

#include <formats/bvhreader.h>

#include "clirun.h"

#include <testdata.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = kinema::test::CliRun;

Run kinemaCli(const QStringList& args)
{
    return kinema::test::runCli(QStringList{"posetree"} + args);
}

QString clip(const char* name)
{
    return QString::fromStdString(kinema::test::mocapPath(name));
}

const char* const kRun = "run_cmu_02_03_iclone.bvh";
const char* const kWalk = "walk_cmu_05_01.bvh";

}  // namespace

class TestPoseTreeCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void embedAndInfo_data();
    void embedAndInfo();
    void embedRangePlaysTheClip();
    void keyframe();
    void editBranchesAndPlay();
    void split();
    void suggest();
    void usageErrors_data();
    void usageErrors();
    void badInput();
    void ioErrors();

private:
    QString path(const char* name) const { return m_dir.filePath(QString::fromUtf8(name)); }
    QTemporaryDir m_dir;
    QString m_runTree;   // the run embedded, pca2
    QString m_walkTree;  // frames 100..259 of the walk embedded, pca3
};

void TestPoseTreeCommand::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_runTree = path("run.kptree.json");
    Run run = kinemaCli({"embed", clip(kRun), "--layout", "pca2", "-o", m_runTree});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    m_walkTree = path("walk.kptree.json");
    run = kinemaCli({"embed", clip(kWalk), "--layout", "pca3", "--from", "100", "--to", "259", "-o", m_walkTree});
    QVERIFY2(run.exitCode == 0, run.err.constData());
}

void TestPoseTreeCommand::embedAndInfo_data()
{
    QTest::addColumn<QString>("layout");
    QTest::addColumn<int>("dims");
    QTest::newRow("pca2") << "pca2" << 2;
    QTest::newRow("pca3") << "pca3" << 3;
    QTest::newRow("joint") << "joint:CC_Base_L_Foot" << 3;
}

void TestPoseTreeCommand::embedAndInfo()
{
    QFETCH(QString, layout);
    QFETCH(int, dims);
    const QString tree = path("embed.kptree.json");
    Run run = kinemaCli({"embed", clip(kRun), "--layout", layout, "-o", tree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["frames"].toInt(), 86);
    QCOMPARE(run.json()["dims"].toInt(), dims);
    run = kinemaCli({"info", tree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonArray nodes = run.json()["nodes"].toArray();
    QCOMPARE(nodes.size(), 1);
    const QJsonObject node = nodes[0].toObject();
    QVERIFY(node["parent"].isNull());
    QCOMPARE(node["dims"].toInt(), dims);
    QVERIFY(node["branches"].toArray().isEmpty());
    const QJsonArray targets = node["targets"].toArray();
    QCOMPARE(targets.size(), 86);
    for (int i = 0; i < targets.size(); ++i) {
        const QJsonObject t = targets[i].toObject();
        QCOMPARE(t["at"].toArray().size(), dims);
        QCOMPARE(t["frame"].toInt(), i);
        QVERIFY(t["child"].isNull());
    }
}

void TestPoseTreeCommand::embedRangePlaysTheClip()
{
    const QString out = path("walk-played.bvh");
    const Run run = kinemaCli({"play", m_walkTree, "-o", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["frames"].toInt(), 160);
    const kinema::Motion played = kinema::BvhReader::readFile(out.toStdString());
    const kinema::Motion original = kinema::test::loadClip(kWalk);
    QCOMPARE(played.frameCount(), 160);
    for (int f = 0; f < 160; f += 7)
        for (int j = 0; j < original.jointCount(); ++j)
            QVERIFY(played.rotation(f, j).angularDistance(original.rotation(100 + f, j)) < 1e-4);
}

void TestPoseTreeCommand::keyframe()
{
    const QString tree = path("keys.kptree.json");
    Run run = kinemaCli(
        {"keyframe", clip(kRun), "--keys", "simplify", "--ratio", "0.1", "--projection", "mds", "-o", tree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonArray keys = run.json()["keys"].toArray();
    QCOMPARE(keys.size(), 9);  // round(0.1 x 86)
    QVERIFY(run.json()["error"].toObject()["mean"].toDouble() > 0.0);
    QVERIFY(run.json()["slerpError"].toObject()["mean"].toDouble() > 0.0);
    run = kinemaCli({"info", tree, "--json"});
    const QJsonObject node = run.json()["nodes"].toArray()[0].toObject();
    QCOMPARE(node["dims"].toInt(), 2);
    QCOMPARE(node["targets"].toArray().size(), 9);
    run = kinemaCli({"play", tree, "-o", path("keys.bvh")});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(kinema::BvhReader::readFile(path("keys.bvh").toStdString()).frameCount(), 86);
    for (const char* projection : {"force", "lamp", "pca"}) {
        run = kinemaCli({"keyframe", clip(kRun), "--keys", "features", "--projection", projection, "-o", tree});
        QVERIFY2(run.exitCode == 0, run.err.constData());
    }
}

void TestPoseTreeCommand::editBranchesAndPlay()
{
    const QString edited = path("walk-edited.kptree.json");
    Run run =
        kinemaCli({"edit", m_walkTree, "--node", "0", "--mode", "interpolate", "--from", "40", "--to", "90", "--frame",
                   "60", "--pose", clip(kWalk) + ":450", "--branch", "other-step", "-o", edited, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["branch"].toString(), QString("other-step"));
    QCOMPARE(run.json()["newTargets"].toInt(), 1);
    QCOMPARE(run.json()["at"].toArray().size(), 3);
    // A second edit on the edited tree, at a given place, by displacement.
    const QString twice = path("walk-twice.kptree.json");
    run = kinemaCli({"edit", edited,        "--node",   "0",         "--mode", "displace", "--from",
                     "100",  "--to",        "150",      "--frame",   "120",    "--pose",   clip(kWalk) + ":300",
                     "--at", "0.1,0.2,0.3", "--branch", "displaced", "-o",     twice,      "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const int displacedTargets = run.json()["newTargets"].toInt();
    QVERIFY(displacedTargets > 10);
    run = kinemaCli({"info", twice, "--json"});
    const QJsonObject node = run.json()["nodes"].toArray()[0].toObject();
    QCOMPARE(node["branches"].toArray(), (QJsonArray{"other-step", "displaced"}));
    int handMade = 0;
    for (const auto& t : node["targets"].toArray())
        handMade += t.toObject()["frame"].isNull() ? 1 : 0;
    QCOMPARE(handMade, 1 + displacedTargets);

    const QString out = path("branch.bvh");
    run = kinemaCli({"play", twice, "--node", "0", "--branch", "displaced", "-o", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const kinema::Motion branch = kinema::BvhReader::readFile(out.toStdString());
    const kinema::Motion original = kinema::test::loadClip(kWalk);
    QCOMPARE(branch.frameCount(), 160);
    // Frame 120 has frame 300's rotations; frame 20 is untouched.
    for (int j = 1; j < original.jointCount(); ++j) {
        QVERIFY(branch.rotation(120, j).angularDistance(original.rotation(300, j)) < 1e-4);
        QVERIFY(branch.rotation(20, j).angularDistance(original.rotation(120, j)) < 1e-4);
    }
    // The same branch name twice is refused.
    run = kinemaCli({"edit", twice, "--node", "0", "--mode", "displace", "--from", "10", "--to", "20", "--frame", "15",
                     "--pose", clip(kWalk) + ":300", "--branch", "displaced", "-o", path("x.kptree.json")});
    QCOMPARE(run.exitCode, 65);
    QVERIFY(run.err.contains("displaced"));
}

void TestPoseTreeCommand::split()
{
    const QString out = path("split.kptree.json");
    Run run = kinemaCli({"split", m_runTree, "--node", "0", "--k", "3", "-o", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["children"].toArray().size(), 3);
    run = kinemaCli({"info", out, "--json"});
    const QJsonArray nodes = run.json()["nodes"].toArray();
    QCOMPARE(nodes.size(), 4);
    int moved = 0;
    for (int i = 1; i < 4; ++i) {
        QCOMPARE(nodes[i].toObject()["parent"].toInt(), nodes[0].toObject()["id"].toInt());
        moved += nodes[i].toObject()["targets"].toArray().size();
    }
    QCOMPARE(moved, 86);
}

void TestPoseTreeCommand::suggest()
{
    Run run = kinemaCli({"suggest", m_runTree, "--node", "0", "--pose", clip(kRun) + ":40", "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["at"].toArray().size(), 2);
    QVERIFY(run.json()["error"].toDouble() < 1e-9);  // its own frame: that target
    run = kinemaCli({"suggest", m_runTree, "--node", "0", "--pose", clip(kRun) + ":40"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("error"));
}

void TestPoseTreeCommand::usageErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QString run = clip(kRun);
    QTest::newRow("no subcommand") << QStringList{} << "missing the posetree command";
    QTest::newRow("unknown subcommand") << QStringList{"grow"} << "unknown posetree command";
    QTest::newRow("no output") << QStringList{"embed", run} << "-o";
    QTest::newRow("bad layout") << QStringList{"embed", run, "--layout", "pca4", "-o", "x"} << "--layout";
    QTest::newRow("unknown joint") << QStringList{"embed", run, "--layout", "joint:Tail", "-o", "x"} << "Tail";
    QTest::newRow("range outside") << QStringList{"embed", run, "--from", "0", "--to", "86", "-o", "x"} << "--to";
    QTest::newRow("bad keys") << QStringList{"keyframe", run, "--keys", "random", "-o", "x"} << "--keys";
    QTest::newRow("bad projection") << QStringList{"keyframe", run, "--projection", "tsne", "-o", "x"}
                                    << "--projection";
    QTest::newRow("bad ratio") << QStringList{"keyframe", run, "--ratio", "2", "-o", "x"} << "--ratio";
    QTest::newRow("typo option") << QStringList{"keyframe", run, "--projektion", "mds", "-o", "x"} << "projektion";
}

void TestPoseTreeCommand::usageErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run run = kinemaCli(args);
    QCOMPARE(run.exitCode, 64);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
}

void TestPoseTreeCommand::badInput()
{
    // Usage errors that need a tree.
    Run run = kinemaCli({"play", m_runTree, "--node", "7", "-o", path("p.bvh")});
    QCOMPARE(run.exitCode, 64);
    QVERIFY(run.err.contains("--node 7"));
    run = kinemaCli({"play", m_runTree, "--branch", "nope", "-o", path("p.bvh")});
    QCOMPARE(run.exitCode, 64);
    run = kinemaCli({"suggest", m_runTree, "--pose", clip(kRun)});
    QCOMPARE(run.exitCode, 64);
    run = kinemaCli({"suggest", m_runTree, "--pose", clip(kRun) + ":999"});
    QCOMPARE(run.exitCode, 64);
    run = kinemaCli({"edit", m_walkTree, "--mode", "displace", "--from", "10", "--to", "20", "--frame", "15", "--pose",
                     clip(kWalk) + ":3", "--at", "1,2", "--branch", "b", "-o", path("e.kptree.json")});
    QCOMPARE(run.exitCode, 64);
    QVERIFY(run.err.contains("--at"));
    run = kinemaCli({"edit", m_walkTree, "--mode", "bend", "--from", "10", "--to", "20", "--frame", "15", "--pose",
                     clip(kWalk) + ":3", "--branch", "b", "-o", path("e.kptree.json")});
    QCOMPARE(run.exitCode, 64);
    run = kinemaCli({"split", m_runTree, "--k", "0", "-o", path("s.kptree.json")});
    QCOMPARE(run.exitCode, 64);

    // Data errors: a pose of another skeleton, a file that is not a tree.
    run = kinemaCli({"suggest", m_runTree, "--pose", clip(kWalk) + ":3"});
    QCOMPARE(run.exitCode, 65);
    QVERIFY(run.err.contains("skeleton"));
    QFile garbage(path("garbage.kptree.json"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("{\"format\": \"kinema-posetree\", \"version\": 1, \"nodes\": [");
    garbage.close();
    run = kinemaCli({"info", garbage.fileName(), "--json"});
    QCOMPARE(run.exitCode, 65);
    QVERIFY(run.err.contains("garbage.kptree.json"));
    QVERIFY(run.out.isEmpty());
}

void TestPoseTreeCommand::ioErrors()
{
    Run run = kinemaCli({"info", path("missing.kptree.json")});
    QCOMPARE(run.exitCode, 74);
    run = kinemaCli({"embed", path("missing.bvh"), "-o", path("x.kptree.json")});
    QCOMPARE(run.exitCode, 74);
    run = kinemaCli({"embed", clip(kRun), "-o", path("no/such/dir/x.kptree.json")});
    QCOMPARE(run.exitCode, 74);
    run = kinemaCli({"play", m_runTree, "-o", path("no/such/dir/x.bvh")});
    QCOMPARE(run.exitCode, 74);
}

QTEST_GUILESS_MAIN(TestPoseTreeCommand)
#include "test_posetreecommand.moc"
