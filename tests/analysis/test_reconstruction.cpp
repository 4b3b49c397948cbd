#include "testdata.h"

#include <analysis/reconstruction.h>
#include <motion/forwardkinematics.h>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace kinema;

namespace {

// A root with position channels and one unit bone along X (an end site):
// rest height 1, so errors in percent are 100 x the distances.
Motion makeArm(const std::vector<double>& degreesAboutZ, const std::vector<Eigen::Vector3d>& translations = {})
{
    Skeleton skeleton;
    Joint root;
    root.name = "root";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    skeleton.addJoint(root);
    skeleton.addEndSite({0, Eigen::Vector3d(1, 0, 0)});
    Motion motion(skeleton, static_cast<int>(degreesAboutZ.size()), 1.0 / 30.0);
    for (int f = 0; f < motion.frameCount(); ++f) {
        motion.rotation(f, 0) = Eigen::Quaterniond(
            Eigen::AngleAxisd(degreesAboutZ[f] * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
        motion.setLocalTranslation(f, 0, f < int(translations.size()) ? translations[f] : Eigen::Vector3d::Zero());
    }
    return motion;
}

std::vector<int> allFrames(int n)
{
    std::vector<int> keys(n);
    for (int f = 0; f < n; ++f)
        keys[f] = f;
    return keys;
}

}  // namespace

class TestReconstruction : public QObject {
    Q_OBJECT

private slots:
    void everyFrameKeyIsExact_data();
    void everyFrameKeyIsExact();
    void handComputedArm();
    void linearTranslationIsExact();
    void heldOutsideTheKeys();
    void badKeysAreIgnored();
    void emptyAndTinyMotions();
    void segmentCostsAddUp_data();
    void segmentCostsAddUp();
    void rebuildKeepsKeysAndMatchesError();
    void rebuiltPositionsFollowSlerp();
    void unitsDoNotMatter();
};

void TestReconstruction::everyFrameKeyIsExact_data()
{
    test::addClipRows();
}

void TestReconstruction::everyFrameKeyIsExact()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip).slice(0, 300);
    const Reconstruction reconstruction(motion);
    const ReconstructionError e = reconstruction.error(allFrames(motion.frameCount()));
    QCOMPARE(e.mean, 0.0);
    QCOMPARE(e.max, 0.0);
    // Two key frames only: the rebuild is off, and the mean never exceeds the max.
    const ReconstructionError ends = reconstruction.error(std::vector<int>{0, motion.frameCount() - 1});
    QVERIFY(ends.mean > 0.0);
    QVERIFY(ends.max >= ends.mean);
    QVERIFY(std::isfinite(ends.max));
}

void TestReconstruction::handComputedArm()
{
    // Frame 1 is at 90 degrees; slerp halfway from 0 to 120 gives 60, so the
    // bone tip misses by the chord of 30 degrees, 2 sin(15), and the root by 0.
    const Motion motion = makeArm({0.0, 90.0, 120.0});
    QCOMPARE(motion.skeleton().height(), 1.0);
    const Reconstruction reconstruction(motion);
    const double chord = 2.0 * std::sin(15.0 * std::numbers::pi / 180.0);
    const ReconstructionError e = reconstruction.error(std::vector<int>{0, 2});
    QVERIFY(std::abs(e.max - 100.0 * chord) < 1e-9);
    QVERIFY(std::abs(e.mean - 100.0 * chord / 6.0) < 1e-9);  // 3 frames x 2 points
    QCOMPARE(e.worstFrame, 1);
    QVERIFY(std::abs(reconstruction.segmentCost(0, 2) - chord) < 1e-12);
    QVERIFY(std::abs(reconstruction.frameError(0, 2, 1) - chord) < 1e-12);
    const std::vector<double> perFrame = reconstruction.frameErrors(std::vector<int>{0, 2});
    QCOMPARE(perFrame.size(), size_t(3));
    QCOMPARE(perFrame[0], 0.0);
    QVERIFY(std::abs(perFrame[1] - 100.0 * chord / 2.0) < 1e-9);
    QCOMPARE(perFrame[2], 0.0);
}

void TestReconstruction::linearTranslationIsExact()
{
    // Constant rotation, translation moving at constant speed: interpolation is exact.
    const Motion motion = makeArm({30, 30, 30, 30, 30}, {{0, 0, 0}, {1, 0, 2}, {2, 0, 4}, {3, 0, 6}, {4, 0, 8}});
    const ReconstructionError e = Reconstruction::evaluate(motion, std::vector<int>{0, 4});
    QVERIFY(e.max < 1e-9);
    // With a bend in the path it is not.
    const Motion bent = makeArm({30, 30, 30, 30, 30}, {{0, 0, 0}, {1, 0, 2}, {2, 0, 5}, {3, 0, 6}, {4, 0, 8}});
    const ReconstructionError b = Reconstruction::evaluate(bent, std::vector<int>{0, 4});
    QVERIFY(std::abs(b.max - 100.0) < 1e-9);  // frame 2 is off by 1 along Z at both points
    QCOMPARE(b.worstFrame, 2);
}

void TestReconstruction::heldOutsideTheKeys()
{
    // One key at frame 1 holds its pose everywhere: frame 0 (at 0 degrees)
    // and frame 2 (at 180) each miss the 90-degree tip by sqrt(2).
    const Motion motion = makeArm({0.0, 90.0, 180.0});
    const ReconstructionError e = Reconstruction::evaluate(motion, std::vector<int>{1});
    QVERIFY(std::abs(e.max - 100.0 * std::sqrt(2.0)) < 1e-9);
    QVERIFY(std::abs(e.mean - 100.0 * 2.0 * std::sqrt(2.0) / 6.0) < 1e-9);
}

void TestReconstruction::badKeysAreIgnored()
{
    const Motion motion = makeArm({0.0, 90.0, 120.0});
    const Reconstruction reconstruction(motion);
    const ReconstructionError clean = reconstruction.error(std::vector<int>{0, 2});
    const ReconstructionError messy = reconstruction.error(std::vector<int>{2, -5, 0, 2, 99, 0});
    QCOMPARE(messy.mean, clean.mean);
    QCOMPARE(messy.max, clean.max);
    QCOMPARE(Reconstruction::normalizedKeys(std::vector<int>{2, -5, 0, 2, 99, 0}, 3), (std::vector<int>{0, 2}));
}

void TestReconstruction::emptyAndTinyMotions()
{
    const Motion empty = makeArm({});
    const ReconstructionError e = Reconstruction::evaluate(empty, std::vector<int>{0});
    QCOMPARE(e.mean, 0.0);
    QCOMPARE(e.max, 0.0);
    QCOMPARE(e.worstFrame, -1);
    const Motion one = makeArm({45.0});
    QCOMPARE(Reconstruction::evaluate(one, std::vector<int>{0}).max, 0.0);
    // No key at all compares against the rest pose (bone along X): 45 degrees off.
    const double chord = 2.0 * std::sin(22.5 * std::numbers::pi / 180.0);
    QVERIFY(std::abs(Reconstruction::evaluate(one, std::vector<int>{}).max - 100.0 * chord) < 1e-9);
}

void TestReconstruction::segmentCostsAddUp_data()
{
    QTest::addColumn<QString>("clip");
    QTest::newRow("walk") << QString("walk_cmu_05_01.bvh");
    QTest::newRow("iclone run") << QString("run_cmu_02_03_iclone.bvh");
    QTest::newRow("3dsmax walk") << QString("walk_cmu_131_01_3dsmax.bvh");
    QTest::newRow("makehuman") << QString("runleap_cmu_49_04_makehuman.bvh");
}

void TestReconstruction::segmentCostsAddUp()
{
    // The optimisers' per-segment costs, the single-frame error and the
    // reported mean are one definition.
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip).slice(0, 80);
    const Reconstruction reconstruction(motion);
    const std::vector<int> keys = {0, 7, 19, 20, 45, 79};
    double total = 0.0, worst = 0.0;
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
        double segmentMax = 0.0;
        const double cost = reconstruction.segmentCost(keys[i], keys[i + 1], segmentMax);
        double frames = 0.0;
        for (int f = keys[i] + 1; f < keys[i + 1]; ++f)
            frames += reconstruction.frameError(keys[i], keys[i + 1], f);
        QVERIFY(std::abs(cost - frames) <= 1e-9 * (1.0 + frames));
        total += cost;
        worst = std::max(worst, segmentMax);
    }
    QCOMPARE(reconstruction.segmentCost(19, 20), 0.0);
    const ReconstructionError e = reconstruction.error(keys);
    const double expectedMean =
        total * reconstruction.percentPerUnit() / (motion.frameCount() * reconstruction.pointCount());
    QVERIFY(std::abs(e.mean - expectedMean) <= 1e-9 * expectedMean);
    QCOMPARE(e.max, worst * reconstruction.percentPerUnit());
}

void TestReconstruction::rebuildKeepsKeysAndMatchesError()
{
    const Motion motion = test::loadClip("dance_cmu_05_02.bvh").slice(100, 120);
    const Reconstruction reconstruction(motion);
    const std::vector<int> keys = {0, 30, 31, 77, 119};
    const Motion rebuilt = reconstruction.rebuild(keys);
    QCOMPARE(rebuilt.frameCount(), motion.frameCount());
    for (int k : keys)
        for (int j = 0; j < motion.jointCount(); ++j)
            QCOMPARE(rebuilt.rotation(k, j).coeffs(), motion.rotation(k, j).coeffs());
    // Measuring the rebuilt clip by hand gives the reported error.
    const auto original = forwardKinematicsAll(motion);
    const auto again = forwardKinematicsAll(rebuilt);
    double sum = 0.0, worst = 0.0;
    for (size_t i = 0; i < original.size(); ++i) {
        const double d = (original[i] - again[i]).norm();
        sum += d;
        worst = std::max(worst, d);
    }
    const ReconstructionError e = reconstruction.error(keys);
    const double ppu = reconstruction.percentPerUnit();
    QVERIFY(std::abs(e.mean - sum * ppu / original.size()) < 1e-9 * e.mean);
    QVERIFY(std::abs(e.max - worst * ppu) < 1e-9 * e.max);
}

void TestReconstruction::rebuiltPositionsFollowSlerp()
{
    const Motion motion = makeArm({0.0, 90.0, 120.0});
    const Reconstruction reconstruction(motion);
    std::vector<Eigen::Vector3d> p(2);
    reconstruction.rebuiltPositions(0, 2, 0.5, p);
    QVERIFY((p[1] - Eigen::Vector3d(0.5, std::sqrt(3.0) / 2.0, 0.0)).norm() < 1e-12);
    reconstruction.rebuiltPositions(0, 2, 0.25, p);
    QVERIFY((p[1] - Eigen::Vector3d(std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6), 0.0)).norm() <
            1e-12);
}

void TestReconstruction::unitsDoNotMatter()
{
    // Percent of height: the same clip in units 100 times larger reads the same.
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh").slice(0, 120);
    const Motion big = test::scaledCopy(motion, 100.0);
    const std::vector<int> keys = {0, 17, 60, 119};
    const ReconstructionError a = Reconstruction::evaluate(motion, keys);
    const ReconstructionError b = Reconstruction::evaluate(big, keys);
    QVERIFY(std::abs(a.mean - b.mean) < 1e-9 * a.mean);
    QVERIFY(std::abs(a.max - b.max) < 1e-9 * a.max);
}

QTEST_APPLESS_MAIN(TestReconstruction)
#include "test_reconstruction.moc"
