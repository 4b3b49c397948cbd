// Motion editing by branches (Spatial pose trees, §4.2): interpolation and
// displacement, each a branch beside the original path, on an embedded clip
// (every frame a target) and on spatial keyframes (key poses the only
// targets, every other frame a blend of them).

#include "embeddingtestutil.h"
#include "treetestsupport.h"

#include <posetree/motionembedding.h>

#include <motion/forwardkinematics.h>

#include <testdata.h>

#include <QtTest>

#include <array>

using namespace kinema;
using namespace kinema::test;

Q_DECLARE_METATYPE(PoseTreeBranch::Mode)

namespace {

constexpr int kFirst = 100, kFrames = 160;  // a window of the walk

enum Kind { Pca3, Pca2, JointPath, Keyframes, KindCount };

// A node and the clip frames it plays: node frame f is clip frame first + f.
struct Fixture {
    Motion motion;
    int first = 0;
    SpatialPoseTree tree;
    PoseTreeNodeId id = kNoPoseTreeNode;
};

// A control position beside the main path at `frame`, a tenth of the path's
// extent away: for edits whose location is not what a test is about (the
// suggestion search is tested in defaultLocationIsOffTheTargets and in
// test_locationsuggestion).
Eigen::Vector3d besideThePath(const Fixture& e, int frame)
{
    const std::vector<Eigen::Vector3d>& keys = e.tree.node(e.id)->cursor.positions();
    Eigen::Vector3d lo = keys.front(), hi = keys.front();
    for (const Eigen::Vector3d& k : keys) {
        lo = lo.cwiseMin(k);
        hi = hi.cwiseMax(k);
    }
    return keys[static_cast<size_t>(frame)] + Eigen::Vector3d(0.1 * (hi - lo).norm(), 0.0, 0.0);
}

// The edit's pose: frame `frame` of the clip with the right arm raised.
Pose raisedArm(const Motion& motion, int frame)
{
    Pose pose = motion.pose(frame);
    const int shoulder = motion.skeleton().roleJoint(JointRole::RightShoulder);
    pose.rotations[static_cast<size_t>(shoulder)] =
        pose.rotations[static_cast<size_t>(shoulder)] *
        Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()));
    return pose;
}

// An edit of frames from..to putting the raised arm at `frame`, beside the path.
MotionEdit raisedArmEdit(const Fixture& e, int from, int frame, int to, const std::string& branch)
{
    MotionEdit edit;
    edit.from = from;
    edit.frame = frame;
    edit.to = to;
    edit.pose = raisedArm(e.motion, e.first + frame);
    edit.at = besideThePath(e, frame);
    edit.branch = branch;
    return edit;
}

// The embedded clip and spatial keyframes, as rows of a data-driven test.
void addEmbeddedAndKeyframeRows()
{
    QTest::addColumn<int>("kind");
    QTest::newRow("embedded") << int(Pca3);
    QTest::newRow("keyframes") << int(Keyframes);
}

std::string differingFrames(const Motion& a, const Motion& b, int from, int to)
{
    std::string out;
    for (int f = from; f <= to; ++f)
        if (!samePose(a.pose(f), b.pose(f)))
            out += std::to_string(f) + " ";
    return out;
}

}  // namespace

class TestMotionEdit : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void editHitsThePoseAndKeepsTheRest_data();
    void editHitsThePoseAndKeepsTheRest();
    void poseFromAnotherClipKeepsTheHorizontalRoot();
    void defaultLocationIsOffTheTargets();
    void branchesBlendAndDelete_data();
    void branchesBlendAndDelete();
    void editAtTheRangeEnd();
    void furtherEditsContinueTheBranch_data();
    void furtherEditsContinueTheBranch();
    void badEditsAreRefused();

private:
    Fixture fixture(Kind kind) const { return m_fixtures[kind]; }
    std::array<Fixture, KindCount> m_fixtures;
};

void TestMotionEdit::initTestCase()
{
    const Motion walk = loadClip("walk_cmu_05_01.bvh");
    for (Kind kind : {Pca3, Pca2, JointPath, Keyframes}) {
        Fixture& f = m_fixtures[kind];
        std::string error;
        if (kind == Keyframes) {
            // The window as a clip of its own: spatial keyframes take a whole clip.
            f.motion = walk.slice(kFirst, kFrames);
            f.tree = treeWithClip(f.motion, "walk.bvh");
            SpatialKeyframeOptions options;
            options.inBetween = SpatialKeyframeOptions::InBetween::Segment;  // the edit holds for any placement
            error = buildSpatialKeyframes(f.tree, 0, options, kNoPoseTreeNode, &f.id);
        } else {
            f.motion = walk;
            f.first = kFirst;
            f.tree = treeWithClip(f.motion, "walk.bvh");
            EmbeddingOptions options;
            options.layout = kind == Pca3   ? EmbeddingOptions::Layout::Pca3
                             : kind == Pca2 ? EmbeddingOptions::Layout::Pca2
                                            : EmbeddingOptions::Layout::JointPath;
            options.joint = walk.skeleton().roleJoint(JointRole::Head);
            options.first = kFirst;
            options.last = kFirst + kFrames - 1;
            error = embedMotion(f.tree, 0, options, kNoPoseTreeNode, &f.id);
        }
        QVERIFY2(error.empty(), error.c_str());
        QCOMPARE(f.tree.solveAll(), std::string());
    }
}

void TestMotionEdit::editHitsThePoseAndKeepsTheRest_data()
{
    QTest::addColumn<PoseTreeBranch::Mode>("mode");
    QTest::addColumn<int>("kind");
    QTest::newRow("interpolate pca3") << PoseTreeBranch::Mode::Interpolate << int(Pca3);
    QTest::newRow("interpolate pca2") << PoseTreeBranch::Mode::Interpolate << int(Pca2);
    QTest::newRow("displace pca3") << PoseTreeBranch::Mode::Displace << int(Pca3);
    QTest::newRow("displace joint") << PoseTreeBranch::Mode::Displace << int(JointPath);
    QTest::newRow("interpolate keyframes") << PoseTreeBranch::Mode::Interpolate << int(Keyframes);
    QTest::newRow("displace keyframes") << PoseTreeBranch::Mode::Displace << int(Keyframes);
}

void TestMotionEdit::editHitsThePoseAndKeepsTheRest()
{
    QFETCH(PoseTreeBranch::Mode, mode);
    QFETCH(int, kind);
    Fixture e = fixture(static_cast<Kind>(kind));
    const Motion before = e.tree.play(e.id);
    const CursorTrack mainBefore = e.tree.node(e.id)->cursor;
    const std::vector<PoseTarget> targetsBefore = e.tree.node(e.id)->targets;

    MotionEdit edit;
    edit.mode = mode;
    edit.from = 40;
    edit.frame = 60;
    edit.to = 90;
    edit.pose = raisedArm(e.motion, e.first + edit.frame);
    edit.branch = "raised";
    // Away from the path by as far as the path goes within the range: the
    // new target then sways the frames around the edit (Spatial pose trees, §4.2: the
    // distance sets how broadly in time the edit shows).
    const auto& keys = mainBefore.positions();
    double reach = 0.0;
    for (int i = edit.from; i <= edit.to; ++i)
        reach = std::max(reach, (keys[static_cast<size_t>(i)] - keys[static_cast<size_t>(edit.frame)]).norm());
    edit.at = keys[static_cast<size_t>(edit.frame)] + Eigen::Vector3d(reach, 0.0, 0.0);
    // Off the path, where every target takes part in the blend.
    const Eigen::Vector3d freeCursor = keys[static_cast<size_t>(edit.frame)] + Eigen::Vector3d(0.5 * reach, 0.3, 0.0);
    const Pose freeBefore = e.tree.poseAt(e.id, freeCursor, 0.0);
    const std::string error = editMotion(e.tree, e.id, edit);
    QVERIFY2(error.empty(), error.c_str());

    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(1));
    QCOMPARE(node->branches[0].name, std::string("raised"));
    QCOMPARE(node->branches[0].mode, mode);
    QVERIFY(node->branches[0].sources.empty());
    QVERIFY(node->targets.size() > targetsBefore.size());
    for (size_t t = targetsBefore.size(); t < node->targets.size(); ++t)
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

    // The main path plays as before, bit for bit; so does the branch up to
    // from and from to on (where it leaves and rejoins the main path).
    const Motion main = e.tree.play(e.id);
    const Motion branch = e.tree.play(e.id, "raised");
    QCOMPARE(main.frameCount(), before.frameCount());
    QCOMPARE(branch.frameCount(), before.frameCount());
    QCOMPARE(differingFrames(main, before, 0, before.frameCount() - 1), std::string());
    QCOMPARE(differingFrames(branch, before, 0, edit.from), std::string());
    QCOMPARE(differingFrames(branch, before, edit.to, before.frameCount() - 1), std::string());
    // The edited frame is the edited pose, its horizontal root the clip's own.
    Pose expected = edit.pose;
    const int up = estimateGround(e.motion).upAxis;
    for (int axis = 0; axis < 3; ++axis)
        if (axis != up)
            expected.translations[0][axis] = before.pose(edit.frame).translations[0][axis];
    QVERIFY(samePose(branch.pose(edit.frame), expected));
    // Inside, the edit spreads: halfway to it the arm is partly raised.
    const int shoulder = e.motion.skeleton().roleJoint(JointRole::RightShoulder);
    const int half = (edit.from + edit.frame) / 2;
    const double moved = branch.pose(half).rotations[static_cast<size_t>(shoulder)].angularDistance(
        before.pose(half).rotations[static_cast<size_t>(shoulder)]);
    QVERIFY2(moved > 0.05 && moved < 1.2, qPrintable(QString::number(moved)));
    // A free cursor blends every target, the branch's too.
    const Eigen::Vector3d at = branchTrack.positions()[static_cast<size_t>(edit.frame)];
    QVERIFY(rotationDifference(e.tree.poseAt(e.id, at, 0.0), edit.pose) < 1e-12);
    QVERIFY(!samePose(e.tree.poseAt(e.id, freeCursor, 0.0), freeBefore));

    // Deleting the branch gives back the node as it was, bit for bit.
    QCOMPARE(e.tree.removeBranch(e.id, "raised"), std::string());
    node = e.tree.node(e.id);
    QVERIFY(node->branches.empty());
    QCOMPARE(node->targets.size(), targetsBefore.size());
    for (size_t t = 0; t < targetsBefore.size(); ++t) {
        QCOMPARE(node->targets[t].at, targetsBefore[t].at);
        QVERIFY(samePose(*node->targets[t].pose, *targetsBefore[t].pose));
    }
    QCOMPARE(differingFrames(e.tree.play(e.id), before, 0, before.frameCount() - 1), std::string());
    QVERIFY(samePose(e.tree.poseAt(e.id, freeCursor, 0.0), freeBefore));
}

void TestMotionEdit::poseFromAnotherClipKeepsTheHorizontalRoot()
{
    Fixture e = fixture(Pca3);
    // A pose from elsewhere in the capture, outside the embedded window.
    Pose pose = e.motion.pose(450);
    // Far away on the floor, and lower: only the height may come along.
    pose.translations[0] += Eigen::Vector3d(500.0, -2.0, 300.0);
    MotionEdit edit;
    edit.from = 10;
    edit.frame = 30;
    edit.to = 50;
    edit.pose = pose;
    edit.at = besideThePath(e, edit.frame);
    edit.branch = "other";
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const Motion branch = e.tree.play(e.id, "other");
    const Eigen::Vector3d got = branch.pose(edit.frame).translations[0];
    const Eigen::Vector3d own = e.motion.pose(kFirst + edit.frame).translations[0];
    const int up = estimateGround(e.motion).upAxis;
    for (int axis = 0; axis < 3; ++axis)
        QCOMPARE(got[axis], axis == up ? pose.translations[0][axis] : own[axis]);
    QVERIFY(rotationDifference(branch.pose(edit.frame), pose) < 1e-12);
}

void TestMotionEdit::defaultLocationIsOffTheTargets()
{
    Fixture e = fixture(Pca3);
    MotionEdit edit;
    edit.from = 20;
    edit.frame = 40;
    edit.to = 60;
    edit.pose = raisedArm(e.motion, kFirst + 40);
    edit.branch = "suggested";
    const size_t before = e.tree.node(e.id)->targets.size();
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const PoseTreeNode* node = e.tree.node(e.id);
    // The ends are frames of the clip, targets already: only the edit is new.
    QCOMPARE(node->targets.size(), before + 1);
    const Eigen::Vector3d at = node->targets.back().at;
    for (size_t t = 0; t < before; ++t)
        QVERIFY(node->targets[t].at != at);
    QCOMPARE(node->branches[0].track.positions()[40], at);
}

void TestMotionEdit::branchesBlendAndDelete_data()
{
    addEmbeddedAndKeyframeRows();
}

void TestMotionEdit::branchesBlendAndDelete()
{
    QFETCH(int, kind);
    Fixture e = fixture(static_cast<Kind>(kind));
    const Motion main = e.tree.play(e.id);
    MotionEdit edit = raisedArmEdit(e, 40, 60, 90, "a");
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const std::vector<PoseTarget> withA = e.tree.node(e.id)->targets;
    const Motion a = e.tree.play(e.id, "a");
    edit.branch = "b";
    edit.mode = PoseTreeBranch::Mode::Displace;
    edit.from = 70;
    edit.frame = 100;
    edit.to = 120;
    edit.pose = e.motion.pose(e.first + 10);
    edit.at = besideThePath(e, edit.frame);
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    // A branch plays against its own edit's targets, not another's.
    QCOMPARE(differingFrames(e.tree.play(e.id, "a"), a, 0, a.frameCount() - 1), std::string());
    QCOMPARE(differingFrames(e.tree.play(e.id), main, 0, main.frameCount() - 1), std::string());

    QCOMPARE(blendBranches(e.tree, e.id, "a", "b", 0.0, "a-only"), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "a", "b", 0.5, "half"), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "a", "", 0.5, "toward-main"), std::string());
    QCOMPARE(blendBranches(e.tree, e.id, "half", "", 0.5, "quarter"), std::string());
    QVERIFY(!blendBranches(e.tree, e.id, "a", "missing", 0.5, "x").empty());
    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(6));
    QCOMPARE(node->branches[2].track.positions(), node->branches[0].track.positions());
    QCOMPARE(node->branches[2].sources, (std::vector<std::string>{"a", "b"}));
    QCOMPARE(node->branches[4].sources, std::vector<std::string>{"a"});
    QCOMPARE(node->branches[5].sources, (std::vector<std::string>{"a", "b"}));
    const Motion half = e.tree.play(e.id, "half");
    QVERIFY(samePose(e.tree.play(e.id, "a-only").pose(60), a.pose(60)));
    QVERIFY(rotationDifference(half.pose(60), a.pose(60)) > 1e-3);
    // Outside both edits a blend is the main path, bit for bit.
    QCOMPARE(differingFrames(half, main, 0, 40), std::string());
    QCOMPARE(differingFrames(half, main, 120, main.frameCount() - 1), std::string());

    // A branch others blend stays until they go; deleting one takes its
    // targets along and leaves the others as they were.
    QVERIFY(e.tree.removeBranch(e.id, "b").find("blends the targets of \"b\"") != std::string::npos);
    for (const char* blend : {"quarter", "half", "a-only"})
        QCOMPARE(e.tree.removeBranch(e.id, blend), std::string());
    QCOMPARE(e.tree.removeBranch(e.id, "b"), std::string());
    node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(2));
    QCOMPARE(node->targets.size(), withA.size());
    for (size_t t = 0; t < withA.size(); ++t)
        QCOMPARE(node->targets[t].at, withA[t].at);
    QCOMPARE(differingFrames(e.tree.play(e.id, "a"), a, 0, a.frameCount() - 1), std::string());
    QCOMPARE(differingFrames(e.tree.play(e.id), main, 0, main.frameCount() - 1), std::string());
}

void TestMotionEdit::editAtTheRangeEnd()
{
    Fixture e = fixture(Pca3);
    MotionEdit edit;
    edit.mode = PoseTreeBranch::Mode::Displace;
    edit.from = 0;
    edit.frame = 0;
    edit.to = 30;
    edit.pose = raisedArm(e.motion, kFirst);
    edit.at = besideThePath(e, edit.frame);
    edit.branch = "start";
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const Motion branch = e.tree.play(e.id, "start");
    QVERIFY(samePose(branch.pose(0), edit.pose));
    QVERIFY(samePose(branch.pose(40), e.motion.pose(kFirst + 40)));
}

void TestMotionEdit::furtherEditsContinueTheBranch_data()
{
    addEmbeddedAndKeyframeRows();
}

void TestMotionEdit::furtherEditsContinueTheBranch()
{
    QFETCH(int, kind);
    Fixture e = fixture(static_cast<Kind>(kind));
    const Motion main = e.tree.play(e.id);
    const MotionEdit edit = raisedArmEdit(e, 20, 40, 60, "a");
    QCOMPARE(editMotion(e.tree, e.id, edit), std::string());
    const Motion first = e.tree.play(e.id, "a");
    const size_t firstTargets = e.tree.node(e.id)->targets.size();
    const std::vector<Eigen::Vector3d> firstKeys = e.tree.node(e.id)->branches.front().track.positions();

    MotionEdit further = edit;
    further.mode = PoseTreeBranch::Mode::Displace;
    further.from = 90;
    further.frame = 110;
    further.to = 130;
    further.pose = e.motion.pose(e.first + 5);
    further.at = besideThePath(e, further.frame);
    const std::string error = editMotion(e.tree, e.id, further);
    QVERIFY2(error.empty(), error.c_str());
    const PoseTreeNode* node = e.tree.node(e.id);
    QCOMPARE(node->branches.size(), size_t(1));
    const PoseTreeBranch& branch = node->branches.front();
    QCOMPARE(branch.firstFrame, node->firstFrame + 20);
    QCOMPARE(branch.lastFrame, node->firstFrame + 130);
    QVERIFY(branch.mode == PoseTreeBranch::Mode::Interpolate);  // the branch's own, from its first edit
    QVERIFY(node->targets.size() > firstTargets);
    // The path of the first edit stays key for key; the further edit hits its pose.
    const std::vector<Eigen::Vector3d>& keys = branch.track.positions();
    for (size_t f = 0; f < keys.size(); ++f)
        if (f <= 90 || f >= 130)
            QCOMPARE(keys[f], firstKeys[f]);
    const Motion both = e.tree.play(e.id, "a");
    QVERIFY(rotationDifference(both.pose(110), further.pose) < 1e-12);
    QVERIFY(rotationDifference(both.pose(40), edit.pose) < 1e-12);
    QCOMPARE(differingFrames(both, main, 0, 19), std::string());
    QCOMPARE(differingFrames(both, main, 131, main.frameCount() - 1), std::string());
    if (kind == Pca3)  // every frame of the first edit's path outside its stretch is a target of the clip
        QCOMPARE(differingFrames(both, first, 61, 89), std::string());

    // A blend has no targets of its own to edit further, and a branch a blend
    // draws on is not edited under it.
    QCOMPARE(blendBranches(e.tree, e.id, "a", "", 0.5, "mix"), std::string());
    further.branch = "mix";
    QVERIFY(editMotion(e.tree, e.id, further).find("blend") != std::string::npos);
    further.branch = "a";
    QVERIFY(editMotion(e.tree, e.id, further).find("delete it first") != std::string::npos);
    QCOMPARE(e.tree.node(e.id)->branches.size(), size_t(2));
}

void TestMotionEdit::badEditsAreRefused()
{
    Fixture e = fixture(Pca3);
    MotionEdit edit;
    edit.from = 10;
    edit.frame = 20;
    edit.to = 30;
    edit.pose = e.motion.pose(kFirst);
    edit.at = besideThePath(e, edit.frame);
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
    // A blend may only draw on branches the node has.
    PoseTreeBranch blend;
    blend.name = "mix";
    blend.lastFrame = 5;
    blend.sources = {"ok", "nowhere"};
    QVERIFY(e.tree.addBranch(e.id, blend, {}).find("\"nowhere\"") != std::string::npos);
    QCOMPARE(e.tree.node(e.id)->branches.size(), size_t(1));
}

QTEST_GUILESS_MAIN(TestMotionEdit)
#include "test_motionedit.moc"
