#include "testdata.h"

#include <motion/jointlimits.h>
#include <motion/rotation.h>

#include <QTest>

#include <cmath>
#include <cstring>
#include <random>

using namespace kinema;

namespace {

bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), sizeof(double) * 4) == 0;
}

// A root and one child whose rotation is given per frame as Euler angles.
Motion twoJointMotion(const std::vector<Eigen::Vector3d>& childDegrees, std::string childName = "Spine")
{
    Skeleton skeleton;
    Joint root;
    root.name = "Hips";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    skeleton.addJoint(root);
    Joint child;
    child.name = std::move(childName);
    child.parent = 0;
    child.offset = Eigen::Vector3d(0, 10, 0);
    child.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    skeleton.addJoint(child);
    skeleton.addEndSite({1, Eigen::Vector3d(0, 5, 0)});
    Motion motion(skeleton, static_cast<int>(childDegrees.size()), 1.0 / 30.0);
    for (int f = 0; f < motion.frameCount(); ++f)
        motion.rotation(f, 1) = quaternionFromEuler(childDegrees[f], RotationOrder::ZXY);
    return motion;
}

}  // namespace

class TestJointLimits : public QObject {
    Q_OBJECT

private slots:
    void angleRange_data();
    void angleRange();
    void defaultMargins();
    void captureIsInsideItsLimits_data();
    void captureIsInsideItsLimits();
    void stillJointsDisabled();
    void observedRangePlusMargin();
    void wrapThrough180();
    void fullTurnIsFullRange();
    void clampPullsBackToTheLimit();
    void clampWidensToTheOriginal();
    void clampLeavesOthersAlone();
    void allowsMatchesClamp();
};

void TestJointLimits::angleRange_data()
{
    QTest::addColumn<double>("min");
    QTest::addColumn<double>("max");
    QTest::addColumn<double>("angle");
    QTest::addColumn<bool>("inside");
    QTest::addColumn<double>("width");
    QTest::newRow("inside") << -30.0 << 40.0 << 10.0 << true << 70.0;
    QTest::newRow("at the end") << -30.0 << 40.0 << 40.0 << true << 70.0;
    QTest::newRow("outside") << -30.0 << 40.0 << 50.0 << false << 70.0;
    QTest::newRow("a turn away") << -30.0 << 40.0 << 370.0 << true << 70.0;
    QTest::newRow("wrapped, near 180") << 150.0 << -160.0 << 179.0 << true << 50.0;
    QTest::newRow("wrapped, past 180") << 150.0 << -160.0 << -170.0 << true << 50.0;
    QTest::newRow("wrapped, unwrapped form") << 150.0 << -160.0 << 195.0 << true << 50.0;
    QTest::newRow("wrapped, outside") << 150.0 << -160.0 << 0.0 << false << 50.0;
    QTest::newRow("full") << -180.0 << 180.0 << 93.0 << true << 360.0;
    QTest::newRow("nan") << -180.0 << 180.0 << std::nan("") << false << 360.0;
}

void TestJointLimits::angleRange()
{
    QFETCH(double, min);
    QFETCH(double, max);
    QFETCH(double, angle);
    QFETCH(bool, inside);
    QFETCH(double, width);
    const AngleRange range{min, max};
    QCOMPARE(range.contains(angle), inside);
    QCOMPARE(range.width(), width);
    QCOMPARE(range.wraps(), min > max);
}

void TestJointLimits::defaultMargins()
{
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton& s = walk.skeleton();
    for (JointRole hinge : {JointRole::LeftKnee, JointRole::RightKnee, JointRole::LeftElbow, JointRole::RightElbow})
        QCOMPARE(JointLimits::defaultMargin(s, s.roleJoint(hinge)), 15.0);
    for (JointRole ball : {JointRole::LeftShoulder, JointRole::RightHip, JointRole::Pelvis, JointRole::Neck})
        QCOMPARE(JointLimits::defaultMargin(s, s.roleJoint(ball)), 45.0);
    QCOMPARE(JointLimits::defaultMargin(s, s.findJoint("LeftFingerBase")), 45.0);  // no role
    QCOMPARE(JointLimits::defaultMargin(s, -1), 45.0);
}

void TestJointLimits::captureIsInsideItsLimits_data()
{
    test::addClipRows();
}

void TestJointLimits::captureIsInsideItsLimits()
{
    // The defaults must never pull a captured pose in: clamping any frame's
    // rotation, with any other frame as the original, returns it bit-exact.
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    const JointLimits limits = JointLimits::fromMotion(motion);
    QCOMPARE(limits.jointCount(), motion.jointCount());
    const int step = std::max(1, motion.frameCount() / 60);
    for (int j = 0; j < motion.jointCount(); ++j) {
        for (int f = 0; f < motion.frameCount(); f += step) {
            const Eigen::Quaterniond& q = motion.rotation(f, j);
            const Eigen::Quaterniond& other = motion.rotation((f * 7 + 13) % motion.frameCount(), j);
            if (!sameBits(limits.clamp(motion.skeleton(), j, q, other), q) ||
                !limits.allows(motion.skeleton(), j, q, other))
                QFAIL(qPrintable(QStringLiteral("%1: joint %2 (%3) frame %4 was clamped")
                                     .arg(clip)
                                     .arg(j)
                                     .arg(QString::fromStdString(motion.skeleton().joint(j).name))
                                     .arg(f)));
        }
    }
}

void TestJointLimits::stillJointsDisabled()
{
    Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    const int j = walk.skeleton().roleJoint(JointRole::LeftElbow);
    for (int f = 0; f < walk.frameCount(); ++f)
        walk.rotation(f, j) = walk.rotation(0, j);
    const JointLimits limits = JointLimits::fromMotion(walk);
    QVERIFY(!limits.limit(j).enabled);
    QVERIFY(limits.limit(walk.skeleton().roleJoint(JointRole::RightElbow)).enabled);
    // A disabled joint is not clamped.
    const Eigen::Quaterniond far = quaternionFromEuler({170, 0, 0}, walk.skeleton().joint(j).rotationOrder);
    QVERIFY(sameBits(limits.clamp(walk.skeleton(), j, far, walk.rotation(0, j)), far));
    QCOMPARE(JointLimits::fromMotion(Motion()).jointCount(), 0);
}

void TestJointLimits::observedRangePlusMargin()
{
    // The child turns about X from -10 to 50 degrees and about Y from 0 to 20.
    std::vector<Eigen::Vector3d> angles;
    for (int f = 0; f <= 60; ++f)
        angles.emplace_back(-10.0 + f, f / 3.0, 0.0);
    const Motion ball = twoJointMotion(angles);
    const JointLimit l = JointLimits::fromMotion(ball).limit(1);
    QVERIFY(l.enabled);
    QVERIFY(std::abs(l.axes[0].min - (-55.0)) < 1e-9);
    QVERIFY(std::abs(l.axes[0].max - 95.0) < 1e-9);
    QVERIFY(std::abs(l.axes[1].min - (-45.0)) < 1e-9);
    QVERIFY(std::abs(l.axes[1].max - 65.0) < 1e-9);
    QVERIFY(std::abs(l.axes[2].min - (-45.0)) < 1e-9);  // still axis: the margin alone
    QVERIFY(std::abs(l.axes[2].max - 45.0) < 1e-9);
    // The same on a knee gets the hinge margin.
    Motion knee = twoJointMotion(angles, "LeftLeg");
    knee.skeleton().setRoleJoint(JointRole::LeftKnee, 1);
    const JointLimit k = JointLimits::fromMotion(knee).limit(1);
    QVERIFY(std::abs(k.axes[0].min - (-25.0)) < 1e-9);
    QVERIFY(std::abs(k.axes[0].max - 65.0) < 1e-9);
}

void TestJointLimits::wrapThrough180()
{
    // About Y from 170 through 180 to -170 (190): one run of 20 degrees.
    std::vector<Eigen::Vector3d> angles;
    for (int f = 0; f <= 20; ++f)
        angles.emplace_back(0.0, 170.0 + f, 0.0);
    const Motion motion = twoJointMotion(angles);
    const JointLimits limits = JointLimits::fromMotion(motion);
    const AngleRange y = limits.limit(1).axes[1];
    QVERIFY2(y.wraps(), qPrintable(QStringLiteral("[%1, %2]").arg(y.min).arg(y.max)));
    QVERIFY(std::abs(y.width() - 110.0) < 1e-9);
    QVERIFY(y.contains(180.0) && y.contains(-175.0) && y.contains(130.0) && y.contains(-130.0));
    QVERIFY(!y.contains(0.0) && !y.contains(90.0));
    for (int f = 0; f < motion.frameCount(); ++f)
        QVERIFY(sameBits(limits.clamp(motion.skeleton(), 1, motion.rotation(f, 1), motion.rotation(0, 1)),
                         motion.rotation(f, 1)));
    // From the pose at 175: an edit to -140 stays (inside, across 180); one
    // to -60 goes to the nearer end, -125, not the other way round to 125.
    const Eigen::Quaterniond original = motion.rotation(5, 1);
    const Eigen::Quaterniond inside = quaternionFromEuler({0, -140, 0}, RotationOrder::ZXY);
    QVERIFY(sameBits(limits.clamp(motion.skeleton(), 1, inside, original), inside));
    const Eigen::Quaterniond outside = quaternionFromEuler({0, -60, 0}, RotationOrder::ZXY);
    const Eigen::Quaterniond clamped = limits.clamp(motion.skeleton(), 1, outside, original);
    const Eigen::Quaterniond expected = quaternionFromEuler({0, y.max, 0}, RotationOrder::ZXY);
    QVERIFY(clamped.angularDistance(expected) < 1e-9);
}

void TestJointLimits::fullTurnIsFullRange()
{
    std::vector<Eigen::Vector3d> angles;
    for (int f = 0; f <= 36; ++f)
        angles.emplace_back(0.0, 0.0, 10.0 * f);  // a whole turn about Z
    const JointLimit l = JointLimits::fromMotion(twoJointMotion(angles)).limit(1);
    QVERIFY(l.enabled);
    QCOMPARE(l.axes[2].min, -180.0);
    QCOMPARE(l.axes[2].max, 180.0);
    QCOMPARE(l.axes[2].width(), 360.0);
}

void TestJointLimits::clampPullsBackToTheLimit()
{
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton& s = walk.skeleton();
    const JointLimits limits = JointLimits::fromMotion(walk);
    const int knee = s.roleJoint(JointRole::LeftKnee);
    const RotationOrder order = s.joint(knee).rotationOrder;
    const JointLimit& l = limits.limit(knee);
    QVERIFY(l.enabled);
    // Pick the knee's largest axis (its hinge) and bend 90 degrees past the limit.
    int hinge = 0;
    for (int a = 1; a < 3; ++a)
        if (l.axes[a].width() > l.axes[hinge].width())
            hinge = a;
    QVERIFY(l.axes[hinge].width() < 360.0);
    const int f = 200;
    const Eigen::Quaterniond original = walk.rotation(f, knee);
    Eigen::Vector3d e = eulerFromQuaternion(original, order);
    e[hinge] = l.axes[hinge].max + 60.0;
    const Eigen::Quaterniond edited = quaternionFromEuler(e, order);
    const Eigen::Quaterniond clamped = limits.clamp(s, knee, edited, original);
    QVERIFY(!sameBits(clamped, edited));
    QVERIFY(!limits.allows(s, knee, edited, original));
    const Eigen::Vector3d c = eulerFromQuaternion(clamped, order, &e);
    QVERIFY2(std::abs(c[hinge] - l.axes[hinge].max) < 1e-6, qPrintable(QString::number(c[hinge])));
    for (int a = 0; a < 3; ++a)
        if (a != hinge)
            QVERIFY(std::abs(c[a] - e[a]) < 1e-6);
    // Nearer the other end: to the min.
    e[hinge] = l.axes[hinge].min - 20.0;
    const Eigen::Vector3d low =
        eulerFromQuaternion(limits.clamp(s, knee, quaternionFromEuler(e, order), original), order, &e);
    QVERIFY(std::abs(low[hinge] - l.axes[hinge].min) < 1e-6);
}

void TestJointLimits::clampWidensToTheOriginal()
{
    // A limit of [0, 10] on X; the capture holds X at 30.
    std::vector<Eigen::Vector3d> angles{{30, 5, 0}, {30, 6, 0}};
    const Motion motion = twoJointMotion(angles);
    JointLimits limits(motion.jointCount());
    JointLimit l;
    l.enabled = true;
    l.axes[0] = {0.0, 10.0};
    limits.setLimit(1, l);
    const Eigen::Quaterniond original = motion.rotation(0, 1);
    // Changing Y only: X stays where the capture has it.
    const Eigen::Quaterniond yOnly = quaternionFromEuler({30, 40, 0}, RotationOrder::ZXY);
    QVERIFY(sameBits(limits.clamp(motion.skeleton(), 1, yOnly, original), yOnly));
    // Pushing X further out stops at the original.
    const Eigen::Vector3d further{45, 5, 0};
    const Eigen::Quaterniond clamped =
        limits.clamp(motion.skeleton(), 1, quaternionFromEuler(further, RotationOrder::ZXY), original);
    QVERIFY(clamped.angularDistance(original) < 1e-9);
    // Moving X back inside is free.
    const Eigen::Quaterniond in = quaternionFromEuler({5, 5, 0}, RotationOrder::ZXY);
    QVERIFY(sameBits(limits.clamp(motion.skeleton(), 1, in, original), in));
}

void TestJointLimits::clampLeavesOthersAlone()
{
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    const JointLimits limits = JointLimits::fromMotion(walk);
    const Eigen::Quaterniond q = quaternionFromEuler({150, 80, -120}, RotationOrder::ZXY);
    QVERIFY(sameBits(limits.clamp(walk.skeleton(), -1, q, q), q));
    QVERIFY(sameBits(limits.clamp(walk.skeleton(), walk.jointCount(), q, q), q));
    QVERIFY(sameBits(JointLimits().clamp(walk.skeleton(), 3, q, q), q));
    const Eigen::Quaterniond nan(std::nan(""), 0, 0, 0);
    QVERIFY(std::isnan(limits.clamp(walk.skeleton(), 3, nan, q).w()));
}

void TestJointLimits::allowsMatchesClamp()
{
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    const Skeleton& s = walk.skeleton();
    const JointLimits limits = JointLimits::fromMotion(walk);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-180.0, 180.0);
    int refused = 0;
    for (int i = 0; i < 2000; ++i) {
        const int j = static_cast<int>(rng() % walk.jointCount());
        const Eigen::Quaterniond original = walk.rotation(static_cast<int>(rng() % walk.frameCount()), j);
        const Eigen::Quaterniond q =
            quaternionFromEuler({angle(rng), angle(rng) / 2.0, angle(rng)}, s.joint(j).rotationOrder);
        const bool allowed = limits.allows(s, j, q, original);
        QCOMPARE(allowed, sameBits(limits.clamp(s, j, q, original), q));
        refused += allowed ? 0 : 1;
    }
    QVERIFY(refused > 100);  // random rotations mostly lie outside a capture's ranges
}

QTEST_GUILESS_MAIN(TestJointLimits)
#include "test_jointlimits.moc"
