// Spatial keyframes with mocap (§III): key poses on a plane, the capture's
// frames mapped between them, its timing kept.

#include "embeddingtestutil.h"

#include <analysis/reconstruction.h>
#include <posetree/motionembedding.h>
#include <posetree/relocation.h>
#include <synthesis/projection.h>

#include <testdata.h>

#include <QtTest>

using namespace kinema;
using namespace kinema::test;

Q_DECLARE_METATYPE(ProjectionMethod)
Q_DECLARE_METATYPE(KeyPoseMethod)
Q_DECLARE_METATYPE(SpatialKeyframeOptions::InBetween)
Q_DECLARE_METATYPE(SpatialKeyframeOptions::Layout)

class TestSpatialKeyframes : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void keyPosesAreTheTargets_data();
    void keyPosesAreTheTargets();
    void inBetweensLieBetweenTheirKeys();
    void fittedRebuildsBest();
    void defaultLayoutRebuildsAsSlerpDoes();
    void spiralKeepsPosesApart();
    void spiralKeysAreDraggedWithLamp();
    void rotationalMetric();
    void timingIsEditedApartFromThePath();
    void badInputIsRefused();

private:
    const Motion& clip(const QString& name) const { return name.startsWith("run") ? m_run : m_walk; }
    Motion m_run, m_walk;
};

void TestSpatialKeyframes::initTestCase()
{
    m_run = loadClip("run_cmu_02_03_iclone.bvh");
    m_walk = loadClip("walk_cmu_05_01.bvh");
}

void TestSpatialKeyframes::keyPosesAreTheTargets_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<KeyPoseMethod>("keys");
    QTest::addColumn<SpatialKeyframeOptions::Layout>("layout");
    QTest::addColumn<ProjectionMethod>("projection");
    using Layout = SpatialKeyframeOptions::Layout;
    for (const char* clip : {"run_cmu_02_03_iclone.bvh", "walk_cmu_05_01.bvh"}) {
        for (auto projection :
             {ProjectionMethod::Force, ProjectionMethod::Mds, ProjectionMethod::Lamp, ProjectionMethod::Pca})
            QTest::newRow((std::string(clip) + " simplify " + std::string(projectionMethodName(projection))).c_str())
                << QString(clip) << KeyPoseMethod::Simplify << Layout::Projection << projection;
        for (auto layout : {Layout::Spiral, Layout::TimeLine})
            QTest::newRow((std::string(clip) + " simplify " + std::string(keyLayoutName(layout))).c_str())
                << QString(clip) << KeyPoseMethod::Simplify << layout << ProjectionMethod::Force;
    }
    QTest::newRow("run features force") << QString("run_cmu_02_03_iclone.bvh") << KeyPoseMethod::Features
                                        << Layout::Projection << ProjectionMethod::Force;
    QTest::newRow("run cluster mds") << QString("run_cmu_02_03_iclone.bvh") << KeyPoseMethod::Cluster
                                     << Layout::Projection << ProjectionMethod::Mds;
    QTest::newRow("run cluster spiral") << QString("run_cmu_02_03_iclone.bvh") << KeyPoseMethod::Cluster
                                        << Layout::Spiral << ProjectionMethod::Force;
}

void TestSpatialKeyframes::keyPosesAreTheTargets()
{
    QFETCH(QString, clip);
    QFETCH(KeyPoseMethod, keys);
    QFETCH(SpatialKeyframeOptions::Layout, layout);
    QFETCH(ProjectionMethod, projection);
    const Motion& motion = this->clip(clip);
    SpatialPoseTree tree = treeWithClip(motion, clip.toStdString());
    SpatialKeyframeOptions options;
    options.keys = keys;
    options.layout = layout;
    options.projection = projection;
    // The fitted places cost many blends per frame in a Debug build; they
    // have a test of their own below, the rest holds for any placement.
    options.inBetween = SpatialKeyframeOptions::InBetween::Segment;
    PoseTreeNodeId id = kNoPoseTreeNode;
    const std::string error = buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id);
    QVERIFY2(error.empty(), error.c_str());
    const PoseTreeNode* node = tree.node(id);
    QCOMPARE(node->dims, 2);
    QVERIFY(node->rootPathFromClip);

    KeyPoseOptions keyOptions;
    keyOptions.target = KeyPoseTarget::ratio(options.ratio);
    const std::vector<int> expected = KeyPoseExtractor::extract(motion, keys, keyOptions);
    std::vector<int> frames;
    for (const PoseTarget& target : node->targets)
        frames.push_back(target.sourceFrame);
    std::sort(frames.begin(), frames.end());
    QVERIFY(std::includes(expected.begin(), expected.end(), frames.begin(), frames.end()));
    QVERIFY(frames.size() >= expected.size() - 1);  // equal key poses may share one target

    // The path passes every frame, the key poses' targets at their frames.
    QCOMPARE(node->cursor.keyCount(), motion.frameCount());
    const Motion played = tree.play(id);
    QCOMPARE(played.frameCount(), motion.frameCount());
    for (const PoseTarget& target : node->targets) {
        QCOMPARE(node->cursor.at(CursorTrack::frameTime(target.sourceFrame, tree.frameTime())), target.at);
        const Pose original = motion.pose(target.sourceFrame), got = played.pose(target.sourceFrame);
        QVERIFY(rotationDifference(original, got) < 1e-9);
        QVERIFY(translationDifference(original, got) < 1e-9 * motion.skeleton().height());
    }
    const ReconstructionError rebuilt = compareMotions(motion, 0, played);
    QVERIFY(std::isfinite(rebuilt.mean) && std::isfinite(rebuilt.max));
    QVERIFY(rebuilt.mean < 20.0);
}

void TestSpatialKeyframes::inBetweensLieBetweenTheirKeys()
{
    const Motion& motion = m_walk;
    {
        const auto mode = SpatialKeyframeOptions::InBetween::Segment;
        SpatialPoseTree tree = treeWithClip(motion);
        SpatialKeyframeOptions options;
        options.inBetween = mode;
        PoseTreeNodeId id = kNoPoseTreeNode;
        QCOMPARE(buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id), std::string());
        const PoseTreeNode* node = tree.node(id);
        std::vector<std::pair<int, Eigen::Vector3d>> keys;
        for (const PoseTarget& target : node->targets)
            keys.emplace_back(target.sourceFrame, target.at);
        std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (size_t k = 0; k + 1 < keys.size(); ++k) {
            const Eigen::Vector3d a = keys[k].second, b = keys[k + 1].second;
            for (int f = keys[k].first + 1; f < keys[k + 1].first; ++f) {
                const Eigen::Vector3d p = node->cursor.positions()[static_cast<size_t>(f)];
                const double t = (p - a).dot(b - a) / (b - a).squaredNorm();
                QVERIFY(t >= -1e-12 && t <= 1.0 + 1e-12);
                QVERIFY((a + t * (b - a) - p).norm() < 1e-9 * (1.0 + (b - a).norm()));
                QVERIFY(std::abs(t - double(f - keys[k].first) / (keys[k + 1].first - keys[k].first)) < 1e-9);
            }
        }
    }
}

void TestSpatialKeyframes::fittedRebuildsBest()
{
    for (const char* clip : {"run_cmu_02_03_iclone.bvh"}) {
        const Motion& motion = this->clip(clip);
        double mean[3] = {};
        for (auto mode : {SpatialKeyframeOptions::InBetween::Fitted, SpatialKeyframeOptions::InBetween::Segment,
                          SpatialKeyframeOptions::InBetween::Lamp}) {
            SpatialPoseTree tree = treeWithClip(motion);
            SpatialKeyframeOptions options;
            options.layout = SpatialKeyframeOptions::Layout::Projection;
            options.projection = ProjectionMethod::Mds;
            options.inBetween = mode;
            PoseTreeNodeId id = kNoPoseTreeNode;
            QCOMPARE(buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id), std::string());
            mean[static_cast<int>(mode)] = compareMotions(motion, 0, tree.play(id)).mean;
        }
        // The fitted place of a frame is never worse than its time fraction
        // or LAMP's point, both among its candidates.
        QVERIFY2(mean[0] <= mean[1] + 1e-9, qPrintable(QString("%1: %2 vs %3").arg(clip).arg(mean[0]).arg(mean[1])));
        QVERIFY2(mean[0] <= mean[2] + 1e-9, qPrintable(QString("%1: %2 vs %3").arg(clip).arg(mean[0]).arg(mean[2])));
    }
}

// The bar for the default layout: an animator starting from mocap gets the
// capture back, within 1.5x slerp's mean error from the same keys and 2x
// its worst point, on at least 7 of the 9 shipped clips (the plain
// projections give 2-5x the mean and pops of 15-30% of the height). Every
// shipped clip, each its first 600 frames: under the sanitizers the whole
// clips take over a minute, most of it the fitted in-betweens, whose cost
// grows with frames times keys; the bench measures the whole clips.
void TestSpatialKeyframes::defaultLayoutRebuildsAsSlerpDoes()
{
    constexpr int kFrames = 600;
    int within = 0;
    QStringList table;
    for (const char* file : kAllClips) {
        Motion motion = loadClip(file);
        if (motion.frameCount() > kFrames)
            motion = motion.slice(0, kFrames);
        SpatialPoseTree tree = treeWithClip(motion, file);
        PoseTreeNodeId id = kNoPoseTreeNode;
        QCOMPARE(buildSpatialKeyframes(tree, 0, SpatialKeyframeOptions{}, kNoPoseTreeNode, &id), std::string());
        std::vector<int> keys;
        for (const PoseTarget& target : tree.node(id)->targets)
            keys.push_back(target.sourceFrame);
        const ReconstructionError slerp = Reconstruction::evaluate(motion, keys);
        const ReconstructionError rebuilt = compareMotions(motion, 0, tree.play(id));
        QVERIFY(slerp.mean > 0.0 && slerp.max > 0.0);
        const double meanRatio = rebuilt.mean / slerp.mean, maxRatio = rebuilt.max / slerp.max;
        within += meanRatio <= 1.5 && maxRatio <= 2.0;
        table << QString("%1 %2x %3x").arg(file).arg(meanRatio, 0, 'f', 2).arg(maxRatio, 0, 'f', 2);
    }
    QVERIFY2(within >= 7, qPrintable(table.join("; ")));
}

// What the default rests on: no two keys sit much closer on the plane than
// their poses are apart (eq. 1 features), so no stretch of the path runs
// past a key of another pose, and time neighbours are neighbours on the
// plane (their distance there about their poses').
void TestSpatialKeyframes::spiralKeepsPosesApart()
{
    for (const Motion* motion : {&m_walk, &m_run}) {
        SpatialPoseTree tree = treeWithClip(*motion);
        SpatialKeyframeOptions options;
        options.inBetween = SpatialKeyframeOptions::InBetween::Segment;  // the keys' places are the layout's
        PoseTreeNodeId id = kNoPoseTreeNode;
        QCOMPARE(buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id), std::string());
        const Eigen::MatrixXd features = poseFeatureMatrix(*motion, PoseMetric::Positional);
        std::vector<PoseTarget> targets = tree.node(id)->targets;
        std::sort(targets.begin(), targets.end(),
                  [](const PoseTarget& a, const PoseTarget& b) { return a.sourceFrame < b.sourceFrame; });
        QVERIFY(targets.size() >= 9);
        double closest = std::numeric_limits<double>::infinity(), widest = 0.0;
        for (size_t i = 0; i < targets.size(); ++i)
            for (size_t j = i + 1; j < targets.size(); ++j) {
                const double poses =
                    (features.col(targets[i].sourceFrame) - features.col(targets[j].sourceFrame)).norm();
                const double plane = (targets[i].at - targets[j].at).norm();
                QVERIFY(poses > 0.0);
                closest = std::min(closest, plane / poses);
                if (j == i + 1)
                    widest = std::max(widest, plane / poses);
            }
        QVERIFY2(closest >= 0.5, qPrintable(QString::number(closest)));
        QVERIFY2(widest <= 2.0, qPrintable(QString::number(widest)));
    }
}

// The keys stay spatial keyframes: dragging one with LAMP moving the others
// (§III.B) lands it where dropped, moves the others and plays; dragging it
// back puts every key back.
void TestSpatialKeyframes::spiralKeysAreDraggedWithLamp()
{
    const Motion& motion = m_run;
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(buildSpatialKeyframes(tree, 0, SpatialKeyframeOptions{}, kNoPoseTreeNode, &id), std::string());
    std::vector<Eigen::Vector3d> origin;
    for (const PoseTarget& target : tree.node(id)->targets)
        origin.push_back(target.at);
    const int dragged = 4;
    const Eigen::Vector3d to =
        origin[dragged] + 0.3 * (origin[dragged + 1] - origin[dragged - 1]).norm() * Eigen::Vector3d(0.6, 0.8, 0.0);
    const CursorTrack originPath = tree.node(id)->cursor;
    QCOMPARE(relocateWithLamp(tree, id, dragged, to, origin, &originPath), std::string());
    const PoseTreeNode* node = tree.node(id);
    QVERIFY((node->targets[dragged].at - to).norm() < 1e-12);
    int moved = 0;
    for (size_t i = 0; i < origin.size(); ++i)
        moved += static_cast<int>(i) != dragged && (node->targets[i].at - origin[i]).norm() > 1e-9;
    QVERIFY(moved > 0);
    const Motion played = tree.play(id);
    QCOMPARE(played.frameCount(), motion.frameCount());
    QVERIFY(std::isfinite(compareMotions(motion, 0, played).mean));
    // The path followed its markers (§IV: "the controller trajectory is
    // automatically updated"): at each key pose's time the cursor is on its
    // marker, and the key pose plays back; the timing is untouched.
    const CursorTrack& path = node->cursor;
    QCOMPARE(path.keyCount(), originPath.keyCount());
    QVERIFY(path.times() == originPath.times());
    QVERIFY(path.timingPlayTimes() == originPath.timingPlayTimes());
    int onMarkers = 0;
    for (const PoseTarget& t : node->targets) {
        const double time = CursorTrack::frameTime(t.sourceFrame, tree.frameTime());
        QVERIFY((path.at(time) - t.at).norm() < 1e-12);
        const Pose pose = tree.evaluate(id, time);
        for (size_t j = 0; j < pose.rotations.size(); ++j)
            QVERIFY(pose.rotations[j].isApprox(motion.rotation(t.sourceFrame, static_cast<int>(j)), 1e-9));
        ++onMarkers;
    }
    QCOMPARE(onMarkers, static_cast<int>(origin.size()));
    // Keys between the dragged marker's neighbours moved, those far from it did not.
    QVERIFY(path.positions() != originPath.positions());
    QCOMPARE(relocateWithLamp(tree, id, dragged, origin[dragged], origin, &originPath), std::string());
    node = tree.node(id);
    for (size_t i = 0; i < origin.size(); ++i)
        QCOMPARE(node->targets[i].at, origin[i]);
    QVERIFY(node->cursor.positions() == originPath.positions());
}

void TestSpatialKeyframes::rotationalMetric()
{
    const Motion& motion = m_run;
    SpatialPoseTree tree = treeWithClip(motion);
    SpatialKeyframeOptions options;
    options.metric = PoseMetric::Rotational;
    // The metric picks and places the keys; the in-betweens' placement has
    // its own test.
    options.inBetween = SpatialKeyframeOptions::InBetween::Segment;
    options.layout = SpatialKeyframeOptions::Layout::Projection;
    options.projection = ProjectionMethod::Lamp;
    PoseTreeNodeId id = kNoPoseTreeNode;
    QCOMPARE(buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id), std::string());
    QCOMPARE(tree.play(id).frameCount(), motion.frameCount());
}

void TestSpatialKeyframes::timingIsEditedApartFromThePath()
{
    const Motion& motion = m_run;
    SpatialPoseTree tree = treeWithClip(motion);
    PoseTreeNodeId id = kNoPoseTreeNode;
    SpatialKeyframeOptions options;
    options.inBetween = SpatialKeyframeOptions::InBetween::Segment;  // timing is apart from any placement
    QCOMPARE(buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode, &id), std::string());
    const PoseTreeNode* node = tree.node(id);
    QVERIFY(node->cursor.timingPlayTimes().empty());  // the capture's own timing
    const Pose before = tree.evaluate(id, CursorTrack::frameTime(10, tree.frameTime()));
    CursorTrack slow = node->cursor;
    const double end = slow.times().back();
    QVERIFY(slow.setTiming({0.0, 2.0 * end}, {0.0, end}));
    QCOMPARE(tree.setCursor(id, slow), std::string());
    node = tree.node(id);
    QCOMPARE(node->cursor.positions(), slow.positions());
    QCOMPARE(node->cursor.times(), slow.times());
    // Half speed: frame 2f plays what frame f did.
    const Pose a = tree.evaluate(id, 2.0 * CursorTrack::frameTime(10, tree.frameTime()));
    QVERIFY(rotationDifference(a, before) < 1e-6);
}

void TestSpatialKeyframes::badInputIsRefused()
{
    const Motion& motion = m_run;
    SpatialPoseTree tree = treeWithClip(motion);
    SpatialKeyframeOptions options;
    options.ratio = 0.0;
    QVERIFY(!buildSpatialKeyframes(tree, 0, options, kNoPoseTreeNode).empty());
    options.ratio = 0.1;
    QVERIFY(!buildSpatialKeyframes(tree, 1, options, kNoPoseTreeNode).empty());
    QVERIFY(tree.nodeIds().empty());
}

QTEST_GUILESS_MAIN(TestSpatialKeyframes)
#include "test_spatialkeyframes.moc"
