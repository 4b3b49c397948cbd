// kinema-cli posetree as a user runs it: a real process, real files, exit
// codes and JSON.

#include <formats/bvhreader.h>

#include "clirun.h"

#include <testdata.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>
#include <utility>
#include <vector>

#include <sys/stat.h>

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

// One refusal: the arguments, the exit code and what the message names.
struct Refusal {
    const char* name;
    QStringList args;
    int exitCode;
    QByteArray message;  // empty: any
};

// Runs every refusal, two processes at a time: a refusal costs little more
// than a process start, which leaves the other core idle.
void expectRefusals(const std::vector<Refusal>& refusals)
{
    constexpr size_t kWidth = 2;
    for (size_t first = 0; first < refusals.size(); first += kWidth) {
        std::vector<std::unique_ptr<QProcess>> processes;
        for (size_t i = first; i < std::min(first + kWidth, refusals.size()); ++i) {
            processes.push_back(std::make_unique<QProcess>());
            processes.back()->setProcessEnvironment(QProcessEnvironment::systemEnvironment());
            processes.back()->start(kinema::test::cliExecutable(), QStringList{"posetree"} + refusals[i].args);
        }
        for (size_t k = 0; k < processes.size(); ++k) {
            const Refusal& refusal = refusals[first + k];
            QProcess& process = *processes[k];
            process.waitForFinished(300000);
            const int code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
            const QByteArray err = process.readAllStandardError();
            const QByteArray out = process.readAllStandardOutput();
            const QByteArray what = QByteArray(refusal.name) + ": exit " + QByteArray::number(code) + ", " + err;
            QVERIFY2(code == refusal.exitCode, what.constData());
            QVERIFY2(err.contains(refusal.message), what.constData());
            QVERIFY2(out.isEmpty(), what.constData());
        }
    }
}

// The nodes of a tree file as written. Each kinema-cli run costs a process
// start (a quarter second in the sanitizer build), so the tests look into
// the files they made themselves where `info` would tell nothing new; `info`
// has a test of its own.
QJsonArray fileNodes(const QString& tree)
{
    QFile file(tree);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object()["nodes"].toArray();
}

// A node embedding `frames` frames from `first` on, as `info --json` or the
// file lists it.
void checkEmbeddedNode(const QJsonObject& node, int dims, int frames, int first)
{
    QCOMPARE(node["dims"].toInt(), dims);
    QVERIFY(node["parent"].isNull() || node["parent"].isUndefined());
    QVERIFY(node["branches"].toArray().isEmpty());
    const QJsonArray targets = node["targets"].toArray();
    QCOMPARE(targets.size(), frames);
    for (int i = 0; i < targets.size(); ++i) {
        const QJsonObject t = targets[i].toObject();
        QCOMPARE(t["at"].toArray().size(), dims);
        QCOMPARE(t["frame"].toInt(), first + i);
        QVERIFY(t["child"].isNull() || t["child"].isUndefined());
    }
}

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
    void usageErrors();
    void badInput();
    void ioErrors();
    void untrustedTrees();
    void quaternionsTooLargeAreNamed();
    void applyOperations();

private:
    QString path(const char* name) const { return m_dir.filePath(QString::fromUtf8(name)); }
    QTemporaryDir m_dir;
    QString m_runTree;                            // the run embedded, pca2
    QString m_walkTree;                           // frames 100..259 of the walk embedded, pca3
    QString m_keysTree;                           // the run's spatial keyframes, mds
    QJsonObject m_runEmbed, m_walkEmbed, m_keys;  // what making them printed
};

void TestPoseTreeCommand::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_runTree = path("run.kptree.json");
    Run run = kinemaCli({"embed", clip(kRun), "--layout", "pca2", "-o", m_runTree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    m_runEmbed = run.json();
    m_walkTree = path("walk.kptree.json");
    run = kinemaCli(
        {"embed", clip(kWalk), "--layout", "pca3", "--from", "100", "--to", "259", "-o", m_walkTree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    m_walkEmbed = run.json();
    m_keysTree = path("keys.kptree.json");
    run = kinemaCli({"keyframe", clip(kRun), "--keys", "simplify", "--ratio", "0.1", "--projection", "mds", "-o",
                     m_keysTree, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    m_keys = run.json();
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
    if (layout == "pca2") {
        // The run's tree of initTestCase, listed by info.
        QCOMPARE(m_runEmbed["frames"].toInt(), 86);
        QCOMPARE(m_runEmbed["dims"].toInt(), dims);
        const Run run = kinemaCli({"info", m_runTree, "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonArray nodes = run.json()["nodes"].toArray();
        QCOMPARE(nodes.size(), 1);
        QVERIFY(nodes[0].toObject()["parent"].isNull());
        checkEmbeddedNode(nodes[0].toObject(), dims, 86, 0);
    } else if (layout == "pca3") {
        // The walk's window of initTestCase.
        QCOMPARE(m_walkEmbed["frames"].toInt(), 160);
        QCOMPARE(m_walkEmbed["dims"].toInt(), dims);
        const QJsonArray nodes = fileNodes(m_walkTree);
        QCOMPARE(nodes.size(), 1);
        checkEmbeddedNode(nodes[0].toObject(), dims, 160, 100);
    } else {
        const QString tree = path("embed.kptree.json");
        const Run run = kinemaCli({"embed", clip(kRun), "--layout", layout, "-o", tree, "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()["frames"].toInt(), 86);
        QCOMPARE(run.json()["dims"].toInt(), dims);
        const QJsonArray nodes = fileNodes(tree);
        QCOMPARE(nodes.size(), 1);
        checkEmbeddedNode(nodes[0].toObject(), dims, 86, 0);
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
    // The run's keyframes of initTestCase.
    const QJsonArray keys = m_keys["keys"].toArray();
    QCOMPARE(keys.size(), 9);  // round(0.1 x 86)
    QVERIFY(m_keys["error"].toObject()["mean"].toDouble() > 0.0);
    QVERIFY(m_keys["slerpError"].toObject()["mean"].toDouble() > 0.0);
    const QJsonObject node = fileNodes(m_keysTree)[0].toObject();
    QCOMPARE(node["dims"].toInt(), 2);
    QCOMPARE(node["targets"].toArray().size(), 9);
    // Its error figures come from playing it (play itself:
    // embedRangePlaysTheClip). The other projections and in-between placements (the fitted one, the
    // default, is the slow one; it ran above).
    const QString tree = path("keys2.kptree.json");
    for (const auto& [projection, inBetween] : {std::pair{"force", "segment"}, {"lamp", "lamp"}, {"pca", "segment"}}) {
        const Run run = kinemaCli({"keyframe", clip(kRun), "--keys", "features", "--projection", projection,
                                   "--in-between", inBetween, "-o", tree});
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
    const QJsonObject node = fileNodes(twice)[0].toObject();
    QStringList branches;
    for (const auto& b : node["branches"].toArray())
        branches << b.toObject()["name"].toString();
    QCOMPARE(branches, (QStringList{"other-step", "displaced"}));
    int handMade = 0;
    for (const auto& t : node["targets"].toArray())
        handMade += t.toObject().contains("frame") ? 0 : 1;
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
    // The same branch name again edits that branch further (Spatial pose
    // trees, §4.2): no new branch, and the first edit is kept.
    const QString further = path("further.kptree.json");
    run = kinemaCli({"edit", twice, "--node", "0", "--mode", "displace", "--from", "10", "--to", "30", "--frame", "20",
                     "--pose", clip(kWalk) + ":300", "--branch", "displaced", "-o", further});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(fileNodes(further)[0].toObject()["branches"].toArray().size(),
             fileNodes(twice)[0].toObject()["branches"].toArray().size());
    run = kinemaCli({"play", further, "--node", "0", "--branch", "displaced", "-o", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const kinema::Motion again = kinema::BvhReader::readFile(out.toStdString());
    QCOMPARE(again.frameCount(), 160);
    for (int j = 1; j < original.jointCount(); ++j) {
        QVERIFY(again.rotation(120, j).angularDistance(original.rotation(300, j)) < 1e-4);
        QVERIFY(again.rotation(20, j).angularDistance(original.rotation(300, j)) < 1e-4);
    }
}

void TestPoseTreeCommand::split()
{
    const QString out = path("split.kptree.json");
    Run run = kinemaCli({"split", m_runTree, "--node", "0", "--k", "3", "-o", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonArray children = run.json()["children"].toArray();
    QCOMPARE(children.size(), 3);
    const QJsonArray nodes = fileNodes(out);
    QCOMPARE(nodes.size(), 4);
    QCOMPARE(nodes[0].toObject()["children"].toArray(), children);
    int moved = 0;
    for (int i = 1; i < 4; ++i) {
        QVERIFY(children.contains(nodes[i].toObject()["id"]));
        moved += nodes[i].toObject()["targets"].toArray().size();
    }
    QCOMPARE(moved, 86);
}

void TestPoseTreeCommand::suggest()
{
    // On the keyframes' nine targets (a swarm of nine; the run's tree would
    // start 24 particles among 86 targets, each step a blend of them all).
    const QString key = clip(kRun) + ":" + QString::number(m_keys["keys"].toArray()[3].toInt());
    Run run = kinemaCli({"suggest", m_keysTree, "--node", "0", "--pose", key, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["at"].toArray().size(), 2);
    QVERIFY(run.json()["error"].toDouble() < 1e-9);  // a key pose: its own target
    // In words.
    run = kinemaCli({"suggest", m_keysTree, "--node", "0", "--pose", clip(kRun) + ":40"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("error"));
}

void TestPoseTreeCommand::usageErrors()
{
    const QString run = clip(kRun);
    expectRefusals({
        {"no subcommand", {}, 64, "missing the posetree command"},
        {"unknown subcommand", {"grow"}, 64, "unknown posetree command"},
        {"no output", {"embed", run}, 64, "-o"},
        {"bad layout", {"embed", run, "--layout", "pca4", "-o", "x"}, 64, "--layout"},
        {"unknown joint", {"embed", run, "--layout", "joint:Tail", "-o", "x"}, 64, "Tail"},
        {"bad keys", {"keyframe", run, "--keys", "random", "-o", "x"}, 64, "--keys"},
        {"bad projection", {"keyframe", run, "--projection", "tsne", "-o", "x"}, 64, "--projection"},
        {"bad ratio", {"keyframe", run, "--ratio", "2", "-o", "x"}, 64, "--ratio"},
        // Unknown options and frames outside a clip go through the parsing
        // every command shares, which test_kinemacli asserts.
    });
}

void TestPoseTreeCommand::badInput()
{
    QFile garbage(path("garbage.kptree.json"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("{\"format\": \"kinema-posetree\", \"version\": 1, \"nodes\": [");
    garbage.close();
    const QString run = clip(kRun);
    expectRefusals({
        // Usage errors that need a tree.
        {"unknown node", {"play", m_runTree, "--node", "7", "-o", path("p.bvh")}, 64, "--node 7"},
        {"unknown branch", {"play", m_runTree, "--branch", "nope", "-o", path("p.bvh")}, 64, "nope"},
        {"pose without a frame", {"suggest", m_runTree, "--pose", run}, 64, "--pose"},
        {"pose frame outside", {"suggest", m_runTree, "--pose", run + ":999"}, 64, "999"},
        {"--at of another space",
         {"edit", m_runTree, "--mode", "displace", "--from", "10", "--to", "20", "--frame", "15", "--pose", run + ":3",
          "--at", "1,2,3", "--branch", "b", "-o", path("e.kptree.json")},
         64,
         "--at"},
        {"unknown mode",
         {"edit", m_runTree, "--mode", "bend", "--from", "10", "--to", "20", "--frame", "15", "--pose", run + ":3",
          "--branch", "b", "-o", path("e.kptree.json")},
         64,
         "--mode"},
        {"no children", {"split", m_runTree, "--k", "0", "-o", path("s.kptree.json")}, 64, "--k"},
        // Data errors: a pose of another skeleton, a file that is not a tree.
        {"pose of another skeleton", {"suggest", m_runTree, "--pose", clip(kWalk) + ":3"}, 65, "skeleton"},
        {"not a tree", {"info", garbage.fileName(), "--json"}, 65, "garbage.kptree.json"},
    });
}

void TestPoseTreeCommand::ioErrors()
{
    // The tree files' own reading and writing; a missing clip and an
    // unwritable motion go through the loaders every command shares (see
    // test_applycommand).
    expectRefusals({
        {"missing tree", {"info", path("missing.kptree.json")}, 74, "missing.kptree.json"},
        {"tree into a missing folder", {"embed", clip(kRun), "-o", path("no/such/dir/x.kptree.json")}, 74, "no/such"},
    });
}

// Tree files from someone else: nothing they name outside their folder is
// read or written, what no command can use is refused with a message (not
// played as an empty motion, not written to be refused later), and inputs
// that never end are not read.
void TestPoseTreeCommand::untrustedTrees()
{
    auto write = [](const QString& file, const QByteArray& text) {
        QDir().mkpath(QFileInfo(file).absolutePath());
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
    };
    // A root of two run frames, its cursor keys and its other members
    // `extra`; with `subtree`, a child in that subtree file.
    auto tree = [&](const QString& file, const QString& cursor, const QString& extra = {}, const QString& top = {},
                    const QString& subtree = {}) {
        const QString children = subtree.isEmpty() ? QString() : "\"children\": [1], ";
        const QString child = subtree.isEmpty() ? QString() : ", {\"id\": 1, \"subtree\": \"" + subtree + "\"}";
        write(file, ("{\"format\": \"kinema-posetree\", \"version\": 1, " + top + "\"clips\": [{\"path\": \"" +
                     clip(kRun) + "\"}], \"root\": 0, \"nodes\": [{\"id\": 0, \"name\": \"n\", \"dims\": 2, " +
                     children + "\"cursor\": {\"keys\": " + cursor + "}, " + extra +
                     "\"targets\": [{\"at\": [0, 0], \"clip\": 0, \"frame\": 0}, {\"at\": [1, 0], \"clip\": 0, "
                     "\"frame\": 9}]}" +
                     child + "]}")
                        .toUtf8());
    };
    // A subtree file beside the folder of the tree that names it: a split
    // used to read it and write it back there.
    const QString victim = path("victim.kptree.json");
    tree(victim, "[[0, 0, 0], [1, 1, 0]]");
    const QByteArray victimText = [&] {
        QFile file(victim);
        file.open(QIODevice::ReadOnly);
        return file.readAll();
    }();
    QString chain;
    for (int i = 0; i < 20; ++i)
        chain += "../";
    chain += QDir::root().relativeFilePath(victim);
    tree(path("inner/parent.kptree.json"), "[[0, 0, 0], [1, 1, 0]]", {}, {}, "../victim.kptree.json");
    tree(path("inner/chain.kptree.json"), "[[0, 0, 0], [1, 1, 0]]", {}, {}, chain);
    const QString far = path("far.kptree.json"), tiny = path("tiny.kptree.json"), huge = path("huge.kptree.json");
    tree(far, "[[0, 0, 0], [1e12, 1, 0]]");
    tree(tiny, "[[0, 0, 0], [1, 1, 0]]", {}, "\"frameTime\": 1e-308, ");
    tree(huge, "[[0, 0, 0], [1e308, 1, 0]]");
    const QString branches = path("branches.kptree.json");
    tree(branches, "[[0, 0, 0], [1, 1, 0]]",
         "\"branches\": [{\"name\": \"b\", \"mode\": \"displace\", \"from\": 2, \"to\": 1000000000}], ");
    const QString fifo = path("fifo.kptree.json"), fifoClip = path("fifo.bvh");
    QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
    QCOMPARE(::mkfifo(fifoClip.toLocal8Bit().constData(), 0600), 0);
    const QString bvh = path("absurd.bvh");
    expectRefusals({
        {"split of a tree naming ../",
         {"split", path("inner/parent.kptree.json"), "--k", "1", "-o", path("inner/split.kptree.json")},
         65,
         "subtree file \"../victim.kptree.json\" lies outside the folder of the tree file"},
        {"split of a tree naming ../../..",
         {"split", path("inner/chain.kptree.json"), "--k", "1", "-o", victim},
         65,
         "lies outside the folder of the tree file"},
        {"edit at 1e308",
         {"edit", m_runTree, "--mode", "interpolate", "--from", "10", "--to", "20", "--frame", "15", "--pose",
          clip(kRun) + ":3", "--at", "1e308,1e308", "--branch", "b", "-o", path("far-edit.kptree.json")},
         64,
         "--at 1e308,1e308: 1e+308 is beyond the 1e+12"},
        {"play a cursor of 1e12 s", {"play", far, "-o", bvh}, 65, "cursor lasts 1e+12 s"},
        {"play at 1e-308 s per frame", {"play", tiny, "-o", bvh}, 65, "frames of 1e-308 s; a tree plays at most"},
        {"play a cursor time of 1e308", {"play", huge, "-o", bvh}, 65, "key 1 time is 1e+308, beyond the 1e+12"},
        {"a branch to frame 1e9", {"info", branches}, 65, "frames 2..1000000000 lie outside node 0's motion"},
        {"a pipe as the tree", {"info", fifo}, 74, "fifo.kptree.json: is not a regular file"},
        {"/dev/zero as the tree", {"info", "/dev/zero"}, 74, "/dev/zero: is not a regular file"},
        {"a pipe as the pose's clip", {"suggest", m_runTree, "--pose", fifoClip + ":3"}, 74, "is not a regular file"},
        {"a pipe as the clip to embed",
         {"embed", fifoClip, "-o", path("fifo-embed.kptree.json")},
         74,
         "is not a regular file"},
    });
    QFile written(victim);
    QVERIFY(written.open(QIODevice::ReadOnly));
    QCOMPARE(written.readAll(), victimText);
    for (const char* name : {"inner/split.kptree.json", "far-edit.kptree.json", "absurd.bvh", "fifo-embed.kptree.json"})
        QVERIFY2(!QFile::exists(path(name)), name);
}

// Found with the tree files' malformed inputs (issue 12), though it is the
// edit-script reader's: a quaternion of numbers too large was said to have a
// length of 0 (its length overflowed); one of zeros still is.
void TestPoseTreeCommand::quaternionsTooLargeAreNamed()
{
    const QString walk = clip(kWalk), out = path("quaternion.bvh");
    const QString op = "{\"technique\": \"pose-propagation\", \"keyFrame\": 0, \"joint\": \"RightArm\", "
                       "\"quaternion\": %1}";
    const QString gesture = "{\"gesture\": \"pose-edit\", \"keyFrame\": 0, \"joint\": \"RightArm\", "
                            "\"quaternion\": %1}";
    const std::pair<QString, QByteArray> cases[] = {
        {op.arg("[1e308, 1e308, 0, 0]"), "\"quaternion[0]\" 1e+308 is outside -1e+06 to 1e+06"},
        {gesture.arg("[1, 0, -2e6, 0]"), "\"quaternion[2]\" -2e+06 is outside -1e+06 to 1e+06"},
        {op.arg("[0, 0, 0, 0]"), "must have a length other than 0"},
    };
    for (const auto& [operation, message] : cases) {
        const Run run = kinema::test::runCli({"apply", walk, "--op", operation, "-o", out});
        QCOMPARE(run.exitCode, 65);
        QVERIFY2(run.err.contains(message), run.err.constData());
        QVERIFY(!QFile::exists(out));
    }
}

void TestPoseTreeCommand::applyOperations()
{
    // Tree edits as the window makes them, headless: --op and --script give
    // the same file, byte for byte.
    const QString walk = clip(kRun);  // the tree's own skeleton
    auto operation = [](QJsonObject o) {
        o["technique"] = "posetree";
        return o;
    };
    const QJsonArray ops{
        operation({{"action", "add-node"}, {"name", "extra"}, {"parent", 0}}),
        operation({{"action", "add-target"},
                   {"node", "extra"},
                   {"at", QJsonArray{0, 0}},
                   {"pose", QJsonObject{{"clip", walk}, {"frame", 10}}}}),
        operation({{"action", "add-target"},
                   {"node", "extra"},
                   {"at", QJsonArray{1, 0}},
                   {"pose", QJsonObject{{"clip", walk}, {"frame", 40}}}}),
        operation({{"action", "rename-node"}, {"node", "extra"}, {"name", "arms"}}),
        operation({{"action", "cursor-key"}, {"node", "arms"}, {"time", 0}, {"at", QJsonArray{0, 0}}}),
        operation({{"action", "cursor-key"}, {"node", "arms"}, {"time", 1}, {"at", QJsonArray{1, 0}}}),
        operation({{"action", "move-target"}, {"node", 0}, {"target", 5}, {"to", QJsonArray{50, 50}}}),
    };
    QStringList args{"apply", m_runTree};
    for (const QJsonValue& o : ops)
        args << "--op" << QString::fromUtf8(QJsonDocument(o.toObject()).toJson(QJsonDocument::Compact));
    const QString out = path("applied.kptree.json");
    Run run = kinemaCli(args + QStringList{"-o", out, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["operations"].toArray().size(), ops.size());
    QCOMPARE(run.json()["nodes"].toInt(), 2);
    const QJsonArray nodes = fileNodes(out);
    QCOMPARE(nodes.size(), 2);
    QCOMPARE(nodes[1].toObject()["name"].toString(), QString("arms"));
    QCOMPARE(nodes[1].toObject()["targets"].toArray().size(), 2);
    QCOMPARE(nodes[1].toObject()["targets"].toArray()[1].toObject()["frame"].toInt(), 40);
    QCOMPARE(nodes[0].toObject()["targets"].toArray()[5].toObject()["at"].toArray(), (QJsonArray{50, 50}));

    const QString scriptPath = path("tree-edits.json");
    QFile script(scriptPath);
    QVERIFY(script.open(QIODevice::WriteOnly));
    script.write(
        QJsonDocument(QJsonObject{{"format", "kinema-edit-script"}, {"version", 1}, {"operations", ops}}).toJson());
    script.close();
    const QString out2 = path("applied2.kptree.json");
    run = kinemaCli({"apply", m_runTree, "--script", scriptPath, "-o", out2});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QVERIFY(run.out.contains("applied 7 operations"));
    QFile a(out), b(out2);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QCOMPARE(a.readAll(), b.readAll());

    // A bake writes the clip it made into --baked, the same file `play` writes.
    const QString bakedFolder = path("baked");
    QVERIFY(QDir().mkpath(bakedFolder));
    run = kinemaCli({"apply", out, "--op",
                     R"({"technique":"posetree","action":"bake","node":"arms","name":"arms/../up"})", "-o",
                     path("baked.kptree.json"), "--baked", bakedFolder, "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QString bakedFile = QDir(bakedFolder).filePath("arms_.._up.bvh");
    QCOMPARE(run.json()["baked"].toArray(), QJsonArray{bakedFile});
    run = kinemaCli({"play", out, "--node", "1", "-o", path("played.bvh")});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QFile baked(bakedFile), played(path("played.bvh"));
    QVERIFY(baked.open(QIODevice::ReadOnly) && played.open(QIODevice::ReadOnly));
    QCOMPARE(baked.readAll(), played.readAll());

    expectRefusals({
        {"bake without a folder",
         {"apply", out, "--op", R"({"technique":"posetree","action":"bake","node":"arms"})", "-o",
          path("x.kptree.json")},
         64,
         "1 bake operation made clips; --baked FOLDER says where their BVH files go"},
        {"unknown action",
         {"apply", m_runTree, "--op", R"({"technique":"posetree","action":"add-nod"})", "-o", path("x.kptree.json")},
         65,
         "operation 1 of 1 (add-nod): unknown action \"add-nod\" (did you mean \"add-node\"?)"},
        {"a clip technique",
         {"apply", m_runTree, "--op", R"({"technique":"pose-propagation","keyFrame":0})", "-o", path("x.kptree.json")},
         65,
         "posetree apply runs pose tree edits"},
        {"second op refused",
         {"apply", m_runTree, "--op", R"({"technique":"posetree","action":"add-node","name":"a","parent":0})", "--op",
          R"({"technique":"posetree","action":"remove-node","node":9})", "-o", path("x.kptree.json")},
         65,
         "operation 2 of 2 (remove-node): \"node\": the tree has no node 9"},
        {"no operations", {"apply", m_runTree, "-o", path("x.kptree.json")}, 64, "--op"},
        {"bad json", {"apply", m_runTree, "--op", "{", "-o", path("x.kptree.json")}, 64, "not valid JSON"},
    });
    QVERIFY(!QFile::exists(path("x.kptree.json")));
}

QTEST_GUILESS_MAIN(TestPoseTreeCommand)
#include "test_posetreecommand.moc"
