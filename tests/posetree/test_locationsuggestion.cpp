// Pose location suggestion (Spatial pose trees, §3.1): particle swarm from the
// node's targets for the place whose pose is nearest a new pose.

#include "embeddingtestutil.h"

#include <posetree/motionembedding.h>

#include <motion/forwardkinematics.h>

#include <testdata.h>

#include <QtTest>

using namespace kinema;
using namespace kinema::test;

namespace {

double kovar(const SpatialPoseTree& tree, const Pose& a, const Pose& b)
{
    const Skeleton& skeleton = tree.skeleton();
    std::vector<Eigen::Vector3d> pa = forwardKinematics(skeleton, a), pb = forwardKinematics(skeleton, b);
    double sum = 0.0;
    for (size_t i = 0; i < pa.size(); ++i)
        sum += ((pa[i] - pa[0]) - (pb[i] - pb[0])).norm();
    return sum / double(pa.size()) * 100.0 / skeleton.height();
}

// Key poses on a plane, the in-betweens at their time fractions (the cheap
// placement: the suggestion does not depend on it).
SpatialKeyframeOptions segmentOptions()
{
    SpatialKeyframeOptions options;
    options.inBetween = SpatialKeyframeOptions::InBetween::Segment;
    return options;
}

}  // namespace

class TestLocationSuggestion : public QObject {
    Q_OBJECT

private slots:
    void neverWorseThanTheBestTarget_data();
    void neverWorseThanTheBestTarget();
    void aTargetsOwnPoseIsFoundThere();
    void deterministic();
    void emptyNode();
};

void TestLocationSuggestion::neverWorseThanTheBestTarget_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("frame");
    // Frames that are not key poses: the node has to blend them.
    QTest::newRow("run 23") << QString("run_cmu_02_03_iclone.bvh") << 23;
    QTest::newRow("run 61") << QString("run_cmu_02_03_iclone.bvh") << 61;
    QTest::newRow("walk 155") << QString("walk_cmu_05_01.bvh") << 155;
}

void TestLocationSuggestion::neverWorseThanTheBestTarget()
{
    QFETCH(QString, clip);
    QFETCH(int, frame);
    const Motion motion = loadClip(clip);
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(buildSpatialKeyframes(tree, 0, segmentOptions(), kNoPoseTreeNode, &id), std::string());
    const Pose wanted = motion.pose(frame);
    const LocationSuggestion s = suggestLocation(tree, id, wanted);
    QVERIFY(s.at.allFinite());
    QCOMPARE(s.at.z(), 0.0);  // a 2D node
    double bestTarget = std::numeric_limits<double>::max();
    for (const PoseTarget& target : tree.node(id)->targets)
        bestTarget = std::min(bestTarget, kovar(tree, tree.poseAt(id, target.at, 0.0), wanted));
    QVERIFY2(s.error <= bestTarget + 1e-12, qPrintable(QString("%1 vs %2").arg(s.error).arg(bestTarget)));
    // The reported error is the pose the node gives there.
    QVERIFY(std::abs(kovar(tree, tree.poseAt(id, s.at, 0.0), wanted) - s.error) < 1e-9);
}

void TestLocationSuggestion::aTargetsOwnPoseIsFoundThere()
{
    const Motion motion = loadClip("run_cmu_02_03_iclone.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(buildSpatialKeyframes(tree, 0, segmentOptions(), kNoPoseTreeNode, &id), std::string());
    const PoseTarget& target = tree.node(id)->targets[2];
    const LocationSuggestion s = suggestLocation(tree, id, *target.pose);
    QVERIFY(s.error < 1e-9);
}

void TestLocationSuggestion::deterministic()
{
    const Motion motion = loadClip("run_cmu_02_03_iclone.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(buildSpatialKeyframes(tree, 0, segmentOptions(), kNoPoseTreeNode, &id), std::string());
    const LocationSuggestion a = suggestLocation(tree, id, motion.pose(40), 0.0, 7);
    const LocationSuggestion b = suggestLocation(tree, id, motion.pose(40), 0.0, 7);
    QCOMPARE(a.at, b.at);
    QCOMPARE(a.error, b.error);
}

void TestLocationSuggestion::emptyNode()
{
    const Motion motion = loadClip("run_cmu_02_03_iclone.bvh");
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(tree.addNode("empty", 2, kNoPoseTreeNode, &id), std::string());
    const LocationSuggestion s = suggestLocation(tree, id, motion.pose(0));
    QVERIFY(s.at.isZero());
    QVERIFY(!suggestLocation(tree, 42, motion.pose(0)).at.hasNaN());
}

QTEST_GUILESS_MAIN(TestLocationSuggestion)
#include "test_locationsuggestion.moc"
