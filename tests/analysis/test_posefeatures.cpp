#include "testdata.h"

#include <analysis/posefeatures.h>
#include <motion/forwardkinematics.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

using namespace kinema;

namespace {

int featureIndex(std::string_view name)
{
    for (int i = 0; i < kPoseFeatureCount; ++i)
        if (PoseFeatures::featureName(i) == name)
            return i;
    return -1;
}

}  // namespace

class TestPoseFeatures : public QObject {
    Q_OBJECT

private slots:
    void names();
    void finiteOnEveryClip_data();
    void finiteOnEveryClip();
    void scaleInvariant_data();
    void scaleInvariant();
    void plantedFootReadsZero_data();
    void plantedFootReadsZero();
    void frameMatchesClip();
    void handComputed();
    void missingRolesGiveZeros();
};

void TestPoseFeatures::names()
{
    std::set<std::string> names;
    for (int i = 0; i < kPoseFeatureCount; ++i) {
        QVERIFY(!PoseFeatures::featureName(i).empty());
        names.insert(std::string(PoseFeatures::featureName(i)));
    }
    QCOMPARE(int(names.size()), kPoseFeatureCount);
    QVERIFY(PoseFeatures::featureName(-1).empty());
    QVERIFY(PoseFeatures::featureName(kPoseFeatureCount).empty());
    QCOMPARE(featureIndex("hand-hand"), 0);
    QCOMPARE(featureIndex("pelvis-height"), 16);
}

void TestPoseFeatures::finiteOnEveryClip_data()
{
    test::addClipRows();
}

void TestPoseFeatures::finiteOnEveryClip()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const auto features = PoseFeatures::compute(motion);
    QCOMPARE(int(features.size()), motion.frameCount());
    // Every rig has the roles the features read, so no column is all zero, and
    // body distances stay within a couple of heights.
    std::array<double, kPoseFeatureCount> largest{};
    for (const auto& f : features) {
        for (int i = 0; i < kPoseFeatureCount; ++i) {
            QVERIFY2(std::isfinite(f[i]), qPrintable(QString("feature %1").arg(i)));
            QVERIFY(f[i] < 2.5);
            if (i < 12)
                QVERIFY(f[i] >= 0.0);
            else
                QVERIFY2(f[i] > -0.25,
                         qPrintable(QString("%1 = %2").arg(PoseFeatures::featureName(i).data()).arg(f[i])));
            largest[i] = std::max(largest[i], std::abs(f[i]));
        }
    }
    for (int i = 0; i < kPoseFeatureCount; ++i)
        QVERIFY2(largest[i] > 0.01, PoseFeatures::featureName(i).data());
}

void TestPoseFeatures::scaleInvariant_data()
{
    QTest::addColumn<QString>("clip");
    QTest::newRow("walk") << QString("walk_cmu_05_01.bvh");
    QTest::newRow("iclone run, Z-up root") << QString("run_cmu_02_03_iclone.bvh");
    QTest::newRow("3dsmax walk") << QString("walk_cmu_131_01_3dsmax.bvh");
    QTest::newRow("makehuman") << QString("runleap_cmu_49_04_makehuman.bvh");
}

void TestPoseFeatures::scaleInvariant()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip).slice(0, 200);
    const Motion big = test::scaledCopy(motion, 100.0);
    const auto a = PoseFeatures::compute(motion);
    const auto b = PoseFeatures::compute(big);
    QCOMPARE(a.size(), b.size());
    for (size_t f = 0; f < a.size(); ++f)
        for (int i = 0; i < kPoseFeatureCount; ++i)
            QVERIFY2(std::abs(a[f][i] - b[f][i]) < 1e-9, qPrintable(QString("frame %1 feature %2").arg(f).arg(i)));
}

void TestPoseFeatures::plantedFootReadsZero_data()
{
    QTest::addColumn<QString>("clip");
    QTest::newRow("walk") << QString("walk_cmu_05_01.bvh");
    QTest::newRow("jumps") << QString("jump_cmu_01_01.bvh");
}

void TestPoseFeatures::plantedFootReadsZero()
{
    // In a walk one foot is nearly always on the floor: the lower of the two
    // foot heights is about zero in most frames, and the other lifts in swing.
    // (Not asserted on the 3ds Max walk: its floor estimate sits ~4% of height
    // below the standing feet, pulled down by a squat in the middle.)
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const auto features = PoseFeatures::compute(motion);
    const int left = featureIndex("left-foot-height"), right = featureIndex("right-foot-height");
    const int pelvis = featureIndex("pelvis-height");
    std::vector<double> lower, higher;
    double pelvisSum = 0.0;
    for (size_t f = 1; f < features.size(); ++f) {  // frame 0 of the CMU clips is a T-pose
        lower.push_back(std::min(features[f][left], features[f][right]));
        higher.push_back(std::max(features[f][left], features[f][right]));
        pelvisSum += features[f][pelvis];
    }
    std::sort(lower.begin(), lower.end());
    std::sort(higher.begin(), higher.end());
    const double lowerMedian = lower[lower.size() / 2];
    QVERIFY2(std::abs(lowerMedian) < 0.02, qPrintable(QString::number(lowerMedian)));
    QVERIFY2(higher.back() > 0.05, qPrintable(QString::number(higher.back())));  // a swing foot lifts
    // Pelvis height is a fraction of Skeleton::height(), the largest rest extent.
    const double pelvisMean = pelvisSum / lower.size();
    QVERIFY2(pelvisMean > 0.4 && pelvisMean < 0.75, qPrintable(QString::number(pelvisMean)));
}

void TestPoseFeatures::frameMatchesClip()
{
    const Motion motion = test::loadClip("dance_cmu_05_02.bvh");
    const auto all = forwardKinematicsAll(motion);
    const Ground ground = estimateGround(motion, all);
    const auto features = PoseFeatures::compute(motion, all, ground);
    const int points = motion.skeleton().pointCount();
    for (int f : {0, 1, 400, motion.frameCount() - 1}) {
        const auto one = PoseFeatures::computeFrame(motion.skeleton(), std::span(all).subspan(f * points, points),
                                                    ground, motion.skeleton().height());
        for (int i = 0; i < kPoseFeatureCount; ++i)
            QCOMPARE(one[i], features[f][i]);
    }
    // Positions that do not cover the clip leave the uncovered frames at zero.
    const auto partial = PoseFeatures::compute(motion, std::span(all).first(10 * points), ground);
    QCOMPARE(int(partial.size()), motion.frameCount());
    QCOMPARE(partial[20][0], 0.0);
    QCOMPARE(partial[5][0], features[5][0]);
}

void TestPoseFeatures::handComputed()
{
    // A stick figure at rest (Y up): pelvis at height 10, hands at (+-4, 15),
    // head at (0, 18), feet at (+-1, 0). Height: extent 18.
    Skeleton s;
    auto add = [&](const char* name, int parent, Eigen::Vector3d offset) {
        Joint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
        return s.addJoint(j);
    };
    const int pelvis = add("pelvis", -1, {0, 10, 0});
    const int head = add("head", pelvis, {0, 8, 0});
    const int ls = add("lshoulder", pelvis, {2, 5, 0});
    const int lh = add("lhand", ls, {2, 0, 0});
    const int rs = add("rshoulder", pelvis, {-2, 5, 0});
    const int rh = add("rhand", rs, {-2, 0, 0});
    const int lf = add("lfoot", pelvis, {1, -10, 0});
    const int rf = add("rfoot", pelvis, {-1, -10, 0});
    s.addEndSite({lf, {0, 0, 3}});
    for (auto [role, joint] : {std::pair{JointRole::Pelvis, pelvis},
                               {JointRole::Head, head},
                               {JointRole::LeftShoulder, ls},
                               {JointRole::RightShoulder, rs},
                               {JointRole::LeftHand, lh},
                               {JointRole::RightHand, rh},
                               {JointRole::LeftFoot, lf},
                               {JointRole::RightFoot, rf}})
        s.setRoleJoint(role, joint);
    QCOMPARE(s.height(), 18.0);
    const auto positions = s.restPositions();
    const Ground ground;  // Y up, floor at 0
    const auto f = PoseFeatures::computeFrame(s, positions, ground, s.height());
    const double h = 18.0;
    QVERIFY(std::abs(f[0] - 8.0 / h) < 1e-12);                       // hand-hand
    QVERIFY(std::abs(f[1] - 2.0 / h) < 1e-12);                       // foot-foot
    QVERIFY(std::abs(f[2] - std::sqrt(16.0 + 9.0) / h) < 1e-12);     // left hand-head
    QVERIFY(std::abs(f[4] - 2.0 / h) < 1e-12);                       // left hand-shoulder
    QVERIFY(std::abs(f[6] - std::sqrt(16.0 + 25.0) / h) < 1e-12);    // left hand-pelvis
    QVERIFY(std::abs(f[8] - std::sqrt(1.0 + 100.0) / h) < 1e-12);    // left foot-pelvis
    QVERIFY(std::abs(f[10] - std::sqrt(25.0 + 225.0) / h) < 1e-12);  // left hand-right foot
    QVERIFY(std::abs(f[12] - 15.0 / h) < 1e-12);                     // left hand height
    QVERIFY(std::abs(f[14]) < 1e-12);                                // left foot on the floor
    QVERIFY(std::abs(f[16] - 10.0 / h) < 1e-12);                     // pelvis height
    // Raising the floor by 1 lowers every height by 1 / h.
    Ground raised;
    raised.floorHeight = 1.0;
    const auto g = PoseFeatures::computeFrame(s, positions, raised, s.height());
    QVERIFY(std::abs(g[16] - 9.0 / h) < 1e-12);
    QCOMPARE(g[0], f[0]);
}

void TestPoseFeatures::missingRolesGiveZeros()
{
    Motion motion = test::loadClip("walk_cmu_05_01.bvh").slice(0, 50);
    motion.skeleton().setRoleJoint(JointRole::LeftHand, -1);
    const auto features = PoseFeatures::compute(motion);
    for (const auto& f : features) {
        QCOMPARE(f[0], 0.0);  // hand-hand
        QCOMPARE(f[featureIndex("left-hand-height")], 0.0);
        QVERIFY(f[featureIndex("right-hand-height")] > 0.0);
    }
    // An empty clip, and a scale of zero, are harmless.
    QVERIFY(PoseFeatures::compute(motion.slice(0, 0)).empty());
    const auto positions = forwardKinematics(motion, 3);
    const auto raw = PoseFeatures::computeFrame(motion.skeleton(), positions, Ground{}, 0.0);
    for (double v : raw)
        QVERIFY(std::isfinite(v));
}

QTEST_APPLESS_MAIN(TestPoseFeatures)
#include "test_posefeatures.moc"
