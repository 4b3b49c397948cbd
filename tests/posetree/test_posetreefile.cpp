#include <posetree/posetreefile.h>

#include <motion/rotation.h>

#include "treetestsupport.h"

#include <testdata.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

using test::samePose;

// Poses off the clip, with full mantissas everywhere, so a lossy number
// format would show.
Pose perturbed(const Pose& pose, double amount)
{
    Pose out = pose;
    for (size_t j = 0; j < out.rotations.size(); ++j)
        out.rotations[j] =
            (out.rotations[j] * quaternionExp(Eigen::Vector3d(amount * std::sin(j + 1.0), amount / (j + 3.0), -amount)))
                .normalized();
    for (Eigen::Vector3d& t : out.translations)
        t += Eigen::Vector3d(amount / 3.0, -amount / 7.0, amount * M_PI);
    return out;
}

// Root (2D, main file) <- arms (3D, own file in a subfolder, masked, with a
// retimed cursor and a branch) <- hand (inside the arms file).
SpatialPoseTree buildTree(const std::shared_ptr<const Motion>& clip)
{
    SpatialPoseTree tree(clip->skeleton());
    tree.setFrameTime(clip->frameTime());
    auto check = [](const std::string& problem) {
        if (!problem.empty())
            qFatal("%s", problem.c_str());
    };
    check(tree.addClip({test::mocapPath("walk_cmu_05_01.bvh"), clip}));
    PoseTreeNodeId root, arms, hand;
    check(tree.addNode("body", 2, kNoPoseTreeNode, &root));
    check(tree.addNode("arms", 3, root, &arms));
    check(tree.addNode("hand", 3, arms, &hand));
    check(tree.setSubtreeFile(arms, "parts/arms.kptree.json"));
    JointMask mask(tree.skeleton().jointCount());
    for (int j = 0; j < tree.skeleton().jointCount(); ++j)
        if (tree.skeleton().joint(j).name.find("Arm") != std::string::npos)
            mask.set(j);
    check(tree.setMask(arms, mask));

    PoseTarget handmade;
    handmade.at = {0.1 / 3.0, std::sqrt(2.0), 1e-17};
    handmade.pose = perturbed(clip->pose(33), 0.1);
    check(tree.addTargets(hand, {test::clipTarget(*clip, 3, {0, 0, 0}), handmade}));
    check(tree.setCursor(hand, CursorTrack({0.0, 0.5, 1.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(M_PI, 1, 2),
                                                             Eigen::Vector3d(0.1, 0.2, 0.3)})));

    PoseTarget feed;
    feed.at = {1.0 / 7.0, -2.5, 0.3};
    feed.child = hand;
    PoseTarget drifted = test::clipTarget(*clip, 70, {2, 1, -1});
    drifted.pose = perturbed(*drifted.pose, 1e-3);  // provenance kept, pose changed
    check(tree.addTargets(arms, {test::clipTarget(*clip, 50, {0, 0, 0}), feed, drifted}));
    CursorTrack armsCursor({0.0, 1.0 / 3.0, 2.0},
                           {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0.5, 0.25)});
    armsCursor.setTiming({0.0, 1.0, 4.0}, {0.0, 0.7, 2.0});
    check(tree.setCursor(arms, armsCursor));
    PoseTreeBranch branch;
    branch.name = "reach";
    branch.mode = PoseTreeBranch::Mode::Displace;
    branch.firstFrame = 2;
    branch.lastFrame = 9;
    branch.track = CursorTrack({0.0, 1.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0.3, 0.3)});
    check(tree.addBranch(arms, branch, {test::clipTarget(*clip, 80, {5, 5, 5})}));
    // A blend keeps the branches whose targets it plays against; "reach"
    // keeps none, as files from before blends kept them read.
    PoseTreeBranch mix = branch;
    mix.name = "mix";
    mix.mode = PoseTreeBranch::Mode::Interpolate;
    mix.track = CursorTrack({0.0, 1.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.15, 0.3, 0.2)});
    mix.sources = {"reach"};
    check(tree.addBranch(arms, mix, {}));

    PoseTarget armsFeed;
    armsFeed.at = {0.5, 0.5, 0};
    armsFeed.child = arms;
    check(tree.addTargets(
        root, {test::clipTarget(*clip, 0, {0, 0, 0}), armsFeed, test::clipTarget(*clip, 120, {-1, 0.25, 0})}));
    check(tree.setEmbedding(root, 0, 4));
    check(tree.setRootPathFromClip(root, true));
    check(tree.setCursor(root, CursorTrack({0.0, 1.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0.5, 0)})));
    return tree;
}

void compareTrees(const SpatialPoseTree& a, const SpatialPoseTree& b)
{
    const std::vector<PoseTreeNodeId> ia = a.nodeIds(), ib = b.nodeIds();
    QCOMPARE(ia.size(), ib.size());
    QCOMPARE(a.frameTime(), b.frameTime());
    auto position = [](const std::vector<PoseTreeNodeId>& ids, PoseTreeNodeId id) {
        return std::find(ids.begin(), ids.end(), id) - ids.begin();
    };
    for (size_t n = 0; n < ia.size(); ++n) {
        const PoseTreeNode& x = *a.node(ia[n]);
        const PoseTreeNode& y = *b.node(ib[n]);
        QCOMPARE(x.name, y.name);
        QCOMPARE(x.dims, y.dims);
        QCOMPARE(x.subtreeFile, y.subtreeFile);
        QVERIFY(x.mask == y.mask || (x.mask.empty() && y.mask.empty()));
        QCOMPARE(x.children.size(), y.children.size());
        QCOMPARE(x.clip >= 0, y.clip >= 0);
        QCOMPARE(x.firstFrame, y.firstFrame);
        QCOMPARE(x.rootPathFromClip, y.rootPathFromClip);
        QCOMPARE(x.cursor.times(), y.cursor.times());
        QCOMPARE(x.cursor.positions(), y.cursor.positions());
        QCOMPARE(x.cursor.timingPlayTimes(), y.cursor.timingPlayTimes());
        QCOMPARE(x.cursor.timingPathTimes(), y.cursor.timingPathTimes());
        QCOMPARE(x.branches.size(), y.branches.size());
        for (size_t i = 0; i < x.branches.size(); ++i) {
            QCOMPARE(x.branches[i].name, y.branches[i].name);
            QVERIFY(x.branches[i].mode == y.branches[i].mode);
            QCOMPARE(x.branches[i].firstFrame, y.branches[i].firstFrame);
            QCOMPARE(x.branches[i].lastFrame, y.branches[i].lastFrame);
            QCOMPARE(x.branches[i].track.positions(), y.branches[i].track.positions());
            QCOMPARE(x.branches[i].sources, y.branches[i].sources);
            for (double t : {0.0, 0.1, 0.3})
                QVERIFY(samePose(a.evaluate(ia[n], t, x.branches[i].name), b.evaluate(ib[n], t, y.branches[i].name)));
        }
        QCOMPARE(x.targets.size(), y.targets.size());
        for (size_t t = 0; t < x.targets.size(); ++t) {
            const PoseTarget& p = x.targets[t];
            const PoseTarget& q = y.targets[t];
            QCOMPARE(p.at, q.at);
            QCOMPARE(p.branch, q.branch);
            QCOMPARE(p.sourceFrame, q.sourceFrame);
            QCOMPARE(p.pose.has_value(), q.pose.has_value());
            if (p.pose)
                QVERIFY2(samePose(*p.pose, *q.pose), qPrintable(QString("node %1 target %2").arg(n).arg(t)));
            else
                QCOMPARE(position(ia, p.child), position(ib, q.child));
        }
    }
    for (double t : {0.0, 0.4, 1.3})
        QVERIFY(samePose(a.evaluate(t), b.evaluate(t)));
}

QString readText(const QString& path)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    return QString::fromUtf8(file.readAll());
}

// A file of one node with four targets, a cursor of 31 frames and a branch
// over ten of them, the way the writer lays it out (one line per key, numbers on one line). Entry `which` (0..3
// a target, 4 the branch) gets `at` for its position where not empty and
// `last` in place of its last member; `line` gets that entry's first line.
QString nodeFile(int which, const QString& at, const QString& last, int* line)
{
    const QString clip = QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh"));
    QStringList lines{"{",
                      "  \"format\": \"kinema-posetree\",",
                      "  \"version\": 1,",
                      "  \"clips\": [{\"path\": \"" + clip + "\"}],",
                      "  \"root\": 0,",
                      "  \"nodes\": [",
                      "    {",
                      "      \"id\": 0,",
                      "      \"name\": \"n0\",",
                      "      \"dims\": 2,",
                      "      \"cursor\": {\"keys\": [[0, 0, 0], [1, 3, 0]]},",
                      "      \"branches\": [",
                      "        {"};
    if (which == 4)
        *line = static_cast<int>(lines.size());
    lines << "          \"name\": \"e1\","
          << "          \"mode\": \"interpolate\","
          << "          \"from\": 0,"
          << "          \"to\": 9" + (which == 4 ? ", " + last : QString()) << "        }"
          << "      ],"
          << "      \"targets\": [";
    for (int t = 0; t < 4; ++t) {
        lines << "        {";
        if (t == which)
            *line = static_cast<int>(lines.size());
        lines << "          \"at\": " + (t == which && !at.isEmpty() ? at : QString("[%1, 0]").arg(t)) + ","
              << "          \"clip\": 0,"
              << "          " + (t == which && !last.isEmpty() ? last : QString("\"frame\": %1").arg(10 * t))
              << (t < 3 ? "        }," : "        }");
    }
    lines << "      ]"
          << "    }"
          << "  ]"
          << "}";
    return lines.join("\n") + "\n";
}

}  // namespace

class TestPoseTreeFile : public QObject {
    Q_OBJECT

private slots:
    void roundTripAcrossTwoFiles()
    {
        const auto clip = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
        const SpatialPoseTree tree = buildTree(clip);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string main = dir.filePath("tree.kptree.json").toStdString();
        PoseTreeFile::write(tree, main);
        const QString part = dir.filePath("parts/arms.kptree.json");
        QVERIFY(QFile::exists(part));
        const QString mainText = readText(QString::fromStdString(main));
        QVERIFY(mainText.contains("\"subtree\": \"parts/arms.kptree.json\""));
        QVERIFY(mainText.contains("\"format\": \"kinema-posetree\""));
        QVERIFY(!mainText.contains("\"hand\""));  // lives in the subtree file
        QVERIFY(readText(part).contains("\"hand\""));
        // Clip paths relative to each file.
        const QString clipFromMain =
            QDir(dir.path()).relativeFilePath(QString::fromStdString(test::mocapPath("walk_cmu_05_01.bvh")));
        QVERIFY(mainText.contains(clipFromMain));
        QVERIFY(readText(part).contains("../" + clipFromMain));

        const SpatialPoseTree back = PoseTreeFile::read(main);
        compareTrees(tree, back);
        // Written again beside itself: the same text (stable output).
        PoseTreeFile::write(back, main);
        QCOMPARE(readText(QString::fromStdString(main)), mainText);
        // The subtree file opens on its own.
        const SpatialPoseTree arms = PoseTreeFile::read(part.toStdString());
        QCOMPARE(arms.nodeIds().size(), size_t(2));
        QCOMPARE(arms.node(arms.root())->name, std::string("arms"));
        QCOMPARE(arms.clips().size(), size_t(1));
    }

    void writesElsewhereWithClipBase()
    {
        const auto clip = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
        QTemporaryDir dir;
        const std::string first = dir.filePath("a/tree.kptree.json").toStdString();
        QVERIFY(QDir().mkpath(dir.filePath("a")) && QDir().mkpath(dir.filePath("b/c")));
        PoseTreeFile::write(buildTree(clip), first);
        const SpatialPoseTree read = PoseTreeFile::read(first);
        PoseTreeFile::WriteOptions options;
        options.clipBase = dir.filePath("a").toStdString();
        const std::string second = dir.filePath("b/c/tree.kptree.json").toStdString();
        PoseTreeFile::write(read, second, options);
        compareTrees(read, PoseTreeFile::read(second));
    }

    void refusesBadFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::addColumn<int>("line");  // 0: not checked
        QTest::newRow("missing clip") << "missing_clip"
                                      << "clip \"../mocap/no_such_clip.bvh\" not found" << 6;
        QTest::newRow("dangling subtree") << "dangling_subtree"
                                          << "subtree file \"no_such_part.kptree.json\" not found" << 0;
        QTest::newRow("duplicate ids") << "duplicate_ids"
                                       << "duplicate node id 1" << 0;
        QTest::newRow("NaN position") << "nan_position"
                                      << "not valid JSON" << 26;
        QTest::newRow("huge position") << "huge_position"
                                       << "not valid JSON" << 26;
        QTest::newRow("string position") << "string_position"
                                         << "must be a number" << 17;
        QTest::newRow("clips of two skeletons") << "skeleton_mismatch_clips"
                                                << "skeleton mismatch" << 0;
        QTest::newRow("pose of another skeleton") << "skeleton_mismatch_pose"
                                                  << "skeleton mismatch" << 16;
        QTest::newRow("joint names of another skeleton") << "skeleton_mismatch_joints"
                                                         << "skeleton mismatch" << 0;
        QTest::newRow("unknown version") << "unknown_version"
                                         << "version 2 is not supported" << 0;
        QTest::newRow("another format") << "wrong_format"
                                        << "not a pose tree file" << 0;
        QTest::newRow("dims of wrong type") << "wrong_type_dims"
                                            << "\"dims\" must be an integer" << 0;
        QTest::newRow("children of wrong type") << "wrong_type_children"
                                                << "child id must be an integer" << 0;
        QTest::newRow("dangling child") << "dangling_child"
                                        << "child 7 is not among the nodes" << 0;
        QTest::newRow("child target of a grandchild") << "child_not_a_child"
                                                      << "is not a child of node 0" << 19;
        QTest::newRow("unreachable node") << "unreachable"
                                          << "node 1 is not reachable" << 0;
        QTest::newRow("coincident targets") << "coincident"
                                            << "coincides" << 25;
        QTest::newRow("frame out of range") << "frame_out_of_range"
                                            << "frame 100000 is outside" << 16;
        QTest::newRow("subtree cycle") << "cycle_a"
                                       << "refers back" << 0;
        QTest::newRow("cursor running backwards") << "cursor_backwards"
                                                  << "times must increase" << 0;
        QTest::newRow("mask joint unknown") << "mask_unknown_joint"
                                            << "\"NoSuchJoint\" is not in the skeleton" << 0;
        QTest::newRow("not JSON") << "not_json"
                                  << "not valid JSON" << 5;
    }
    void refusesBadFiles()
    {
        QFETCH(QString, file);
        QFETCH(QString, message);
        QFETCH(int, line);
        const std::string path = test::dataPath("posetree/") + file.toStdString() + ".kptree.json";
        try {
            PoseTreeFile::read(path);
            QFAIL("read a bad file");
        } catch (const FormatError& error) {
            const std::string what = error.what();
            qInfo("%s", what.c_str());
            QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
            QVERIFY2(error.file().find(".kptree.json") != std::string::npos, what.c_str());
            if (line > 0)
                QCOMPARE(error.line(), line);
            else
                QVERIFY2(error.line() > 0 || file == "cycle_a", what.c_str());
        }
    }

    // What is wrong with one target (or branch) of many names its line, not
    // the node's: the first line of the entry, or its "at" for a position.
    void namesTheEntrysLine_data()
    {
        const Motion clip = test::loadClip("walk_cmu_05_01.bvh");
        QStringList rotations{"[0, 0, 0, 0]"}, translations;
        while (rotations.size() < clip.skeleton().jointCount())
            rotations << "[1, 0, 0, 0]";
        while (translations.size() < clip.skeleton().translatedJointCount())
            translations << "[0, 0, 0]";
        const QString zeroRotation = "\"frame\": 1, \"pose\": {\"rotations\": [" + rotations.join(", ") +
                                     "], \"translations\": [" + translations.join(", ") + "]}";
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("at");
        QTest::addColumn<QString>("last");
        QTest::addColumn<bool>("atLine");  // the entry's "at" line, else its first
        QTest::addColumn<QString>("message");
        // (NaN and 1e999 are no JSON: the parser names their line, see refusesBadFiles.)
        QTest::newRow("position of three numbers") << 2 << "[1, 2, 3]"
                                                   << "" << true << "must have 2 numbers";
        QTest::newRow("position of a string") << 1 << "[\"1\", 0]"
                                              << "" << true << "must be a number";
        QTest::newRow("coincident position") << 3 << "[1, 0]"
                                             << "" << true << "target 3 coincides with target 1";
        QTest::newRow("frame outside the clip") << 1 << ""
                                                << "\"frame\": 100000" << false << "frame 100000 is outside";
        QTest::newRow("pose of another skeleton")
            << 2 << ""
            << "\"frame\": 1, \"pose\": {\"rotations\": [[1, 0, 0, 0]]}" << false << "skeleton mismatch";
        QTest::newRow("zero rotation") << 2 << "" << zeroRotation << false << "target 2: ";
        QTest::newRow("unknown branch") << 1 << ""
                                        << "\"frame\": 1, \"branch\": \"nowhere\"" << false
                                        << "there is no branch \"nowhere\"";
        QTest::newRow("branch drawing on nothing") << 4 << ""
                                                   << "\"sources\": [\"nowhere\"]" << false << "draws on \"nowhere\"";
    }
    void namesTheEntrysLine()
    {
        QFETCH(int, which);
        QFETCH(QString, at);
        QFETCH(QString, last);
        QFETCH(bool, atLine);
        QFETCH(QString, message);
        QTemporaryDir dir;
        auto write = [&](const QString& name, const QString& text) {
            QFile file(dir.filePath(name));
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(text.toUtf8());
        };
        int line = 0, unused = 0;
        write("bad.kptree.json", nodeFile(which, at, last, &line));
        // The same file with nothing wrong reads.
        write("good.kptree.json", nodeFile(-1, {}, {}, &unused));
        const SpatialPoseTree good = PoseTreeFile::read(dir.filePath("good.kptree.json").toStdString());
        QCOMPARE(good.node(good.root())->targets.size(), size_t(4));
        try {
            PoseTreeFile::read(dir.filePath("bad.kptree.json").toStdString());
            QFAIL("read a bad file");
        } catch (const FormatError& error) {
            const std::string what = error.what();
            QVERIFY2(what.find(message.toStdString()) != std::string::npos, what.c_str());
            QCOMPARE(error.line(), line + (atLine ? 1 : 0));
        }
    }

    void readsGoodFixture()
    {
        const SpatialPoseTree tree = PoseTreeFile::read(test::dataPath("posetree/good_part.kptree.json"));
        QCOMPARE(tree.nodeIds().size(), size_t(1));
        QCOMPARE(tree.node(tree.root())->targets.size(), size_t(2));
        QCOMPARE(tree.node(tree.root())->targets[1].sourceFrame, 10);
        QCOMPARE(tree.solveAll(), std::string());
    }

    void missingFileAndUnwritablePath()
    {
        QVERIFY_THROWS_EXCEPTION(FormatError, PoseTreeFile::read("/nonexistent/tree.kptree.json"));
        const auto clip = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
        QVERIFY_THROWS_EXCEPTION(FormatError, PoseTreeFile::write(buildTree(clip), "/proc/kinema/tree.kptree.json"));
    }
};

QTEST_GUILESS_MAIN(TestPoseTreeFile)
#include "test_posetreefile.moc"
