#include <posetree/hierarchysplit.h>

#include "treetestsupport.h"

#include <testdata.h>

#include <QTest>

#include <cmath>
#include <map>

using namespace kinema;

namespace {

using test::samePose;

// A node of sparse poses from a clip: every `step`-th frame, laid out on a
// spiral so no two positions coincide.
SpatialPoseTree sparseTree(const std::shared_ptr<const Motion>& clip, int dims, int step, PoseTreeNodeId* node)
{
    SpatialPoseTree tree(clip->skeleton());
    tree.setFrameTime(clip->frameTime());
    tree.addClip({"clip.bvh", clip});
    tree.addNode("poses", dims, kNoPoseTreeNode, node);
    std::vector<PoseTarget> targets;
    for (int f = 0, i = 0; f < clip->frameCount(); f += step, ++i) {
        PoseTarget t;
        t.at = Eigen::Vector3d(std::cos(0.7 * i) * (1 + 0.1 * i), std::sin(0.7 * i) * (1 + 0.1 * i),
                               dims == 3 ? 0.05 * i : 0.0);
        t.pose = clip->pose(f);
        t.sourceClip = 0;
        t.sourceFrame = f;
        targets.push_back(std::move(t));
    }
    const std::string problem = tree.addTargets(*node, std::move(targets));
    if (!problem.empty())
        qFatal("%s", problem.c_str());
    return tree;
}

}  // namespace

class TestHierarchySplit : public QObject {
    Q_OBJECT

private slots:
    void everyTargetInExactlyOneChildAtItsPosition_data()
    {
        QTest::addColumn<QString>("clip");
        QTest::addColumn<int>("k");
        QTest::addColumn<int>("dims");
        QTest::newRow("walk k3 2D") << "walk_cmu_05_01.bvh" << 3 << 2;
        QTest::newRow("dance k4 3D") << "dance_cmu_05_02.bvh" << 4 << 3;
        QTest::newRow("punch k2 3D") << "punch_cmu_02_05_iclone.bvh" << 2 << 3;
        QTest::newRow("jump k1 2D") << "jump_cmu_01_01.bvh" << 1 << 2;
    }
    void everyTargetInExactlyOneChildAtItsPosition()
    {
        QFETCH(QString, clip);
        QFETCH(int, k);
        QFETCH(int, dims);
        const auto motion = std::make_shared<const Motion>(test::loadClip(clip));
        PoseTreeNodeId node;
        SpatialPoseTree tree = sparseTree(motion, dims, std::max(1, motion->frameCount() / 40), &node);
        const std::vector<PoseTarget> before = tree.node(node)->targets;
        int heard = 0;
        tree.setListener([&](const PoseTreeChange&) { ++heard; });

        std::vector<PoseTreeNodeId> children;
        QCOMPARE(splitNode(tree, node, k, {}, &children), std::string());
        QVERIFY(heard > 0);
        QCOMPARE(int(children.size()), k);
        QCOMPARE(tree.node(node)->children, children);

        // Each original target in exactly one child, same position, same pose.
        std::map<int, int> found;  // source frame -> times found
        for (PoseTreeNodeId child : children) {
            const PoseTreeNode* c = tree.node(child);
            QVERIFY(!c->targets.empty());
            QCOMPARE(c->dims, dims);
            QCOMPARE(c->parent, node);
            for (const PoseTarget& t : c->targets) {
                const auto original = std::find_if(before.begin(), before.end(),
                                                   [&](const PoseTarget& b) { return b.sourceFrame == t.sourceFrame; });
                QVERIFY(original != before.end());
                QCOMPARE(t.at, original->at);
                QVERIFY(samePose(*t.pose, *original->pose));
                ++found[t.sourceFrame];
            }
        }
        QCOMPARE(found.size(), before.size());
        for (const auto& [frame, count] : found)
            QVERIFY2(count == 1, qPrintable(QString("frame %1 in %2 children").arg(frame).arg(count)));

        // The parent: one target per child, at the centroid of the child's
        // targets; there it gives the child's current output.
        const PoseTreeNode* parent = tree.node(node);
        QCOMPARE(parent->targets.size(), children.size());
        for (size_t c = 0; c < children.size(); ++c) {
            const PoseTarget& feed = parent->targets[c];
            QCOMPARE(feed.child, children[c]);
            Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
            for (const PoseTarget& t : tree.node(children[c])->targets)
                centroid += t.at;
            centroid /= double(tree.node(children[c])->targets.size());
            QVERIFY((feed.at - centroid).norm() < 1e-12);
            QVERIFY(samePose(tree.poseAt(node, feed.at, 0.0), tree.evaluate(children[c], 0.0)));
        }
        QCOMPARE(tree.solveAll(), std::string());

        // Similar poses end up together: each pose is nearer (in the
        // clustering distance) its own child's mean than any other child's.
        const Ground ground = estimateGround(*motion);
        std::vector<Eigen::VectorXd> means;
        for (PoseTreeNodeId child : children) {
            Eigen::VectorXd sum;
            for (const PoseTarget& t : tree.node(child)->targets) {
                const Eigen::VectorXd f = poseClusterFeatures(tree.skeleton(), *t.pose, ground);
                sum = sum.size() ? Eigen::VectorXd(sum + f) : f;
            }
            means.push_back(sum / double(tree.node(child)->targets.size()));
        }
        for (size_t c = 0; c < children.size(); ++c)
            for (const PoseTarget& t : tree.node(children[c])->targets) {
                const Eigen::VectorXd f = poseClusterFeatures(tree.skeleton(), *t.pose, ground);
                for (size_t o = 0; o < means.size(); ++o)
                    QVERIFY((f - means[c]).squaredNorm() <= (f - means[o]).squaredNorm() + 1e-9);
            }
    }

    void deterministic()
    {
        const auto motion = std::make_shared<const Motion>(test::loadClip("dance_cmu_05_02.bvh"));
        PoseTreeNodeId a, b;
        SpatialPoseTree first = sparseTree(motion, 2, 20, &a);
        SpatialPoseTree second = sparseTree(motion, 2, 20, &b);
        std::vector<PoseTreeNodeId> ca, cb;
        QCOMPARE(splitNode(first, a, 3, {}, &ca), std::string());
        QCOMPARE(splitNode(second, b, 3, {}, &cb), std::string());
        for (size_t c = 0; c < ca.size(); ++c) {
            const auto& ta = first.node(ca[c])->targets;
            const auto& tb = second.node(cb[c])->targets;
            QCOMPARE(ta.size(), tb.size());
            for (size_t i = 0; i < ta.size(); ++i)
                QCOMPARE(ta[i].sourceFrame, tb[i].sourceFrame);
        }
    }

    void keepsChildAndBranchTargets()
    {
        const auto motion = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
        PoseTreeNodeId node, extra;
        SpatialPoseTree tree = sparseTree(motion, 2, 30, &node);
        tree.addNode("extra", 2, node, &extra);
        PoseTarget pose;
        pose.at = {9, 9, 0};
        pose.pose = motion->pose(3);
        tree.addTarget(extra, pose);
        PoseTarget feed;
        feed.at = {10, -10, 0};
        feed.child = extra;
        QCOMPARE(tree.addTarget(node, feed), std::string());
        PoseTreeBranch branch;
        branch.name = "edit";
        PoseTarget edited = pose;
        edited.at = {-10, 10, 0};
        QCOMPARE(tree.addBranch(node, branch, {edited}), std::string());
        const size_t movable = tree.node(node)->targets.size() - 2;

        std::vector<PoseTreeNodeId> children;
        QCOMPARE(splitNode(tree, node, 2, {}, &children), std::string());
        const PoseTreeNode* parent = tree.node(node);
        QCOMPARE(parent->targets.size(), size_t(4));  // the feed, the branch target, two new children
        QCOMPARE(parent->targets[0].child, extra);
        QCOMPARE(parent->targets[1].branch, std::string("edit"));
        QCOMPARE(tree.node(children[0])->targets.size() + tree.node(children[1])->targets.size(), movable);
    }

    void refusals_data()
    {
        QTest::addColumn<int>("k");
        QTest::addColumn<int>("node");
        QTest::addColumn<QString>("message");
        QTest::newRow("k 0") << 0 << 0 << "into 0";
        QTest::newRow("k beyond the poses") << 1000 << 0 << "into 1000";
        QTest::newRow("unknown node") << 2 << 42 << "no node";
    }
    void refusals()
    {
        QFETCH(int, k);
        QFETCH(int, node);
        QFETCH(QString, message);
        const auto motion = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
        PoseTreeNodeId id;
        SpatialPoseTree tree = sparseTree(motion, 2, 30, &id);
        QCOMPARE(id, 0);
        const size_t targets = tree.node(id)->targets.size();
        const std::string problem = splitNode(tree, node, k);
        QVERIFY2(problem.find(message.toStdString()) != std::string::npos, problem.c_str());
        QCOMPARE(tree.node(id)->targets.size(), targets);
        QCOMPARE(tree.nodeIds().size(), size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestHierarchySplit)
#include "test_hierarchysplit.moc"
