#include <posetree/spatialposetree.h>

#include <motion/forwardkinematics.h>
#include <motion/rotation.h>
#include <synthesis/poseencoding.h>

#include "treetestsupport.h"

#include <testdata.h>

#include <QTest>

#include <cmath>
#include <limits>

using namespace kinema;

namespace {

std::shared_ptr<const Motion> walk()
{
    static const auto clip = std::make_shared<const Motion>(test::loadClip("walk_cmu_05_01.bvh"));
    return clip;
}

SpatialPoseTree treeWithClip(const std::shared_ptr<const Motion>& clip)
{
    SpatialPoseTree tree(clip->skeleton());
    tree.setFrameTime(clip->frameTime());
    const std::string problem = tree.addClip({"walk.bvh", clip});
    if (!problem.empty())
        qFatal("%s", problem.c_str());
    return tree;
}

PoseTarget childTarget(PoseTreeNodeId child, const Eigen::Vector3d& at)
{
    PoseTarget t;
    t.at = at;
    t.child = child;
    return t;
}

using test::samePose;

// Largest joint rotation difference (radians) and translation difference.
double poseDifference(const Pose& a, const Pose& b)
{
    double worst = 0.0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        worst = std::max(worst, angularDistance(a.rotations[j].normalized(), b.rotations[j].normalized()));
    for (size_t t = 0; t < a.translations.size(); ++t)
        worst = std::max(worst, (a.translations[t] - b.translations[t]).norm());
    return worst;
}

CursorTrack line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration)
{
    return CursorTrack({0.0, duration}, {from, to});
}

// A tree like `tree` with node `id`'s targets, nothing solved yet: what a
// fresh solve of them gives.
SpatialPoseTree freshCopy(const std::shared_ptr<const Motion>& clip, const PoseTreeNode& node, PoseTreeNodeId* id)
{
    SpatialPoseTree fresh = treeWithClip(clip);
    fresh.addNode(node.name, node.dims, kNoPoseTreeNode, id);
    if (!fresh.addTargets(*id, node.targets).empty())
        qFatal("the fresh copy refused the targets");
    return fresh;
}

double largestDifference(const SpatialPoseTree& a, PoseTreeNodeId ia, const SpatialPoseTree& b, PoseTreeNodeId ib,
                         const std::vector<Eigen::Vector3d>& probes)
{
    double worst = 0.0;
    for (const Eigen::Vector3d& at : probes)
        worst = std::max(worst, poseDifference(a.poseAt(ia, at, 0.0), b.poseAt(ib, at, 0.0)));
    return worst;
}

bool sameEverywhere(const SpatialPoseTree& a, PoseTreeNodeId ia, const std::vector<Pose>& poses,
                    const std::vector<Eigen::Vector3d>& probes)
{
    for (size_t k = 0; k < probes.size(); ++k)
        if (!samePose(a.poseAt(ia, probes[k], 0.0), poses[k]))
            return false;
    return true;
}

}  // namespace

class TestSpatialPoseTree : public QObject {
    Q_OBJECT

private slots:
    // Root <- child <- grandchild, each with moving cursors: a parent at a
    // child's target gives exactly the child's current output, and anywhere
    // else it gives what a flat space with that output as an explicit pose
    // gives, so the child was evaluated (at this time) before its parent.
    void threeLevelsEvaluateChildrenFirst()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId root, child, grandchild;
        QCOMPARE(tree.addNode("root", 2, kNoPoseTreeNode, &root), std::string());
        QCOMPARE(tree.addNode("child", 2, root, &child), std::string());
        QCOMPARE(tree.addNode("grandchild", 3, child, &grandchild), std::string());
        QCOMPARE(
            tree.addTargets(grandchild, {test::clipTarget(*clip, 30, {0, 0, 0}), test::clipTarget(*clip, 60, {1, 0, 0}),
                                         test::clipTarget(*clip, 90, {0, 1, 1})}),
            std::string());
        QCOMPARE(tree.addTargets(child, {test::clipTarget(*clip, 120, {0, 0, 0}),
                                         test::clipTarget(*clip, 150, {2, 0, 0}), childTarget(grandchild, {1, 1, 0})}),
                 std::string());
        QCOMPARE(tree.addTargets(root, {test::clipTarget(*clip, 180, {0, 0, 0}), childTarget(child, {1, 0, 0}),
                                        test::clipTarget(*clip, 210, {0, 1, 0})}),
                 std::string());
        tree.setCursor(grandchild, line({0, 0, 0}, {1, 1, 1}, 2.0));
        tree.setCursor(child, line({0, 0, 0}, {2, 1, 0}, 2.0));
        tree.setCursor(root, CursorTrack({0.0}, {Eigen::Vector3d(1, 0, 0)}));  // sits on the child's target
        QCOMPARE(tree.nodeIds(), (std::vector<PoseTreeNodeId>{root, child, grandchild}));

        Pose previous;
        for (double t : {0.0, 0.35, 1.0, 1.7}) {
            const Pose g = tree.evaluate(grandchild, t);
            const Pose c = tree.evaluate(child, t);
            QVERIFY(samePose(tree.poseAt(child, {1, 1, 0}, t), g));
            QVERIFY(samePose(tree.evaluate(t), c));
            if (!previous.rotations.empty())
                QVERIFY(poseDifference(previous, c) > 1e-3);  // the child moves, so a stale output would show
            previous = c;

            // The flat equivalent: the same space with the child's current
            // output as an explicit pose, solved from scratch.
            SpatialPoseTree flat = treeWithClip(clip);
            PoseTreeNodeId only;
            flat.addNode("flat", 2, kNoPoseTreeNode, &only);
            PoseTarget fed;
            fed.at = {1, 0, 0};
            fed.pose = c;
            QCOMPARE(flat.addTargets(
                         only, {test::clipTarget(*clip, 180, {0, 0, 0}), fed, test::clipTarget(*clip, 210, {0, 1, 0})}),
                     std::string());
            for (const Eigen::Vector3d& at :
                 {Eigen::Vector3d(0.3, 0.2, 0), Eigen::Vector3d(1 + 1e-7, 0, 0), Eigen::Vector3d(-0.5, 2, 0)})
                QVERIFY2(poseDifference(tree.poseAt(root, at, t), flat.poseAt(only, at, t)) < 1e-9,
                         qPrintable(QString("t %1").arg(t)));
        }
        QCOMPARE(tree.solveAll(), std::string());
    }

    void masksKeepOtherJointsAtTheReference()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId node;
        tree.addNode("arm", 2, kNoPoseTreeNode, &node);
        const Skeleton& skeleton = tree.skeleton();
        JointMask mask(skeleton.jointCount());
        int masked = 0;
        for (int j = 0; j < skeleton.jointCount(); ++j)
            if (skeleton.joint(j).name.find("Left") != std::string::npos &&
                skeleton.joint(j).name.find("Arm") != std::string::npos) {
                mask.set(j);
                ++masked;
            }
        QVERIFY(masked >= 2);
        mask.set(0);  // the root: its translation is masked in too
        QCOMPARE(tree.setMask(node, mask), std::string());
        QCOMPARE(tree.addTargets(node, {test::clipTarget(*clip, 10, {0, 0, 0}), test::clipTarget(*clip, 70, {1, 0, 0}),
                                        test::clipTarget(*clip, 130, {0, 1, 0})}),
                 std::string());
        const Pose reference = clip->pose(10);
        const Pose other = clip->pose(70);
        for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.4, 0.3, 0), Eigen::Vector3d(1, 0, 0)}) {
            const Pose pose = tree.poseAt(node, at, 0.0);
            bool moved = false;
            for (int j = 0; j < skeleton.jointCount(); ++j) {
                const auto jj = static_cast<size_t>(j);
                if (!mask.contains(j))
                    QVERIFY2(pose.rotations[jj].coeffs() == reference.rotations[jj].coeffs(),
                             skeleton.joint(j).name.c_str());
                else
                    moved = moved || angularDistance(pose.rotations[jj], reference.rotations[jj]) > 1e-3;
            }
            QVERIFY(moved);
            for (const Joint& joint : skeleton.joints())
                if (joint.translationSlot >= 0 && !mask.contains(skeleton.findJoint(joint.name)))
                    QCOMPARE(pose.translations[static_cast<size_t>(joint.translationSlot)],
                             reference.translations[static_cast<size_t>(joint.translationSlot)]);
        }
        // At a target: its masked joints, the reference elsewhere.
        const Pose at = tree.poseAt(node, {1, 0, 0}, 0.0);
        const int arm = mask.indices()[1];
        QCOMPARE(at.rotations[static_cast<size_t>(arm)].coeffs(), other.rotations[static_cast<size_t>(arm)].coeffs());
        QCOMPARE(tree.setMask(node, JointMask(3)).empty(), false);  // wrong size refused
    }

    // A hand-built node whose cursor visits each target at its key time:
    // play gives each target's pose at that frame.
    void playHitsEachTargetAtItsKeyTime()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId node;
        tree.addNode("hand-built", 3, kNoPoseTreeNode, &node);
        const std::vector<int> frames{0, 40, 80, 120, 160};
        const std::vector<int> keyFrames{0, 7, 15, 16, 30};
        std::vector<PoseTarget> targets;
        std::vector<double> times;
        std::vector<Eigen::Vector3d> positions;
        for (size_t i = 0; i < frames.size(); ++i) {
            const Eigen::Vector3d at(std::cos(1.3 * i), std::sin(0.7 * i), 0.1 * i);
            targets.push_back(test::clipTarget(*clip, frames[i], at));
            times.push_back(CursorTrack::frameTime(keyFrames[i], tree.frameTime()));
            positions.push_back(at);
        }
        QCOMPARE(tree.addTargets(node, targets), std::string());
        QCOMPARE(tree.setCursor(node, CursorTrack(times, positions)), std::string());
        const Motion played = tree.play(node);
        QCOMPARE(played.frameCount(), keyFrames.back() + 1);
        QCOMPARE(played.frameTime(), tree.frameTime());
        for (size_t i = 0; i < frames.size(); ++i)
            QVERIFY2(samePose(played.pose(keyFrames[i]), clip->pose(frames[i])), qPrintable(QString::number(i)));
        for (int f = 0; f < played.frameCount(); ++f)
            for (const auto& q : played.frameRotations(f))
                QVERIFY(q.coeffs().allFinite());
        // A cancelled play gives nothing; an unknown branch too.
        QCOMPARE(tree.play(node, {}, [](double) { return false; }).frameCount(), 0);
        QCOMPARE(tree.play(node, "nope").frameCount(), 0);
    }

    void rootPathFromClip()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId node;
        tree.addNode("walk", 2, kNoPoseTreeNode, &node);
        QVERIFY(!tree.setRootPathFromClip(node, true).empty());  // no clip embedded yet
        QCOMPARE(
            tree.addTargets(node, {test::clipTarget(*clip, 0, {0, 0, 0}), test::clipTarget(*clip, 100, {1, 0, 0})}),
            std::string());
        QCOMPARE(tree.setEmbedding(node, 0, 0), std::string());
        QVERIFY(!tree.setEmbedding(node, 0, clip->frameCount()).empty());
        QVERIFY(!tree.setEmbedding(node, 3, 0).empty());
        QCOMPARE(tree.setRootPathFromClip(node, true), std::string());
        const Ground ground = estimateGround(*clip);
        const int slot = tree.skeleton().joint(0).translationSlot;
        QVERIFY(slot >= 0);
        for (int frame : {0, 13, 57}) {
            const double t = CursorTrack::frameTime(frame, tree.frameTime());
            const Pose blended = tree.poseAt(node, {0.5, 0.2, 0}, t);
            const Eigen::Vector3d root = blended.translations[static_cast<size_t>(slot)];
            for (int axis = 0; axis < 3; ++axis) {
                if (axis == ground.upAxis)
                    continue;
                QCOMPARE(root[axis], clip->rootTranslation(frame)[axis]);
            }
        }
        QCOMPARE(tree.setRootPathFromClip(node, false), std::string());
        const Pose plain = tree.poseAt(node, {0, 0, 0}, CursorTrack::frameTime(57, tree.frameTime()));
        QVERIFY(samePose(plain, clip->pose(0)));
    }

    void editsRefused_data()
    {
        QTest::addColumn<QString>("edit");
        QTest::addColumn<QString>("message");
        QTest::newRow("nan position") << "nan"
                                      << "not finite";
        QTest::newRow("infinite position") << "inf"
                                           << "not finite";
        QTest::newRow("pose of another layout") << "layout"
                                                << "rotations";
        QTest::newRow("coincident positions") << "coincident"
                                              << "coincides";
        QTest::newRow("coincident within a batch") << "coincident batch"
                                                   << "coincides";
        QTest::newRow("dangling child") << "dangling"
                                        << "not a child";
        QTest::newRow("child fed twice") << "fed twice"
                                         << "already feeds";
        QTest::newRow("pose and child") << "both"
                                        << "exactly one";
        QTest::newRow("duplicate root") << "root"
                                        << "already has a root";
        QTest::newRow("unknown node") << "unknown"
                                      << "no node";
        QTest::newRow("nan quaternion") << "nan quaternion"
                                        << "quaternion";
        QTest::newRow("unknown branch") << "branch"
                                        << "no branch";
        QTest::newRow("bad dims") << "dims"
                                  << "2 or 3";
        QTest::newRow("move onto another") << "move"
                                           << "coincide";
        QTest::newRow("move to nan") << "move nan"
                                     << "not finite";
        QTest::newRow("duplicate branch") << "duplicate branch"
                                          << "already a branch";
        QTest::newRow("clip of another skeleton") << "clip"
                                                  << "another skeleton";
        QTest::newRow("path of no clip") << "clip path"
                                         << "no clip 1";
    }
    void editsRefused()
    {
        QFETCH(QString, edit);
        QFETCH(QString, message);
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId root, child, other;
        tree.addNode("root", 2, kNoPoseTreeNode, &root);
        tree.addNode("child", 2, root, &child);
        tree.addNode("other", 2, child, &other);
        tree.addTargets(child, {test::clipTarget(*clip, 5, {0, 0, 0})});
        tree.addTargets(root, {test::clipTarget(*clip, 0, {0, 0, 0}), test::clipTarget(*clip, 9, {1, 0, 0}),
                               childTarget(child, {2, 0, 0})});
        PoseTreeBranch branch;
        branch.name = "b";
        branch.lastFrame = 3;
        tree.addBranch(root, branch, {});
        const Pose before = tree.poseAt(root, {0.5, 0.5, 0}, 0.0);
        int changes = 0;
        tree.setListener([&](const PoseTreeChange&) { ++changes; });
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::string problem;
        if (edit == "nan")
            problem = tree.addTarget(root, test::clipTarget(*clip, 3, {nan, 0, 0}));
        else if (edit == "inf")
            problem = tree.addTarget(root, test::clipTarget(*clip, 3, {0, HUGE_VAL, 0}));
        else if (edit == "layout") {
            PoseTarget t = test::clipTarget(*clip, 3, {3, 3, 0});
            t.pose->rotations.pop_back();
            problem = tree.addTarget(root, t);
        } else if (edit == "coincident")
            problem = tree.addTarget(root, test::clipTarget(*clip, 3, {1, 1e-12, 0}));
        else if (edit == "coincident batch")
            problem =
                tree.addTargets(root, {test::clipTarget(*clip, 3, {5, 5, 0}), test::clipTarget(*clip, 4, {5, 5, 0})});
        else if (edit == "dangling")
            problem = tree.addTarget(root, childTarget(other, {4, 4, 0}));
        else if (edit == "fed twice")
            problem = tree.addTarget(root, childTarget(child, {4, 4, 0}));
        else if (edit == "both") {
            PoseTarget t = test::clipTarget(*clip, 3, {3, 3, 0});
            t.child = child;
            problem = tree.addTarget(root, t);
        } else if (edit == "root")
            problem = tree.addNode("second root", 2, kNoPoseTreeNode);
        else if (edit == "unknown")
            problem = tree.addTarget(99, test::clipTarget(*clip, 3, {3, 3, 0}));
        else if (edit == "nan quaternion") {
            PoseTarget t = test::clipTarget(*clip, 3, {3, 3, 0});
            t.pose->rotations[2].w() = nan;
            problem = tree.addTarget(root, t);
        } else if (edit == "branch") {
            PoseTarget t = test::clipTarget(*clip, 3, {3, 3, 0});
            t.branch = "missing";
            problem = tree.addTarget(root, t);
        } else if (edit == "dims")
            problem = tree.addNode("flat", 1, root);
        else if (edit == "move")
            problem = tree.moveTarget(root, 0, {1, 0, 0});
        else if (edit == "move nan")
            problem = tree.moveTarget(root, 0, {nan, 0, 0});
        else if (edit == "duplicate branch")
            problem = tree.addBranch(root, branch, {test::clipTarget(*clip, 3, {3, 3, 0})});
        else if (edit == "clip") {
            auto run = std::make_shared<const Motion>(test::loadClip("run_cmu_02_03_iclone.bvh"));
            problem = tree.addClip({"run.bvh", run});
        } else if (edit == "clip path")
            problem = tree.setClipPath(1, "elsewhere.bvh");
        QVERIFY2(problem.find(message.toStdString()) != std::string::npos, problem.c_str());
        QCOMPARE(changes, 0);
        QCOMPARE(tree.node(root)->targets.size(), size_t(3));
        QCOMPARE(tree.node(root)->branches.size(), size_t(1));
        QCOMPARE(tree.nodeIds().size(), size_t(3));
        QCOMPARE(tree.clips().size(), size_t(1));
        QCOMPARE(tree.clips()[0].path, std::string("walk.bvh"));
        QVERIFY(samePose(tree.poseAt(root, {0.5, 0.5, 0}, 0.0), before));
        // A clip's path says where its file is; the motion and the poses stay.
        QCOMPARE(tree.setClipPath(0, "takes/walk.bvh"), std::string());
        QCOMPARE(tree.clips()[0].path, std::string("takes/walk.bvh"));
        QCOMPARE(tree.clips()[0].motion.get(), clip.get());
        QVERIFY(samePose(tree.poseAt(root, {0.5, 0.5, 0}, 0.0), before));
    }

    void listenerHearsEachEdit()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        std::vector<PoseTreeChange> heard;
        tree.setListener([&](const PoseTreeChange& c) { heard.push_back(c); });
        PoseTreeNodeId root, child;
        tree.addNode("root", 2, kNoPoseTreeNode, &root);
        tree.addNode("child", 2, root, &child);
        tree.addTarget(root, test::clipTarget(*clip, 0, {0, 0, 0}));
        tree.setCursor(root, line({0, 0, 0}, {1, 0, 0}, 1.0));
        tree.renameNode(child, "renamed");
        PoseTreeBranch branch;
        branch.name = "edit";
        tree.addBranch(root, branch, {test::clipTarget(*clip, 4, {1, 1, 0})});
        QCOMPARE(tree.node(root)->targets.back().branch, std::string("edit"));
        tree.removeBranch(root, "edit");
        QCOMPARE(tree.node(root)->targets.size(), size_t(1));
        tree.removeNode(child);
        using K = PoseTreeChange::Kind;
        const std::vector<std::pair<K, PoseTreeNodeId>> expected{
            {K::NodeAdded, root},       {K::NodeAdded, child},     {K::NodeChanged, root},
            {K::TargetsChanged, root},  {K::CursorChanged, root},  {K::NodeChanged, child},
            {K::BranchesChanged, root}, {K::TargetsChanged, root}, {K::BranchesChanged, root},
            {K::TargetsChanged, root},  {K::NodeRemoved, child},   {K::NodeChanged, root}};
        QCOMPARE(heard.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) {
            QVERIFY2(heard[i].kind == expected[i].first, qPrintable(QString::number(i)));
            QCOMPARE(heard[i].node, expected[i].second);
        }
        // A copy has the nodes but not the listener.
        SpatialPoseTree copy = tree;
        copy.renameNode(root, "copy");
        QCOMPARE(heard.size(), expected.size());
        QCOMPARE(tree.node(root)->name, std::string("root"));
    }

    // Edits after a solve (bordered update, new values, moves, removals)
    // give what solving the edited space from scratch gives.
    void editsAfterSolveMatchAFreshSolve()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId root, child;
        tree.addNode("root", 3, kNoPoseTreeNode, &root);
        tree.addNode("child", 3, root, &child);
        tree.addTargets(child, {test::clipTarget(*clip, 5, {0, 0, 0}), test::clipTarget(*clip, 25, {1, 0, 0})});
        tree.setCursor(child, line({0, 0, 0}, {1, 0, 0}, 1.0));
        std::vector<PoseTarget> targets;
        for (int i = 0; i < 12; ++i)
            targets.push_back(test::clipTarget(*clip, 10 * i, {std::cos(i), std::sin(i), 0.1 * i}));
        tree.addTargets(root, targets);
        QCOMPARE(tree.solveAll(), std::string());
        const Eigen::Vector3d probe(0.2, 0.1, 0.4);
        const Pose solvedBefore = tree.poseAt(root, probe, 0.5);
        const SpatialPoseTree snapshot = tree;  // keeps its solved interpolators
        QVERIFY(samePose(snapshot.poseAt(root, probe, 0.5), solvedBefore));

        QCOMPARE(tree.addTargets(root, {test::clipTarget(*clip, 200, {2, 2, 2}), childTarget(child, {-1, 0, 1})}),
                 std::string());
        QCOMPARE(tree.setTargetPose(root, 3, clip->pose(250)), std::string());
        QCOMPARE(tree.moveTarget(root, 5, {0.5, 0.5, 0.5}), std::string());
        QCOMPARE(tree.removeTarget(root, 7), std::string());
        const Pose edited = tree.poseAt(root, probe, 0.5);
        QVERIFY(poseDifference(edited, solvedBefore) > 1e-4);

        SpatialPoseTree fresh = treeWithClip(clip);
        PoseTreeNodeId freshRoot, freshChild;
        fresh.addNode("root", 3, kNoPoseTreeNode, &freshRoot);
        fresh.addNode("child", 3, freshRoot, &freshChild);
        fresh.addTargets(freshChild, tree.node(child)->targets);
        fresh.setCursor(freshChild, tree.node(child)->cursor);
        std::vector<PoseTarget> same = tree.node(root)->targets;
        for (PoseTarget& t : same)
            if (t.child == child)
                t.child = freshChild;
        QCOMPARE(fresh.addTargets(freshRoot, same), std::string());
        for (double t : {0.0, 0.5, 1.0})
            QVERIFY(poseDifference(tree.poseAt(root, probe, t), fresh.poseAt(freshRoot, probe, t)) < 1e-8);
        QVERIFY(samePose(snapshot.poseAt(root, probe, 0.5), solvedBefore));  // the copy did not change
        // The child's target position gives the child's output exactly.
        QVERIFY(samePose(tree.poseAt(root, {-1, 0, 1}, 0.3), tree.evaluate(child, 0.3)));
    }

    void emptyAndRemovedNodes()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId root, child;
        tree.addNode("root", 2, kNoPoseTreeNode, &root);
        const Pose rest = tree.evaluate(0.0);  // no targets: the rest pose
        QCOMPARE(rest.rotations.size(), size_t(tree.skeleton().jointCount()));
        for (const auto& q : rest.rotations)
            QCOMPARE(q.coeffs(), Eigen::Quaterniond::Identity().coeffs());
        tree.addNode("child", 2, root, &child);
        tree.addTarget(child, test::clipTarget(*clip, 20, {0, 0, 0}));
        tree.addTarget(root, childTarget(child, {0, 0, 0}));
        tree.addTarget(root, test::clipTarget(*clip, 40, {1, 0, 0}));
        // The root's reference comes through its first target, the child.
        QVERIFY(samePose(tree.poseAt(root, {0, 0, 0}, 0.0), clip->pose(20)));
        QCOMPARE(tree.removeNode(child), std::string());
        QCOMPARE(tree.node(root)->targets.size(), size_t(1));
        QVERIFY(poseDifference(tree.evaluate(0.0), clip->pose(40)) < 1e-12);  // one target: constant
        QCOMPARE(tree.removeNode(root), std::string());
        QCOMPARE(tree.root(), kNoPoseTreeNode);
        QCOMPARE(tree.addNode("new root", 3, kNoPoseTreeNode), std::string());
    }

    // The batch form a search uses: a cursor on a target gives its pose bit
    // for bit, one between targets agrees with poseAt to single precision's
    // share, a cursor that is no place gives the reference, and child-fed
    // targets re-blend their current output as in poseAt.
    void batchPosesAgreeWithPoseAt()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId root, child;
        QCOMPARE(tree.addNode("root", 2, kNoPoseTreeNode, &root), std::string());
        QCOMPARE(tree.addNode("child", 2, root, &child), std::string());
        QCOMPARE(
            tree.addTargets(child, {test::clipTarget(*clip, 10, {0, 0, 0}), test::clipTarget(*clip, 50, {1, 0, 0})}),
            std::string());
        tree.setCursor(child, line({0, 0, 0}, {1, 0, 0}, 2.0));
        QCOMPARE(
            tree.addTargets(root, {test::clipTarget(*clip, 100, {0, 0, 0}), test::clipTarget(*clip, 130, {2, 0, 0}),
                                   test::clipTarget(*clip, 160, {0, 2, 0}), childTarget(child, {2, 2, 0})}),
            std::string());
        Eigen::Matrix3Xd cursors(3, 5);
        cursors << 2, 0.5, 1.2, std::nan(""), 2, 0, 0.7, 1.9, 0, 2, 0, 0, 0, 0, 0;
        const double time = 0.7;
        const std::vector<Pose> batch = tree.posesAtApproximately(root, cursors, time);
        QCOMPARE(batch.size(), size_t(5));
        QVERIFY(samePose(batch[0], tree.poseAt(root, cursors.col(0), time)));  // on a target: exact
        QVERIFY(samePose(batch[4], tree.poseAt(root, cursors.col(4), time)));  // on the child's target
        for (int c : {1, 2})
            QVERIFY2(
                poseDifference(batch[static_cast<size_t>(c)], tree.poseAt(root, cursors.col(c), time)) < 1e-3,
                std::to_string(poseDifference(batch[static_cast<size_t>(c)], tree.poseAt(root, cursors.col(c), time)))
                    .c_str());
        QVERIFY(samePose(batch[3], tree.poseAt(root, cursors.col(3), time)));  // no place: the reference
        // The child moves with time and the batch follows it.
        const std::vector<Pose> later = tree.posesAtApproximately(root, cursors, 1.9);
        QVERIFY(samePose(later[4], tree.evaluate(child, 1.9)));
        QVERIFY(poseDifference(later[2], batch[2]) > 1e-3);
    }

    // Moving targets of a solved node (a drag of one, the reference target,
    // the last one) and re-posing one: each state what a fresh solve of the
    // node gives, the moves undone in reverse order give back what the node
    // played before them, bit for bit.
    void targetEditsUpdateTheSolve()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId id;
        QCOMPARE(tree.addNode("path", 3, kNoPoseTreeNode, &id), std::string());
        const int n = std::min(200, clip->frameCount());
        std::vector<PoseTarget> targets;
        std::vector<Eigen::Vector3d> probes, keys;
        std::vector<double> times;
        for (int i = 0; i < n; ++i) {
            const double t = 0.2 * i, r = 1.0 + 0.02 * i;
            targets.push_back(test::clipTarget(*clip, i, {r * std::cos(t), r * std::sin(t), 0.05 * i}));
            if (i > 0 && i % 5 == 0) {
                probes.push_back(0.5 * (targets[i].at + targets[i - 1].at) + Eigen::Vector3d(0.01, -0.02, 0.03));
                keys.push_back(probes.back());
                times.push_back(CursorTrack::frameTime(static_cast<int>(times.size()) * 4, tree.frameTime()));
            }
        }
        QCOMPARE(tree.addTargets(id, targets), std::string());
        QCOMPARE(tree.setCursor(id, CursorTrack(times, keys)), std::string());
        QCOMPARE(tree.solveAll(), std::string());
        std::vector<Pose> before;
        for (const Eigen::Vector3d& at : probes)
            before.push_back(tree.poseAt(id, at, 0.0));
        const Motion playedBefore = tree.play(id);
        int changes = 0;
        tree.setListener([&](const PoseTreeChange& change) {
            changes += change.kind == PoseTreeChange::Kind::TargetsChanged && change.node == id;
        });

        Eigen::Vector3d at = targets[57].at;
        for (int step = 1; step <= 8; ++step) {
            at += Eigen::Vector3d(0.02, -0.01, 0.015);
            QCOMPARE(tree.moveTarget(id, 57, at), std::string());
        }
        QCOMPARE(tree.moveTarget(id, 0, targets[0].at + Eigen::Vector3d(-0.1, 0.05, 0.0)), std::string());
        QCOMPARE(tree.moveTarget(id, n - 1, targets[n - 1].at + Eigen::Vector3d(0.0, 0.2, -0.1)), std::string());
        QCOMPARE(changes, 10);
        PoseTreeNodeId freshId;
        SpatialPoseTree fresh = freshCopy(clip, *tree.node(id), &freshId);
        QVERIFY2(largestDifference(tree, id, fresh, freshId, probes) < 1e-9,
                 std::to_string(largestDifference(tree, id, fresh, freshId, probes)).c_str());
        QVERIFY(largestDifference(tree, id, fresh, freshId, probes) > 0.0);  // updated, not solved again
        QVERIFY(poseDifference(tree.poseAt(id, probes[11], 0.0), before[11]) > 1e-4);
        // At a moved target's new place: its own pose, exactly.
        QVERIFY(samePose(tree.poseAt(id, at, 0.0), clip->pose(57)));

        // A new pose for a target, then its old pose back.
        QCOMPARE(tree.setTargetPose(id, 120, clip->pose(n + 20)), std::string());
        fresh = freshCopy(clip, *tree.node(id), &freshId);
        QVERIFY(largestDifference(tree, id, fresh, freshId, probes) < 1e-9);
        QCOMPARE(tree.setTargetPose(id, 120, clip->pose(120)), std::string());

        QCOMPARE(tree.moveTarget(id, n - 1, targets[n - 1].at), std::string());
        QCOMPARE(tree.moveTarget(id, 0, targets[0].at), std::string());
        QCOMPARE(tree.moveTarget(id, 57, targets[57].at), std::string());
        QVERIFY(sameEverywhere(tree, id, before, probes));
        const Motion playedAfter = tree.play(id);
        QCOMPARE(playedAfter.frameCount(), playedBefore.frameCount());
        for (int f = 0; f < playedAfter.frameCount(); ++f)
            QVERIFY(samePose(playedAfter.pose(f), playedBefore.pose(f)));
    }

    // A root turning full circle through a ring of targets: the alignment
    // breaks across the ring's longest link. Moving a target out of the ring
    // moves the break, and the targets beyond it change sides; the updated
    // solve follows them, as a fresh solve has them.
    void movedTargetRealignsItsNeighbours()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId id;
        QCOMPARE(tree.addNode("ring", 2, kNoPoseTreeNode, &id), std::string());
        std::vector<PoseTarget> targets;
        std::vector<Pose> poses;
        for (int i = 0; i < 12; ++i) {
            const double degrees = 29.0 * i;
            Pose pose = clip->pose(40);
            pose.rotations[0] =
                Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitY())) *
                pose.rotations[0];
            PoseTarget t;
            t.at = Eigen::Vector3d(std::cos(degrees * M_PI / 180.0), std::sin(degrees * M_PI / 180.0), 0.0);
            t.pose = pose;
            targets.push_back(t);
            poses.push_back(pose);
        }
        // Beside the ring a crowd of other targets, enough for the update to
        // border the changed ones rather than solve again.
        for (int i = 0; i < 150; ++i)
            targets.push_back(test::clipTarget(*clip, 2 * i, {3.0 + 0.3 * (i % 10), -1.5 + 0.2 * (i / 10), 0.0}));
        QCOMPARE(tree.addTargets(id, targets), std::string());
        std::vector<Eigen::Vector3d> probes;
        for (int k = 0; k < 36; ++k)
            probes.push_back(Eigen::Vector3d(0.9 * std::cos(0.17 * k), 0.9 * std::sin(0.17 * k), 0.0));
        std::vector<Pose> before;
        for (const Eigen::Vector3d& at : probes)
            before.push_back(tree.poseAt(id, at, 0.0));

        const Eigen::Vector3d out = 1.6 * targets[6].at;
        Eigen::MatrixXd ringBefore(2, 12), ringAfter(2, 12);
        for (int i = 0; i < 12; ++i)
            ringBefore.col(i) = ringAfter.col(i) = targets[static_cast<size_t>(i)].at.head<2>();
        ringAfter.col(6) = out.head<2>();
        for (size_t i = 12; i < targets.size(); ++i)
            poses.push_back(*targets[i].pose);
        ringBefore.conservativeResize(Eigen::NoChange, static_cast<Eigen::Index>(targets.size()));
        ringAfter.conservativeResize(Eigen::NoChange, static_cast<Eigen::Index>(targets.size()));
        for (size_t i = 12; i < targets.size(); ++i)
            ringBefore.col(static_cast<Eigen::Index>(i)) = ringAfter.col(static_cast<Eigen::Index>(i)) =
                targets[i].at.head<2>();
        const PoseEncoding encoding(tree.skeleton(), poses.front());
        const Eigen::MatrixXd signsBefore = encoding.encodeTargets(poses, ringBefore);
        const Eigen::MatrixXd signsAfter = encoding.encodeTargets(poses, ringAfter);
        int flipped = 0;
        for (int i = 0; i < 12; ++i)
            flipped += i != 6 && signsBefore.row(i) != signsAfter.row(i);
        QVERIFY2(flipped >= 3, std::to_string(flipped).c_str());  // the case this test is for

        QCOMPARE(tree.moveTarget(id, 6, out), std::string());
        PoseTreeNodeId freshId;
        const SpatialPoseTree fresh = freshCopy(clip, *tree.node(id), &freshId);
        QVERIFY2(largestDifference(tree, id, fresh, freshId, probes) < 1e-9,
                 std::to_string(largestDifference(tree, id, fresh, freshId, probes)).c_str());
        QVERIFY(largestDifference(tree, id, fresh, freshId, probes) > 0.0);  // updated, not solved again
        QCOMPARE(tree.moveTarget(id, 6, targets[6].at), std::string());
        QVERIFY(sameEverywhere(tree, id, before, probes));
    }

    // A walk frame turned on the spot in steps of 40 degrees, one target per
    // step along a line: past 180 degrees from the first (the reference)
    // neighbouring targets lie on opposite sides of the quaternion sphere,
    // and a blend aligned with the reference alone goes the long way round,
    // through every heading. The tree aligns its targets with their
    // neighbours, solved afresh and when targets are added.
    void turningRootBlendsTheShortWay()
    {
        const auto clip = walk();
        SpatialPoseTree tree = treeWithClip(clip);
        PoseTreeNodeId id;
        QCOMPARE(tree.addNode("turn", 2, kNoPoseTreeNode, &id), std::string());
        const int root = 0;
        const int up = 1;  // the CMU walk is Y-up (any axis shows the problem)
        auto turned = [&](double degrees) {
            Pose pose = clip->pose(40);
            const Eigen::Vector3d axis = Eigen::Vector3d::Unit(up);
            pose.rotations[root] =
                Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, axis)) * pose.rotations[root];
            return pose;
        };
        std::vector<PoseTarget> targets;
        for (int step = 0; step < 8; ++step) {
            PoseTarget t;
            t.at = Eigen::Vector3d(step, 0.0, 0.0);
            t.pose = turned(40.0 * step);
            targets.push_back(std::move(t));
        }
        QCOMPARE(tree.addTargets(id, std::move(targets)), std::string());
        auto headingError = [&](double x, double degrees) {
            const Pose blended = tree.poseAt(id, {x, 0.0, 0.0}, 0.0);
            return angularDistance(blended.rotations[root], turned(degrees).rotations[root]) * 180.0 / M_PI;
        };
        // Between the targets at 160 and 200 degrees: halfway is 180, within
        // the blend's difference from slerp, never a long way round.
        QVERIFY2(headingError(4.5, 180.0) < 5.0, std::to_string(headingError(4.5, 180.0)).c_str());
        QVERIFY2(headingError(6.5, 260.0) < 5.0, std::to_string(headingError(6.5, 260.0)).c_str());
        // A target added to the solved space takes its neighbour's side.
        PoseTarget added;
        added.at = Eigen::Vector3d(8.0, 0.0, 0.0);
        added.pose = turned(320.0);
        QCOMPARE(tree.addTargets(id, {added}), std::string());
        QVERIFY2(headingError(7.5, 300.0) < 5.0, std::to_string(headingError(7.5, 300.0)).c_str());
        QVERIFY(samePose(tree.poseAt(id, {8.0, 0.0, 0.0}, 0.0), turned(320.0)));
    }
};

QTEST_GUILESS_MAIN(TestSpatialPoseTree)
#include "test_spatialposetree.moc"
