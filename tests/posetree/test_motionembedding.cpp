// Motion embedding (Spatial pose trees, §4.1): an embedded clip plays back exactly.

#include "embeddingtestutil.h"

#include <posetree/motionembedding.h>

#include <motion/forwardkinematics.h>

#include <testdata.h>

#include <QtTest>

using namespace kinema;
using namespace kinema::test;

Q_DECLARE_METATYPE(EmbeddingOptions::Layout)

namespace {

// Debug builds solve dense systems slowly: a window of each clip keeps the
// whole class within seconds while covering every skeleton.
constexpr int kWindow = 150;

int windowStart(const Motion& motion)
{
    return std::max(0, motion.frameCount() / 3 - kWindow / 2);
}

}  // namespace

class TestMotionEmbedding : public QObject {
    Q_OBJECT

private slots:
    void playsBackExactly_data();
    void playsBackExactly();
    void wholeClipPlaysBack();
    void jointPathFollowsTheJoint();
    void stillFramesShareATarget();
    void coincidentLayoutIsNudged();
    void farLayoutIsPlacedAsANearOne();
    void badInputIsRefused();
    void progressAndCancel();
};

void TestMotionEmbedding::playsBackExactly_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<EmbeddingOptions::Layout>("layout");
    for (const char* clip : kAllClips) {
        QTest::newRow((std::string(clip) + " pca2").c_str()) << QString(clip) << EmbeddingOptions::Layout::Pca2;
        QTest::newRow((std::string(clip) + " pca3").c_str()) << QString(clip) << EmbeddingOptions::Layout::Pca3;
        QTest::newRow((std::string(clip) + " joint").c_str()) << QString(clip) << EmbeddingOptions::Layout::JointPath;
    }
}

void TestMotionEmbedding::playsBackExactly()
{
    QFETCH(QString, clip);
    QFETCH(EmbeddingOptions::Layout, layout);
    const Motion motion = loadClip(clip);
    SpatialPoseTree tree = treeWithClip(motion, clip.toStdString());
    EmbeddingOptions options;
    options.layout = layout;
    // A hand: it holds still at times and crosses its own path, the hard case for a joint layout.
    options.joint = std::max(0, motion.skeleton().roleJoint(JointRole::RightHand));
    options.first = windowStart(motion);
    options.last = std::min(motion.frameCount() - 1, options.first + kWindow - 1);
    PoseTreeNodeId id = kNoPoseTreeNode;
    const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id);
    QVERIFY2(error.empty(), error.c_str());
    const PoseTreeNode* node = tree.node(id);
    QVERIFY(node);
    QCOMPARE(node->dims, layout == EmbeddingOptions::Layout::Pca2 ? 2 : 3);
    QCOMPARE(node->clip, 0);
    QCOMPARE(node->firstFrame, options.first);
    QCOMPARE(node->cursor.keyCount(), options.last - options.first + 1);
    for (const PoseTarget& target : node->targets) {
        QVERIFY(target.pose);
        QCOMPARE(target.sourceClip, 0);
        QVERIFY(target.sourceFrame >= options.first && target.sourceFrame <= options.last);
    }

    const Motion played = tree.play(id);
    QCOMPARE(played.frameCount(), options.last - options.first + 1);
    const PlaybackError e = playbackError(motion, options.first, played);
    QVERIFY2(e.rotation < 1e-9, qPrintable(QString("rotation off by %1 rad").arg(e.rotation)));
    QVERIFY2(e.translation < 1e-9, qPrintable(QString("translation off by %1 of the height").arg(e.translation)));
}

void TestMotionEmbedding::wholeClipPlaysBack()
{
    // A whole clip, not a window: the run (86 frames) and the walk (599).
    for (const char* clip : {"run_cmu_02_03_iclone.bvh", "walk_cmu_05_01.bvh"}) {
        const Motion motion = loadClip(clip);
        SpatialPoseTree tree = treeWithClip(motion, clip);
        PoseTreeNodeId id = kNoPoseTreeNode;
        const std::string error = embedMotion(tree, 0, {}, kNoPoseTreeNode, &id);
        QVERIFY2(error.empty(), error.c_str());
        QCOMPARE(tree.root(), id);
        const Motion played = tree.play(id);
        QCOMPARE(played.frameCount(), motion.frameCount());
        const PlaybackError e = playbackError(motion, 0, played);
        QVERIFY2(e.rotation < 1e-9, qPrintable(QString("%1: rotation off by %2").arg(clip).arg(e.rotation)));
        QVERIFY2(e.translation < 1e-9, qPrintable(QString("%1: translation off by %2").arg(clip).arg(e.translation)));
        // The cursor sits on each frame's target at that frame's time.
        const PoseTreeNode* node = tree.node(id);
        for (const PoseTarget& target : node->targets) {
            const double t = CursorTrack::frameTime(target.sourceFrame, tree.frameTime());
            QCOMPARE(node->cursor.at(t), target.at);
        }
    }
}

void TestMotionEmbedding::jointPathFollowsTheJoint()
{
    const Motion motion = loadClip("walk_cmu_05_01.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    EmbeddingOptions options;
    options.layout = EmbeddingOptions::Layout::JointPath;
    options.joint = motion.skeleton().roleJoint(JointRole::Head);
    QVERIFY(options.joint >= 0);
    options.first = 100;
    options.last = 199;
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(embedMotion(tree, 0, options, kNoPoseTreeNode, &id), std::string());
    const PoseTreeNode* node = tree.node(id);
    const double extent = motion.skeleton().height() * 10.0;
    int onPath = 0;
    for (const PoseTarget& target : node->targets) {
        const Eigen::Vector3d head = forwardKinematics(motion, target.sourceFrame)[static_cast<size_t>(options.joint)];
        // Only a nudge (a thousandth of the layout) may move a target off the path.
        QVERIFY((target.at - head).norm() < 1e-2 * extent);
        onPath += target.at == head ? 1 : 0;
    }
    QVERIFY(onPath > static_cast<int>(node->targets.size()) * 9 / 10);
}

void TestMotionEmbedding::stillFramesShareATarget()
{
    // A clip that holds still for 40 frames in the middle.
    const Motion source = loadClip("walk_cmu_05_01.bvh");
    Motion motion(source.skeleton(), 160, source.frameTime());
    for (int f = 0; f < 160; ++f)
        motion.setPose(f, source.pose(f < 60 ? f : f < 100 ? 60 : f - 39));
    for (auto layout : {EmbeddingOptions::Layout::Pca2, EmbeddingOptions::Layout::JointPath}) {
        SpatialPoseTree tree = treeWithClip(motion);
        EmbeddingOptions options;
        options.layout = layout;
        options.joint = 0;
        PoseTreeNodeId id = kNoPoseTreeNode;
        const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id);
        QVERIFY2(error.empty(), error.c_str());
        QCOMPARE(static_cast<int>(tree.node(id)->targets.size()), 160 - 39);
        const PlaybackError e = playbackError(motion, 0, tree.play(id));
        QVERIFY(e.rotation < 1e-9);
        QVERIFY(e.translation < 1e-9);
    }
}

void TestMotionEmbedding::coincidentLayoutIsNudged()
{
    // The second half repeats the first turned about the up axis: the
    // root-aligned features, and so the PCA layout, coincide, the poses differ.
    const Motion source = loadClip("walk_cmu_05_01.bvh");
    const int half = 80;
    Motion motion(source.skeleton(), 2 * half, source.frameTime());
    const Ground ground = estimateGround(source);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(1.0, Eigen::Vector3d::Unit(ground.upAxis)));
    for (int f = 0; f < half; ++f) {
        Pose pose = source.pose(200 + f);
        motion.setPose(f, pose);
        pose.rotations[0] = turn * pose.rotations[0];
        pose.translations[0] = turn * pose.translations[0];
        motion.setPose(half + f, pose);
    }
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    const std::string error = embedMotion(tree, 0, {}, kNoPoseTreeNode, &id);
    QVERIFY2(error.empty(), error.c_str());
    QCOMPARE(static_cast<int>(tree.node(id)->targets.size()), 2 * half);
    const PlaybackError e = playbackError(motion, 0, tree.play(id));
    QVERIFY2(e.rotation < 1e-9, qPrintable(QString::number(e.rotation)));
    QVERIFY2(e.translation < 1e-9, qPrintable(QString::number(e.translation)));
}

void TestMotionEmbedding::farLayoutIsPlacedAsANearOne()
{
    // The root's path as the layout: 12 frames a centimetre apart, 100 km
    // (in cm) from the origin. A point there over the separation (a
    // thousandth of the path's extent) is 1e10, once a grid cell number
    // beyond int (undefined behaviour); the placement must be the near one,
    // moved.
    const Motion source = loadClip("walk_cmu_05_01.bvh");
    auto placed = [&](const Eigen::Vector3d& start) {
        Motion motion(source.skeleton(), 12, source.frameTime());
        for (int f = 0; f < motion.frameCount(); ++f) {
            Pose pose = source.pose(100 + f);
            pose.translations[0] = start + Eigen::Vector3d(f / 11.0, 0.0, 0.0);
            motion.setPose(f, pose);
        }
        SpatialPoseTree tree = treeWithClip(motion);
        EmbeddingOptions options;
        options.layout = EmbeddingOptions::Layout::JointPath;
        options.joint = 0;
        PoseTreeNodeId id = kNoPoseTreeNode;
        const std::string error = embedMotion(tree, 0, options, kNoPoseTreeNode, &id);
        if (!error.empty())
            qWarning("%s", error.c_str());
        return error.empty() ? tree.node(id)->targets : std::vector<PoseTarget>{};
    };
    const Eigen::Vector3d far(1e7, 0.0, -1e7);
    const std::vector<PoseTarget> near = placed(Eigen::Vector3d::Zero());
    const std::vector<PoseTarget> moved = placed(far);
    QCOMPARE(near.size(), size_t(12));
    QCOMPARE(moved.size(), near.size());
    for (size_t t = 0; t < near.size(); ++t) {
        QCOMPARE(moved[t].sourceFrame, near[t].sourceFrame);
        const double off = (moved[t].at - far - near[t].at).norm();
        QVERIFY2(off < 1e-6, qPrintable(QString("target %1 off by %2").arg(t).arg(off)));
    }
}

void TestMotionEmbedding::badInputIsRefused()
{
    const Motion motion = loadClip("run_cmu_02_03_iclone.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    EmbeddingOptions options;
    QVERIFY(embedMotion(tree, 3, options, kNoPoseTreeNode).find("no clip 3") != std::string::npos);
    options.first = 50;
    options.last = 40;
    QVERIFY(!embedMotion(tree, 0, options, kNoPoseTreeNode).empty());
    options.first = 0;
    options.last = motion.frameCount();
    QVERIFY(!embedMotion(tree, 0, options, kNoPoseTreeNode).empty());
    options.last = -1;
    options.layout = EmbeddingOptions::Layout::JointPath;
    options.joint = motion.jointCount();
    QVERIFY(embedMotion(tree, 0, options, kNoPoseTreeNode).find("no joint") != std::string::npos);
    QVERIFY(tree.nodeIds().empty());
}

void TestMotionEmbedding::progressAndCancel()
{
    const Motion motion = loadClip("run_cmu_02_03_iclone.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    EmbeddingOptions options;
    double lastFraction = -1.0;
    bool increasing = true;
    options.progress = [&](double f) {
        increasing = increasing && f >= lastFraction;
        lastFraction = f;
        return true;
    };
    QCOMPARE(embedMotion(tree, 0, options, kNoPoseTreeNode), std::string());
    QVERIFY(increasing);
    QVERIFY(lastFraction > 0.99);
    SpatialPoseTree other = treeWithClip(motion);
    options.progress = [](double) { return false; };
    QVERIFY(!embedMotion(other, 0, options, kNoPoseTreeNode).empty());
    QVERIFY(other.nodeIds().empty());
}

QTEST_GUILESS_MAIN(TestMotionEmbedding)
#include "test_motionembedding.moc"
