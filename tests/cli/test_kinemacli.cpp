// kinema-cli as a user runs it: a real process, real files, exit codes and JSON.

#include "clirun.h"

#include <testdata.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {

using Run = kinema::test::CliRun;

Run kinemaCli(const QStringList& args)
{
    return kinema::test::runCli(args);
}

QString clip(const char* name)
{
    return QString::fromStdString(kinema::test::mocapPath(name));
}

QList<int> toInts(const QJsonArray& array)
{
    QList<int> out;
    for (const auto& v : array)
        out.append(v.toInt());
    return out;
}

}  // namespace

class TestKinemaCli : public QObject {
    Q_OBJECT

private slots:
    void info_data();
    void info();
    void usageErrors_data();
    void usageErrors();
    void badInputNamesFileAndLine();
    void ioErrors();
    void roleMapOverridesRoles();
    void convertRoundTrip_data();
    void convertRoundTrip();
    void keyPosesHonourRatioAndCount_data();
    void keyPosesHonourRatioAndCount();
    void keyPosesTolerance();
    void simplifyBeatsUniform();
    void similarKeyPoses();
    void intervalsOnWalk();
    void periodOfWalk();
    void timeWarpTwoWalks();
};

void TestKinemaCli::info_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("endSites");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("channels");
    QTest::addColumn<QString>("root");
    QTest::addColumn<double>("frameTime");
    QTest::newRow("walk") << clip("walk_cmu_05_01.bvh") << 31 << 7 << 599 << 96 << "Hips" << 0.0083333;
    QTest::newRow("run iclone") << clip("run_cmu_02_03_iclone.bvh") << 101 << 41 << 86 << 306 << "RL_BoneRoot"
                                << 0.016667;
    QTest::newRow("3dsmax") << clip("walk_cmu_131_01_3dsmax.bvh") << 31 << 7 << 994 << 96 << "Hips" << 0.0083333;
    QTest::newRow("makehuman") << clip("runleap_cmu_49_04_makehuman.bvh") << 165 << 47 << 252 << 498 << "hip" << 0.04;
    QTest::newRow("punch") << clip("punch_cmu_02_05_iclone.bvh") << 100 << 41 << 927 << 303 << "CC_Base_Hip"
                           << 0.016667;
}

void TestKinemaCli::info()
{
    QFETCH(QString, file);
    const Run run = kinemaCli({"info", file, "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QCOMPARE(o["format"].toString(), QString("bvh"));
    QTEST(o["joints"].toInt(), "joints");
    QTEST(o["endSites"].toInt(), "endSites");
    QTEST(o["frames"].toInt(), "frames");
    QTEST(o["channels"].toInt(), "channels");
    QTEST(o["root"].toString(), "root");
    QFETCH(double, frameTime);
    QVERIFY(std::abs(o["frameTime"].toDouble() - frameTime) < 1e-6);
    QCOMPARE(o["jointNames"].toArray().size(), o["joints"].toInt());
    QVERIFY(o["height"].toDouble() > 0.0);

    const Run text = kinemaCli({"info", file});
    QCOMPARE(text.exitCode, 0);
    QVERIFY(text.out.contains("frames"));
}

void TestKinemaCli::usageErrors_data()
{
    const QString walk = clip("walk_cmu_05_01.bvh");
    QTest::addColumn<QStringList>("args");
    QTest::newRow("no command") << QStringList{};
    QTest::newRow("unknown command") << QStringList{"frobnicate"};
    QTest::newRow("unknown option") << QStringList{"info", walk, "--colour"};
    QTest::newRow("missing file argument") << QStringList{"info"};
    QTest::newRow("extra argument") << QStringList{"info", walk, walk};
    QTest::newRow("ratio and count") << QStringList{"keyposes", walk, "--ratio", "0.1", "--count", "5"};
    QTest::newRow("bad method") << QStringList{"keyposes", walk, "--method", "magic"};
    QTest::newRow("ratio not a number") << QStringList{"keyposes", walk, "--ratio", "lots"};
    QTest::newRow("ratio out of range") << QStringList{"keyposes", walk, "--ratio", "1.5"};
    QTest::newRow("frame outside clip") << QStringList{"similar", walk, "--frame", "599"};
    QTest::newRow("frame missing") << QStringList{"similar", walk};
    QTest::newRow("interval reversed") << QStringList{"period", walk, "--from", "300", "--to", "100"};
    QTest::newRow("unknown part") << QStringList{"period", walk, "--from", "1", "--to", "500", "--part", "tail"};
    QTest::newRow("timewarp arguments") << QStringList{"timewarp", walk, "0", "10"};
    QTest::newRow("unknown output format") << QStringList{"convert", walk, "out.xyz"};
}

void TestKinemaCli::usageErrors()
{
    QFETCH(QStringList, args);
    const Run run = kinemaCli(args);
    QCOMPARE(run.exitCode, 64);
    QVERIFY(!run.err.isEmpty());
    QVERIFY(run.out.isEmpty());
}

void TestKinemaCli::badInputNamesFileAndLine()
{
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.bvh");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n");
    file.close();
    const Run run = kinemaCli({"info", path});
    QCOMPARE(run.exitCode, 65);
    QVERIFY2(run.err.contains("broken.bvh:4"), run.err.constData());
}

void TestKinemaCli::ioErrors()
{
    const Run missing = kinemaCli({"info", "/nonexistent/walk.bvh"});
    QCOMPARE(missing.exitCode, 74);
    QVERIFY(missing.err.contains("/nonexistent/walk.bvh"));
    const Run unwritable = kinemaCli({"convert", clip("walk_cmu_05_01.bvh"), "/nonexistent/dir/out.bvh"});
    QCOMPARE(unwritable.exitCode, 74);
}

void TestKinemaCli::roleMapOverridesRoles()
{
    QTemporaryDir dir;
    auto writeMap = [&](const char* name, const QByteArray& json) {
        QFile file(dir.filePath(name));
        file.open(QIODevice::WriteOnly);
        file.write(json);
        return file.fileName();
    };
    const QString good = writeMap("good.json", R"({"left-hand": "LeftFingerBase"})");
    const Run run = kinemaCli({"info", clip("walk_cmu_05_01.bvh"), "--roles", good});
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.out.contains("left-hand=LeftFingerBase"), run.out.constData());

    const QString missingJoint = writeMap("missing.json", R"({"left-hand": "LeftClaw"})");
    const Run bad = kinemaCli({"info", clip("walk_cmu_05_01.bvh"), "--roles", missingJoint});
    QCOMPARE(bad.exitCode, 65);
    QVERIFY(bad.err.contains("missing.json"));
    QVERIFY(bad.err.contains("LeftClaw"));
}

void TestKinemaCli::convertRoundTrip_data()
{
    QTest::addColumn<QString>("extension");
    QTest::newRow("bvh") << "bvh";
    QTest::newRow("glb") << "glb";
    QTest::newRow("gltf") << "gltf";
}

void TestKinemaCli::convertRoundTrip()
{
    QFETCH(QString, extension);
    QTemporaryDir dir;
    const QString converted = dir.filePath("walk." + extension);
    const QString back = dir.filePath("back.bvh");
    QCOMPARE(kinemaCli({"convert", clip("walk_cmu_05_01.bvh"), converted}).exitCode, 0);
    QCOMPARE(kinemaCli({"convert", converted, back}).exitCode, 0);
    const QJsonObject original = kinemaCli({"info", clip("walk_cmu_05_01.bvh"), "--json"}).json();
    const QJsonObject info = kinemaCli({"info", back, "--json"}).json();
    QCOMPARE(info["frames"].toInt(), original["frames"].toInt());
    QCOMPARE(info["joints"].toInt(), original["joints"].toInt());
    QVERIFY(std::abs(info["height"].toDouble() - original["height"].toDouble()) < 1e-3 * original["height"].toDouble());
}

void TestKinemaCli::keyPosesHonourRatioAndCount_data()
{
    QTest::addColumn<QString>("method");
    QTest::addColumn<QStringList>("amount");
    QTest::addColumn<int>("expected");
    for (const char* method : {"features", "simplify", "cluster"}) {
        QTest::addRow("%s ratio 5%%", method) << method << QStringList{"--ratio", "0.05"} << 30;  // round(29.95)
        QTest::addRow("%s count 12", method) << method << QStringList{"--count", "12"} << 12;
        QTest::addRow("%s tiny ratio", method) << method << QStringList{"--ratio", "0.0001"} << 2;
    }
}

void TestKinemaCli::keyPosesHonourRatioAndCount()
{
    QFETCH(QString, method);
    QFETCH(QStringList, amount);
    const Run run =
        kinemaCli(QStringList{"keyposes", clip("walk_cmu_05_01.bvh"), "--method", method, "--json"} + amount);
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QCOMPARE(o["method"].toString(), method);
    const QList<int> frames = toInts(o["frames"].toArray());
    QTEST(int(frames.size()), "expected");
    QCOMPARE(frames.front(), 0);
    QCOMPARE(frames.back(), 598);
    QVERIFY(std::is_sorted(frames.begin(), frames.end()));
    QVERIFY(std::adjacent_find(frames.begin(), frames.end()) == frames.end());
    const QJsonObject error = o["error"].toObject();
    QVERIFY(error["mean"].toDouble() >= 0.0);
    QVERIFY(error["max"].toDouble() >= error["mean"].toDouble());
}

void TestKinemaCli::keyPosesTolerance()
{
    const Run run =
        kinemaCli({"keyposes", clip("walk_cmu_05_01.bvh"), "--method", "simplify", "--tolerance", "3", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QVERIFY(o["error"].toObject()["max"].toDouble() <= 3.0);
    QVERIFY(o["frames"].toArray().size() < 599);
}

void TestKinemaCli::simplifyBeatsUniform()
{
    for (const char* name : {"walk_cmu_05_01.bvh", "dance_cmu_05_02.bvh", "punch_cmu_02_05_iclone.bvh"}) {
        const QJsonObject simplify =
            kinemaCli({"keyposes", clip(name), "--method", "simplify", "--ratio", "0.05", "--json"}).json();
        const QJsonObject uniform =
            kinemaCli({"keyposes", clip(name), "--method", "uniform", "--ratio", "0.05", "--json"}).json();
        QCOMPARE(simplify["frames"].toArray().size(), uniform["frames"].toArray().size());
        const QJsonObject s = simplify["error"].toObject();
        const QJsonObject u = uniform["error"].toObject();
        QVERIFY2(s["mean"].toDouble() <= u["mean"].toDouble(), name);
        QVERIFY2(s["max"].toDouble() <= u["max"].toDouble(), name);
    }
}

void TestKinemaCli::similarKeyPoses()
{
    // The walk's gait cycle is about 144 frames: a key pose in mid-walk has a
    // similar key pose about one cycle before or after it.
    const Run run = kinemaCli({"similar", clip("walk_cmu_05_01.bvh"), "--frame", "141", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QCOMPARE(o["frame"].toInt(), 141);
    QCOMPARE(o["threshold"].toDouble(), 0.7);
    const QJsonArray similar = o["similar"].toArray();
    QVERIFY2(!similar.isEmpty(), run.out.constData());
    bool oneCycleAway = false;
    for (const auto& v : similar) {
        const int frame = v.toObject()["frame"].toInt();
        QVERIFY(v.toObject()["similarity"].toDouble() >= 0.7);
        QVERIFY(frame != 141);
        QVERIFY(o["keyPoses"].toArray().contains(frame));
        oneCycleAway = oneCycleAway || std::abs(std::abs(frame - 141) - 144) <= 25;
    }
    QVERIFY2(oneCycleAway, run.out.constData());
}

void TestKinemaCli::intervalsOnWalk()
{
    // One gait cycle selected; the walker is still speeding up in the first
    // cycle, so its poses correlate with the later ones only at about 0.5.
    const Run run = kinemaCli(
        {"intervals", clip("walk_cmu_05_01.bvh"), "--from", "108", "--to", "259", "--threshold", "0.5", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    const int selectionFrom = o["selection"].toObject()["from"].toInt();
    const int selectionTo = o["selection"].toObject()["to"].toInt();
    QVERIFY(selectionFrom <= 108 + 20 && selectionTo >= 259 - 20);
    const QJsonArray intervals = o["intervals"].toArray();
    QVERIFY2(intervals.size() >= 1, run.out.constData());
    int previousEnd = -1;
    for (const auto& v : intervals) {
        const int from = v.toObject()["from"].toInt();
        const int to = v.toObject()["to"].toInt();
        QVERIFY(from >= previousEnd);
        QVERIFY(to > from);
        QVERIFY(to <= selectionFrom || from >= selectionTo);
        previousEnd = to;
    }
}

void TestKinemaCli::periodOfWalk()
{
    const Run run = kinemaCli(
        {"period", clip("walk_cmu_05_01.bvh"), "--from", "1", "--to", "598", "--part", "lower-body", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QVERIFY2(o["period"].isDouble(), run.out.constData());
    QVERIFY2(o["period"].toDouble() > 100 && o["period"].toDouble() < 160, run.out.constData());
    QVERIFY(o["confidence"].toDouble() > 0.5);
}

void TestKinemaCli::timeWarpTwoWalks()
{
    const Run run = kinemaCli({"timewarp", clip("walk_cmu_05_01.bvh"), "100", "300", clip("walk_cmu_131_01_3dsmax.bvh"),
                               "400", "650", "--band", "80", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    const QJsonArray path = o["path"].toArray();
    QVERIFY(path.size() >= 251);
    QCOMPARE(path.first().toArray()[0].toInt(), 100);
    QCOMPARE(path.first().toArray()[1].toInt(), 400);
    QCOMPARE(path.last().toArray()[0].toInt(), 300);
    QCOMPARE(path.last().toArray()[1].toInt(), 650);
    const QJsonArray warp = o["warp"].toArray();
    QCOMPARE(warp.size(), 251);
    for (int i = 1; i < warp.size(); ++i)
        QVERIFY(warp[i].toDouble() >= warp[i - 1].toDouble());
}

QTEST_GUILESS_MAIN(TestKinemaCli)
#include "test_kinemacli.moc"
