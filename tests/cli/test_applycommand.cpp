// kinema-cli apply and plugins as a user runs them: the real binary, real
// plugins (the test plugins of tests/editing/plugins, found through
// $KINEMA_PLUGIN_PATH), real files, exit codes and messages.

#include "clirun.h"

#include <testdata.h>

#include <testpaths.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>

using namespace kinema;

namespace {

const QString kTestPlugins = kinema::test::binaryFile("tests/plugins-test");
const QString kIncompatiblePlugins = kinema::test::incompatiblePluginDir();

using Run = test::CliRun;

// Runs kinema-cli with only the test plugin folders on $KINEMA_PLUGIN_PATH and
// a private data folder, so a user's own plugins never take part.
Run kinemaCli(const QStringList& args, const QString& pluginPath = kTestPlugins)
{
    static QTemporaryDir dataHome;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("KINEMA_PLUGIN_PATH", pluginPath);
    env.insert("XDG_DATA_HOME", dataHome.path());
    return test::runCli(args, env);
}

QString walk()
{
    return QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"));
}

QString jsonText(const QJsonObject& object)
{
    return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

// test-rotate by `degrees` about one axis (0 x, 1 y, 2 z).
QJsonObject rotate(const char* joint, int first, int last, double degrees, int axis = 2)
{
    const double half = degrees * M_PI / 360.0;
    QJsonArray q{std::cos(half), 0.0, 0.0, 0.0};
    q[1 + axis] = std::sin(half);
    return QJsonObject{
        {"technique", "test-rotate"}, {"joint", joint}, {"quaternion", q}, {"first", first}, {"last", last}};
}

Eigen::Quaterniond quaternionOf(const QJsonObject& op)
{
    const QJsonArray q = op["quaternion"].toArray();
    return Eigen::Quaterniond(q[0].toDouble(), q[1].toDouble(), q[2].toDouble(), q[3].toDouble()).normalized();
}

Motion read(const QString& path)
{
    return BvhReader::readFile(path.toStdString());
}

bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

// The joints whose rotation differs anywhere between two clips of one skeleton.
QStringList changedJoints(const Motion& a, const Motion& b)
{
    QStringList names;
    for (int j = 0; j < a.jointCount(); ++j) {
        for (int f = 0; f < a.frameCount(); ++f) {
            if (!sameBits(a.rotation(f, j), b.rotation(f, j))) {
                names << QString::fromStdString(a.skeleton().joint(j).name);
                break;
            }
        }
    }
    return names;
}

QString writeFile(const QTemporaryDir& dir, const char* name, const QByteArray& text)
{
    QFile file(dir.filePath(name));
    if (!file.open(QIODevice::WriteOnly))
        return {};
    file.write(text);
    return file.fileName();
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

class TestApplyCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void appliesOneOperation();
    void appliesOperationsInOrder();
    void scriptEqualsOps();
    void jsonSummary();
    void shortAndLongOutputOption();
    void errors_data();
    void errors();
    void failedOperationWritesNothing();
    void refusedPluginsOnlyWithVerbose();
    void refusedPluginOfNeededTechnique();
    void pluginsCommand();
    void pluginsCommandJson();
    void helpMentionsApply();
    void posePropagationChangesOnlyTheEditedJoint();

private:
    QTemporaryDir m_dir;
    QString m_reference;  // the walk through read and write, unedited
    Motion m_referenceMotion;
};

void TestApplyCommand::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // Edited outputs are compared with the walk written by the same writer,
    // so every value an edit did not touch must come out bit for bit the same.
    m_reference = m_dir.filePath("reference.bvh");
    const Run convert = kinemaCli({"convert", walk(), m_reference});
    QVERIFY2(convert.exitCode == 0, convert.err.constData());
    m_referenceMotion = read(m_reference);
}

void TestApplyCommand::appliesOneOperation()
{
    const QString out = m_dir.filePath("one.bvh");
    const QJsonObject op = rotate("RightArm", 100, 250, 30.0);
    const Run run = kinemaCli({"apply", walk(), "--op", jsonText(op), "-o", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    QVERIFY2(run.out.contains("applied 1 operation"), run.out.constData());
    QVERIFY2(run.out.contains("frames 100..250, joints RightArm"), run.out.constData());

    const Motion edited = read(out);
    QCOMPARE(edited.frameCount(), m_referenceMotion.frameCount());
    QCOMPARE(changedJoints(m_referenceMotion, edited), QStringList{"RightArm"});
    const int arm = edited.skeleton().findJoint("RightArm");
    for (int f = 0; f < edited.frameCount(); ++f) {
        if (f < 100 || f > 250) {
            QVERIFY2(sameBits(edited.rotation(f, arm), m_referenceMotion.rotation(f, arm)),
                     qPrintable(QString::number(f)));
        } else {
            // Through a BVH file: six decimals of Euler angles.
            QVERIFY(edited.rotation(f, arm).angularDistance(m_referenceMotion.rotation(f, arm) * quaternionOf(op)) <
                    1e-4);
        }
    }
    QVERIFY(edited.translations() == m_referenceMotion.translations());
}

void TestApplyCommand::appliesOperationsInOrder()
{
    // Two turns about different axes do not commute: the output shows the order.
    const QJsonObject a = rotate("LeftUpLeg", 0, 598, 40.0, 0), b = rotate("LeftUpLeg", 0, 598, 35.0, 2);
    const QString ab = m_dir.filePath("ab.bvh"), ba = m_dir.filePath("ba.bvh");
    QCOMPARE(kinemaCli({"apply", walk(), "--op", jsonText(a), "--op", jsonText(b), "-o", ab}).exitCode, 0);
    QCOMPARE(kinemaCli({"apply", walk(), "--op", jsonText(b), "--op", jsonText(a), "-o", ba}).exitCode, 0);
    const Motion first = read(ab), second = read(ba);
    const int leg = first.skeleton().findJoint("LeftUpLeg");
    const Eigen::Quaterniond qa = quaternionOf(a), qb = quaternionOf(b);
    for (int f : {0, 150, 598}) {
        const Eigen::Quaterniond& original = m_referenceMotion.rotation(f, leg);
        QVERIFY(first.rotation(f, leg).angularDistance(original * qa * qb) < 1e-4);
        QVERIFY(second.rotation(f, leg).angularDistance(original * qb * qa) < 1e-4);
        QVERIFY(first.rotation(f, leg).angularDistance(second.rotation(f, leg)) > 0.05);
    }
}

void TestApplyCommand::scriptEqualsOps()
{
    const QJsonObject a = rotate("RightArm", 0, 300, 20.0, 1), b = rotate("Head", 50, 500, -15.0, 0);
    const QString fromOps = m_dir.filePath("ops.bvh");
    QCOMPARE(kinemaCli({"apply", walk(), "--op", jsonText(a), "--op", jsonText(b), "-o", fromOps}).exitCode, 0);

    const QJsonObject fileForm{{"format", "kinema-edit-script"}, {"version", 1}, {"operations", QJsonArray{a, b}}};
    const QString script = writeFile(m_dir, "script.json", QJsonDocument(fileForm).toJson());
    const QString bare = writeFile(m_dir, "bare.json", QJsonDocument(QJsonArray{a, b}).toJson());
    const QString fromScript = m_dir.filePath("script.bvh"), fromBare = m_dir.filePath("bare.bvh");
    const Run run = kinemaCli({"apply", walk(), "--script", script, "-o", fromScript});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(kinemaCli({"apply", walk(), "--script", bare, "-o", fromBare}).exitCode, 0);

    QVERIFY(!contents(fromOps).isEmpty());
    QCOMPARE(contents(fromScript), contents(fromOps));
    QCOMPARE(contents(fromBare), contents(fromOps));
    QCOMPARE(changedJoints(m_referenceMotion, read(fromScript)), (QStringList{"Head", "RightArm"}));
}

void TestApplyCommand::jsonSummary()
{
    const QString out = m_dir.filePath("summary.glb");
    const Run run = kinemaCli({"apply", walk(), "--op", jsonText(rotate("RightArm", 10, 20, 5.0)), "--op",
                               jsonText(rotate("LeftArm", 30, 40, 5.0)), "--output", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QVERIFY(QFileInfo(out).size() > 0);  // glTF binary, by the extension
    const QJsonObject o = run.json();
    QCOMPARE(o["input"].toString(), walk());
    QCOMPARE(o["output"].toString(), out);
    QCOMPARE(o["frames"].toInt(), 599);
    const QJsonArray ops = o["operations"].toArray();
    QCOMPARE(ops.size(), 2);
    const QJsonObject first = ops[0].toObject();
    QCOMPARE(first["technique"].toString(), QString("test-rotate"));
    QCOMPARE(first["commands"].toArray(), QJsonArray{"Rotate RightArm"});
    QCOMPARE(first["frames"].toArray(), (QJsonArray{QJsonArray{10, 20}}));
    QCOMPARE(first["joints"].toArray(), QJsonArray{"RightArm"});
    QCOMPARE(ops[1].toObject()["joints"].toArray(), QJsonArray{"LeftArm"});
}

void TestApplyCommand::shortAndLongOutputOption()
{
    const QString op = jsonText(rotate("RightArm", 0, 10, 5.0));
    const QString shortOut = m_dir.filePath("short.bvh"), longOut = m_dir.filePath("long.bvh"),
                  inlineOut = m_dir.filePath("inline.bvh");
    QCOMPARE(kinemaCli({"apply", walk(), "--op", op, "-o", shortOut}).exitCode, 0);
    QCOMPARE(kinemaCli({"apply", walk(), "--op=" + op, "--output", longOut}).exitCode, 0);
    QCOMPARE(kinemaCli({"apply", "--output=" + inlineOut, walk(), "--op", op}).exitCode, 0);
    QCOMPARE(contents(longOut), contents(shortOut));
    QCOMPARE(contents(inlineOut), contents(shortOut));
    // Other commands keep reading "-o" as a positional.
    QCOMPARE(kinemaCli({"info", walk(), "-o"}).exitCode, 64);
}

void TestApplyCommand::errors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QStringList>("message");  // parts of stderr

    const QString out = m_dir.filePath("error.bvh");
    const QString good = jsonText(rotate("RightArm", 0, 10, 5.0));
    const QString script = writeFile(m_dir, "broken.json",
                                     "{\n  \"format\": \"kinema-edit-script\",\n  \"version\": 1,\n"
                                     "  \"operations\": [{\"technique\": \"test-rotate\"]\n}\n");
    const QString newer =
        writeFile(m_dir, "newer.json", R"({"format": "kinema-edit-script", "version": 3, "operations": []})");
    const QString noTechnique = writeFile(m_dir, "notechnique.json", R"([{"technique": "test-rotate"}, {"x": 1}])");
    // Qt's JSON parser drops a U+FEFF at a key's start but keeps the key in
    // the place of its raw form, so the technique might not find "last".
    const QString bom =
        writeFile(m_dir, "bom.json", "[\n  {\"technique\": \"test-rotate\", \"\xEF\xBB\xBFlast\": 10}\n]\n");

    QTest::newRow("bad JSON in the second --op")
        << QStringList{"apply", walk(), "--op", good, "--op", R"({"technique": "test-rotate", joint})", "-o", out} << 64
        << QStringList{"--op 2 is not valid JSON (at column", "usage: kinema-cli apply"};
    QTest::newRow("--op without technique")
        << QStringList{"apply", walk(), "--op", R"({"joint": "RightArm"})", "-o", out} << 64
        << QStringList{"--op 1: ", "no \"technique\""};
    QTest::newRow("--op not an object") << QStringList{"apply", walk(), "--op", "[1, 2]", "-o", out} << 64
                                        << QStringList{"not a JSON object"};
    QTest::newRow("no output") << QStringList{"apply", walk(), "--op", good} << 64 << QStringList{"missing -o OUT"};
    QTest::newRow("no operations") << QStringList{"apply", walk(), "-o", out} << 64
                                   << QStringList{"--op JSON (repeatable) or --script FILE.json"};
    QTest::newRow("op and script") << QStringList{"apply", walk(), "--op", good, "--script", newer, "-o", out} << 64
                                   << QStringList{"--op and --script cannot be combined"};
    QTest::newRow("unknown output format")
        << QStringList{"apply", walk(), "--op", good, "-o", "out.xyz"} << 64 << QStringList{"cannot write 'out.xyz'"};
    QTest::newRow("unknown technique") << QStringList{"apply", walk(), "--op", R"({"technique": "warp-drive"})",
                                                      "-o",    out}
                                       << 65
                                       << QStringList{"operation 1 of 1: unknown technique \"warp-drive\"",
                                                      "test-rotate", "--verbose lists them"};
    QTest::newRow("technique refuses") << QStringList{"apply", walk(), "--op", jsonText(rotate("Tail", 0, 10, 5.0)),
                                                      "-o",    out}
                                       << 65
                                       << QStringList{"operation 1 of 1 (test-rotate): ", "unknown joint \"Tail\""};
    QTest::newRow("frame outside the clip")
        << QStringList{"apply", walk(), "--op", good, "--op", jsonText(rotate("RightArm", 0, 700, 5.0)), "-o", out}
        << 65
        << QStringList{"operation 2 of 2 (test-rotate): ", "\"last\" is frame 700, outside the clip (frames 0 to 598)"};
    QTest::newRow("script not JSON") << QStringList{"apply", walk(), "--script", script, "-o", out} << 65
                                     << QStringList{"broken.json:4:", "unterminated object"};
    QTest::newRow("script newer") << QStringList{"apply", walk(), "--script", newer, "-o", out} << 65
                                  << QStringList{"newer.json: ", "newer Kinema"};
    QTest::newRow("script operation without technique")
        << QStringList{"apply", walk(), "--script", noTechnique, "-o", out} << 65
        << QStringList{"notechnique.json: operation 2 of 2 has no \"technique\""};
    QTest::newRow("script with a byte order mark in a key")
        << QStringList{"apply", walk(), "--script", bom, "-o", out} << 65
        << QStringList{"bom.json:2:33: an invisible byte order mark (U+FEFF)"};
    QTest::newRow("--op with an escaped byte order mark")
        << QStringList{"apply", walk(), "--op", R"({"technique": "test-rotate", "joint": "\uFEFFRightArm"})", "-o", out}
        << 64 << QStringList{"--op 1: an invisible byte order mark (U+FEFF)"};
    QTest::newRow("script missing") << QStringList{"apply", walk(), "--script", "/nonexistent/s.json", "-o", out} << 74
                                    << QStringList{"/nonexistent/s.json"};
    QTest::newRow("input missing") << QStringList{"apply", "/nonexistent/walk.bvh", "--op", good, "-o", out} << 74
                                   << QStringList{"/nonexistent/walk.bvh"};
    QTest::newRow("output folder missing")
        << QStringList{"apply", walk(), "--op", good, "-o", "/nonexistent/dir/out.bvh"} << 74
        << QStringList{"/nonexistent/dir/out.bvh"};
}

void TestApplyCommand::errors()
{
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QStringList, message);
    const Run run = kinemaCli(args);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY(run.out.isEmpty());
    for (const QString& part : message)
        QVERIFY2(run.err.contains(part.toUtf8()), run.err.constData());
    QVERIFY(!QFileInfo::exists(m_dir.filePath("error.bvh")));
}

void TestApplyCommand::failedOperationWritesNothing()
{
    const QString out = m_dir.filePath("kept.bvh");
    QVERIFY(!writeFile(m_dir, "kept.bvh", "an older file").isEmpty());
    const Run run = kinemaCli({"apply", walk(), "--op", jsonText(rotate("RightArm", 0, 10, 5.0)), "--op",
                               jsonText(rotate("Tail", 0, 10, 5.0)), "-o", out});
    QCOMPARE(run.exitCode, 65);
    QCOMPARE(contents(out), QByteArray("an older file"));
}

void TestApplyCommand::refusedPluginsOnlyWithVerbose()
{
    const QString path = kTestPlugins + ":" + kIncompatiblePlugins;
    const QString out = m_dir.filePath("verbose.bvh");
    const QString op = jsonText(rotate("RightArm", 0, 10, 5.0));
    const Run quiet = kinemaCli({"apply", walk(), "--op", op, "-o", out}, path);
    QCOMPARE(quiet.exitCode, 0);
    QVERIFY2(quiet.err.isEmpty(), quiet.err.constData());

    const Run verbose = kinemaCli({"apply", walk(), "--op", op, "-o", out, "--verbose"}, path);
    QCOMPARE(verbose.exitCode, 0);
    QVERIFY2(verbose.err.contains("libkinema_testplugin_incompatible.so refused: it needs plugin interface 2.0 but "
                                  "this Kinema provides 1.0"),
             verbose.err.constData());
    QVERIFY(verbose.err.contains("libkinema_testplugin_failinit.so refused: its initialize() failed"));
    QVERIFY(verbose.err.contains("plugin test-rotate 1.0.0 loaded from"));
}

void TestApplyCommand::refusedPluginOfNeededTechnique()
{
    const Run run = kinemaCli(
        {"apply", walk(), "--op", R"({"technique": "test-incompatible"})", "-o", m_dir.filePath("refused.bvh")},
        kIncompatiblePlugins);
    QCOMPARE(run.exitCode, 65);
    QVERIFY2(run.err.contains("unknown technique \"test-incompatible\""), run.err.constData());
    QVERIFY2(run.err.contains("libkinema_testplugin_incompatible.so was refused: it needs plugin interface 2.0"),
             run.err.constData());
}

void TestApplyCommand::pluginsCommand()
{
    const Run run = kinemaCli({"plugins"}, kTestPlugins + ":" + kIncompatiblePlugins);
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("search path"));
    QVERIFY(run.out.contains(kTestPlugins.toUtf8()));
    QVERIFY(run.out.contains("test-rotate"));
    QVERIFY(run.out.contains("Rotates one joint"));
    QVERIFY2(run.out.contains("8 refused"), run.out.constData());
    QVERIFY(run.out.contains("it needs plugin interface 2.0 but this Kinema provides 1.0"));
    QVERIFY(run.out.contains("org.example.SomethingElse/1"));
    QVERIFY(!run.out.contains("README"));
}

void TestApplyCommand::pluginsCommandJson()
{
    const Run run = kinemaCli({"plugins", "--json"}, kTestPlugins + ":" + kIncompatiblePlugins);
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = run.json();
    QVERIFY(o["searchPath"].toArray().contains(kTestPlugins));
    QVERIFY(o["searchPath"].toArray().contains(kIncompatiblePlugins));
    QStringList loaded;
    for (const auto& p : o["loaded"].toArray())
        loaded << p.toObject()["id"].toString();
    QVERIFY(loaded.contains("test-rotate"));
    QJsonObject incompatible;
    for (const auto& p : o["refused"].toArray())
        if (p.toObject()["id"].toString() == "test-incompatible")
            incompatible = p.toObject();
    QCOMPARE(incompatible["compatVersion"].toString(), QString("2.0"));
    QVERIFY(incompatible["file"].toString().endsWith("libkinema_testplugin_incompatible.so"));
    QVERIFY(incompatible["reason"].toString().contains("needs plugin interface 2.0"));
    QCOMPARE(kinemaCli({"plugins", "extra"}).exitCode, 64);
}

void TestApplyCommand::helpMentionsApply()
{
    const Run run = kinemaCli({"help"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("apply IN (--op JSON [--op JSON ...] | --script FILE.json) -o OUT"));
    QVERIFY(run.out.contains("plugins [--json]"));
    QVERIFY(run.out.contains("KINEMA_PLUGIN_PATH"));
}

void TestApplyCommand::posePropagationChangesOnlyTheEditedJoint()
{
#if !KINEMA_HAVE_POSE_PROPAGATION
    QSKIP("plugins/pose-propagation is not built in this tree");
#endif
    // The plugin comes from the build tree's plugin folder, which kinema-cli
    // searches when it runs from the build tree.
    const QString plugins = QString::fromUtf8(kinemaCli({"plugins", "--json"}).out);
    if (!plugins.contains("\"pose-propagation\""))
        QFAIL(qPrintable("pose-propagation did not load: " + plugins));

    // A key pose of the clip's default set (what apply computes, as keyposes does).
    const QJsonArray keys = kinemaCli({"keyposes", walk(), "--json"}).json()["frames"].toArray();
    QVERIFY(keys.size() > 4);
    const int key = keys[keys.size() / 2].toInt();

    const QString out = m_dir.filePath("propagated.bvh");
    const QJsonObject op{{"technique", "pose-propagation"},
                         {"keyFrame", key},
                         {"threshold", 0.7},
                         {"select", "auto"},
                         {"joint", "RightArm"},
                         {"rotation", QJsonArray{0, 0, -20}},
                         {"order", "XYZ"},
                         {"interval", "auto"}};
    const Run run = kinemaCli({"apply", walk(), "--op", jsonText(op), "-o", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const Motion edited = read(out);
    QCOMPARE(changedJoints(m_referenceMotion, edited), QStringList{"RightArm"});
    QVERIFY(edited.translations() == m_referenceMotion.translations());
    // The chosen key pose itself takes the full offset.
    const int arm = edited.skeleton().findJoint("RightArm");
    QVERIFY(edited.rotation(key, arm).angularDistance(m_referenceMotion.rotation(key, arm)) > 0.05);
}

QTEST_GUILESS_MAIN(TestApplyCommand)
#include "test_applycommand.moc"
