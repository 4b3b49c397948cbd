// Motion editing by branches (pose trees seed §4.2): interpolation and
// displacement, each a branch beside the original path.

#include "embeddingtestutil.h"

#include <posetree/motionembedding.h>

#include <motion/forwardkinematics.h>

#include <testdata.h>

#include <QtTest>

using namespace kinema;
using namespace kinema::test;

Q_DECLARE_METATYPE(PoseTreeBranch::Mode)

namespace {

constexpr int kFirst = 100, kLast = 259;  // a window of the walk: 160 frames

struct Embedded {
    Motion motion;
    SpatialPoseTree tree;
    PoseTreeNodeId id = kNoPoseTreeNode;
};

Embedded embeddedWalk(EmbeddingOptions::Layout layout = EmbeddingOptions::Layout::Pca3)
{
    Embedded e;
    e.motion = loadClip("walk_cmu_05_01.bvh");
    e.tree = treeWithClip(e.motion, "walk.bvh");
    EmbeddingOptions options;
    options.layout = layout;
    options.joint = e.motion.skeleton().roleJoint(JointRole::Head);
    options.first = kFirst;
    options.last = kLast;
    const std::string error = embedMotion(e.tree, 0, options, kNoPoseTreeNode, &e.id);
    if (!error.empty())
        qFatal("%s", error.c_str());
    return e;
}

// The edit's pose: the walk's frame `frame` with the right arm raised.
Pose raisedArm(const Motion& motion, int frame)
{
    Pose pose = motion.pose(frame);
    const int shoulder = motion.skeleton().roleJoint(JointRole::RightShoulder);
    pose.rotations[static_cast<size_t>(shoulder)] =
        pose.rotations[static_cast<size_t>(shoulder)] *
        Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()));
    return pose;
}

}  // namespace

class TestMotionEdit : public QObject {
    Q_OBJECT

private slots:
    void editHitsThePoseAndKeepsTheRest_data();
    void editHitsThePoseAndKeepsTheRest();
    void poseFromAnotherClipKeepsTheHorizontalRoot();
    void defaultLocationIsOffTheTargets();
    void branchesBlendAndDelete();
    void editAtTheRangeEnd();
    void badEditsAreRefused();
};

void TestMotionEdit::editHitsThePoseAndKeepsTheRest_data()
{
    QTest::addColumn<PoseTreeBranch::Mode>("mode");
    QTest::addColumn<EmbeddingOptions::Layout>("layout");
    QTest::newRow("interpolate pca3") << PoseTreeBranch::Mode::Interpolate << EmbeddingOptions::Layout::Pca3;
    QTest::newRow("interpolate pca2") << PoseTreeBranch::Mode::Interpolate << EmbeddingOptions::Layout::Pca2;
    QTest::newRow("displace pca3") << PoseTreeBranch::Mode::Displace << EmbeddingOptions::Layout::Pca3;
    QTest::newRow("displace joint") << PoseTreeBranch::Mode::Displace << EmbeddingOptions::Layout::JointPath;
}

void TestMotionEdit::editHitsThePoseAndKeepsTheRest()
{
    QFETCH(PoseTreeBranch::Mode, mode);
    QFETCH(EmbeddingOptions::Layout, layout);
    Embedded e = embeddedWalk(layout);
    const Motion before = e.tree.play(e.id);
    const CursorTrack mainBefore = e.tree.node(e.id)->cursor;
    const size_t targetsBefore = e.tree.node(e.id)->targets.size();

    MotionEdit edit;
    edit.mode = mode;
    edit.from = 40;
    edit.frame = 60;
    edit.to = 90;
    edit.pose = raisedArm(e.motion, kFirst + edit.frame);
    edit.branch = "raised";
    // Away from the path by as far as the path goes within the range: the
    // new target then sways the frames around the edit (seed §4.2: the
    // distance sets how broadly in time the edit shows).
    const auto& keys = mainBefore.positions();
    double reach = 0.0;
    for (int i = edit.from; i <= edit.to; ++i)
        reach = std::max(reach, (keys[static_cast<size_t>(i)] - keys[static_cast<size_t>(edit.frame)]).norm());
    edit.at = keys[static_cast<size_t>(edit.frame)] + Eigen::Vector3d(reach, 0.0, 0.0);
    const std::string error = editMotion(e.tree, e.id, edit);
    QVERIFY2(error.empty(), error.c_str());

    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(1));
    QCOMPARE(node->branches[0].name, std::string("raised"));
    QCOMPARE(node->branches[0].mode, mode);
    QVERIFY(node->targets.size() > targetsBefore);
    for (size_t t = targetsBefore; t < node->targets.size(); ++t)
        QCOMPARE(node->targets[t].branch, std::string("raised"));
    // The original path, key for key.
    QCOMPARE(node->cursor.times(), mainBefore.times());
    QCOMPARE(node->cursor.positions(), mainBefore.positions());
    // The branch path equals it outside the edit.
    const CursorTrack& branchTrack = node->branches[0].track;
    QCOMPARE(branchTrack.keyCount(), mainBefore.keyCount());
    for (int i = 0; i < branchTrack.keyCount(); ++i)
        if (i <= edit.from || i >= edit.to)
            QCOMPARE(branchTrack.positions()[static_cast<size_t>(i)], mainBefore.positions()[static_cast<size_t>(i)]);

    const Motion main = e.tree.play(e.id);
    const Motion branch = e.tree.play(e.id, "raised");
    QCOMPARE(branch.frameCount(), before.frameCount());
    // The main path plays as before; the branch hits the edit at its frame
    // and plays the original outside from..to.
    const PlaybackError mainError = playbackError(before, 0, main);
    QVERIFY(mainError.rotation < 1e-9 && mainError.translation < 1e-9);
    QVERIFY(rotationDifference(branch.pose(edit.frame), edit.pose) < 1e-9);
    QVERIFY(translationDifference(branch.pose(edit.frame), edit.pose) < 1e-9 * e.motion.skeleton().height());
    for (int f = 0; f < branch.frameCount(); ++f) {
        if (f >= edit.from && f <= edit.to)
            continue;
        QVERIFY2(rotationDifference(branch.pose(f), before.pose(f)) < 1e-9, qPrintable(QString::number(f)));
        QVERIFY(translationDifference(branch.pose(f), before.pose(f)) < 1e-9 * e.motion.skeleton().height());
    }
    // Inside, the edit spreads: halfway to it the arm is partly raised.
    const int shoulder = e.motion.skeleton().roleJoint(JointRole::RightShoulder);
    const int half = (edit.from + edit.frame) / 2;
    const double moved = branch.pose(half).rotations[static_cast<size_t>(shoulder)].angularDistance(
        before.pose(half).rotations[static_cast<size_t>(shoulder)]);
    QVERIFY2(moved > 0.05 && moved < 1.2, qPrintable(QString::number(moved)));
}

void TestMotionEdit::poseFromAnotherClipKeepsTheHorizontalRoot()
{
    Embedded e = embeddedWalk();
    // A pose from elsewhere in the capture, outside the embedded window.
    Pose pose = e.motion.pose(450);
    // Far away on the floor, and lower: only the height may come along.
    pose.translations[0] += Eigen::Vector3d(500.0, -2.0, 300.0);
    MotionEdit edit;
    edit.from = 10;
    edit.frame = 30;
    edit.to = 50;
    edit.pose = pose;
    edit.branch = "other";
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const Motion branch = e.tree.play(e.id, "other");
    const Eigen::Vector3d got = branch.pose(edit.frame).translations[0];
    const Eigen::Vector3d own = e.motion.pose(kFirst + edit.frame).translations[0];
    const int up = estimateGround(e.motion).upAxis;
    for (int axis = 0; axis < 3; ++axis)
        QVERIFY(std::abs(got[axis] - (axis == up ? pose.translations[0][axis] : own[axis])) < 1e-9);
    QVERIFY(rotationDifference(branch.pose(edit.frame), pose) < 1e-9);
}

void TestMotionEdit::defaultLocationIsOffTheTargets()
{
    Embedded e = embeddedWalk();
    MotionEdit edit;
    edit.from = 20;
    edit.frame = 40;
    edit.to = 60;
    edit.pose = raisedArm(e.motion, kFirst + 40);
    edit.branch = "suggested";
    const size_t before = e.tree.node(e.id)->targets.size();
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->targets.size(), before + 1);
    const Eigen::Vector3d at = node->targets.back().at;
    for (size_t t = 0; t < before; ++t)
        QVERIFY(node->targets[t].at != at);
    QCOMPARE(node->branches[0].track.positions()[40], at);
}

void TestMotionEdit::branchesBlendAndDelete()
{
    Embedded e = embeddedWalk();
    MotionEdit edit;
    edit.from = 40;
    edit.frame = 60;
    edit.to = 90;
    edit.pose = raisedArm(e.motion, kFirst + 60);
    edit.branch = "a";
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    edit.branch = "b";
    edit.mode = PoseTreeBranch::Mode::Displace;
    edit.pose = e.motion.pose(kFirst + 10);
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "a", "b", 0.0, "a-only"), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "a", "b", 0.5, "half"), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "a", "", 0.5, "toward-main"), std::string());
    QVERIFY(!blendBranches(e.tree, e.id, "a", "missing", 0.5, "x").empty());
    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(5));
    QCOMPARE(node->branches[2].track.positions(), node->branches[0].track.positions());
    const Motion a = e.tree.play(e.id, "a"), half = e.tree.play(e.id, "half");
    QVERIFY(rotationDifference(e.tree.play(e.id, "a-only").pose(60), a.pose(60)) < 1e-9);
    QVERIFY(rotationDifference(half.pose(60), a.pose(60)) > 1e-3);

    // Deleting a branch takes its targets along; the others stay.
    const size_t targets = node->targets.size();
    size_t ofB = 0;
    for (const PoseTarget& t : node->targets)
        ofB += t.branch == "b" ? 1 : 0;
    QVERIFY(ofB > 0);
    QCOMPARE(e.tree.removeBranch(e.id, "b"), std::string());
    node = e.tree.node(e.id);
    QCOMPARE(node->targets.size(), targets - ofB);
    QCOMPARE(node->branches.size(), size_t(4));
    QVERIFY(rotationDifference(e.tree.play(e.id, "a").pose(60), a.pose(60)) < 1e-9);
}

void TestMotionEdit::editAtTheRangeEnd()
{
    Embedded e = embeddedWalk();
    MotionEdit edit;
    edit.mode = PoseTreeBranch::Mode::Displace;
    edit.from = 0;
    edit.frame = 0;
    edit.to = 30;
    edit.pose = raisedArm(e.motion, kFirst);
    edit.branch = "start";
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const Motion branch = e.tree.play(e.id, "start");
    QVERIFY(rotationDifference(branch.pose(0), edit.pose) < 1e-9);
    QVERIFY(rotationDifference(branch.pose(40), e.motion.pose(kFirst + 40)) < 1e-9);
}

void TestMotionEdit::badEditsAreRefused()
{
    Embedded e = embeddedWalk();
    MotionEdit edit;
    edit.from = 10;
    edit.frame = 20;
    edit.to = 30;
    edit.pose = e.motion.pose(kFirst);
    edit.branch = "ok";
    QVERIFY(!editMotion(e.tree, 99, edit).empty());
    MotionEdit bad = edit;
    bad.to = 500;
    QVERIFY(!editMotion(e.tree, e.id, bad).empty());
    bad = edit;
    bad.frame = 40;
    QVERIFY(!editMotion(e.tree, e.id, bad).empty());
    bad = edit;
    bad.branch.clear();
    QVERIFY(!editMotion(e.tree, e.id, bad).empty());
    bad = edit;
    bad.pose.rotations.pop_back();
    QVERIFY(editMotion(e.tree, e.id, bad).find("rotations") != std::string::npos);
    bad = edit;
    bad.pose.translations[0].x() = std::nan("");
    QVERIFY(!editMotion(e.tree, e.id, bad).empty());
    bad = edit;
    bad.at = Eigen::Vector3d(std::nan(""), 0, 0);
    QVERIFY(!editMotion(e.tree, e.id, bad).empty());
    QVERIFY(e.tree.node(e.id)->branches.empty());
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    QVERIFY(editMotion(e.tree, e.id, edit).find("already") != std::string::npos);
}

QTEST_GUILESS_MAIN(TestMotionEdit)
#include "test_motionedit.moc"
