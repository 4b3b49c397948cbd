#include "testdata.h"

#include <analysis/posedistance.h>
#include <motion/forwardkinematics.h>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace kinema;

namespace {

// Root (position channels) -> child at (0, 2, 0) -> end site at (1, 0, 0).
Skeleton twoBones()
{
    Skeleton s;
    Joint root;
    root.name = "root";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    s.addJoint(root);
    Joint child;
    child.name = "child";
    child.parent = 0;
    child.offset = {0, 2, 0};
    child.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    s.addJoint(child);
    s.addEndSite({1, {1, 0, 0}});
    return s;
}

// A copy of `frame` turned about the up axis by `degrees` around the world
// origin and moved by `shift` on the floor: the same pose struck elsewhere.
Motion movedCopy(const Motion& motion, int frame, double degrees, const Eigen::Vector3d& shift, const Ground& ground)
{
    Motion out = motion.slice(frame, 1);
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    up[ground.upAxis] = ground.upSign;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, up));
    out.rotation(0, 0) = turn * out.rotation(0, 0);
    // The root's local translation is its world position (no parent).
    out.setLocalTranslation(0, 0, turn * motion.rootTranslation(frame) + shift);
    return out;
}

}  // namespace

class TestPoseDistance : public QObject {
    Q_OBJECT

private slots:
    void hierarchyWeights();
    void handComputedPositional();
    void handComputedRotational();
    void zeroSymmetricPositive_data();
    void zeroSymmetricPositive();
    void rootAlignedIgnoresPlaceAndHeading_data();
    void rootAlignedIgnoresPlaceAndHeading();
    void scaleFreeAcrossUnits();
    void badWeightsFallBack();
};

void TestPoseDistance::hierarchyWeights()
{
    const Skeleton s = twoBones();
    QCOMPARE(PoseDistance::hierarchyWeights(s), (std::vector<double>{1.0, 2.0, 3.0}));
    QCOMPARE(PoseDistance::uniformWeights(s), (std::vector<double>{1.0, 1.0, 1.0}));
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh").slice(0, 2);
    const auto w = PoseDistance::hierarchyWeights(walk.skeleton());
    // Extremities outweigh the centre: a hand and a foot against the pelvis.
    const Skeleton& k = walk.skeleton();
    QVERIFY(w[k.roleJoint(JointRole::LeftHand)] > w[k.roleJoint(JointRole::Pelvis)]);
    QVERIFY(w[k.roleJoint(JointRole::RightFoot)] > w[k.roleJoint(JointRole::RightHip)]);
    QCOMPARE(w[k.roleJoint(JointRole::Pelvis)], 1.0);
}

void TestPoseDistance::handComputedPositional()
{
    const Skeleton s = twoBones();
    const PoseDistance distance(s);
    const std::vector<Eigen::Vector3d> a = {{0, 0, 0}, {0, 2, 0}, {1, 2, 0}};
    const std::vector<Eigen::Vector3d> b = {{0, 0, 1}, {0, 2, 0}, {1, 0, 0}};
    // 1 * 1^2 + 2 * 0 + 3 * 2^2
    QCOMPARE(distance.positional(a, b), 13.0);
    PoseDistance uniform(s);
    uniform.setPointWeights(PoseDistance::uniformWeights(s));
    QCOMPARE(uniform.positional(a, b), 5.0);
}

void TestPoseDistance::handComputedRotational()
{
    const Skeleton s = twoBones();
    PoseDistance distance(s);
    distance.setRootPositionWeight(0.5);
    Pose a{{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}};
    Pose b = a;
    const double angle = 60.0 * std::numbers::pi / 180.0;
    b.rotations[1] = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
    b.translations[0] = {0, 0, 2};
    // w0 |dp|^2 + w_child (1 - cos^2(angle / 2)) = 0.5 * 4 + 2 * sin^2(30 deg)
    const double expected = 2.0 + 2.0 * std::pow(std::sin(angle / 2.0), 2);
    QVERIFY(std::abs(distance.rotational(a, b) - expected) < 1e-12);
    // q and -q are the same rotation.
    Pose c = b;
    c.rotations[1].coeffs() *= -1.0;
    QVERIFY(std::abs(distance.rotational(a, c) - expected) < 1e-12);
    // Default w0 is 1 / height^2: the root term is scale-free.
    const PoseDistance defaults(s);
    QVERIFY(std::abs(defaults.rootPositionWeight() - 1.0 / (s.height() * s.height())) < 1e-15);
}

void TestPoseDistance::zeroSymmetricPositive_data()
{
    test::addClipRows();
}

void TestPoseDistance::zeroSymmetricPositive()
{
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip).slice(0, 60);
    const Ground ground = estimateGround(motion);
    const PoseDistance distance(motion.skeleton());
    for (PoseSpace space : {PoseSpace{}, PoseSpace{true, false}, PoseSpace{true, true}}) {
        for (int f : {1, 30}) {
            QCOMPARE(distance.positional(motion, f, ground, motion, f, ground, space), 0.0);
            QVERIFY(std::abs(distance.rotational(motion, f, ground, motion, f, ground, space)) < 1e-12);
        }
        const double p12 = distance.positional(motion, 1, ground, motion, 45, ground, space);
        const double p21 = distance.positional(motion, 45, ground, motion, 1, ground, space);
        const double r12 = distance.rotational(motion, 1, ground, motion, 45, ground, space);
        const double r21 = distance.rotational(motion, 45, ground, motion, 1, ground, space);
        QVERIFY(p12 > 0.0 && std::isfinite(p12));
        QVERIFY(r12 > 0.0 && std::isfinite(r12));
        QVERIFY(std::abs(p12 - p21) <= 1e-12 * p12);
        QVERIFY(std::abs(r12 - r21) <= 1e-12 * r12);
    }
    // Out-of-range frames give 0 rather than reading past the clip.
    QCOMPARE(distance.rotational(motion, -1, motion, 3), 0.0);
    QVERIFY(std::isfinite(distance.positional(motion, 0, motion, 10000)));
}

void TestPoseDistance::rootAlignedIgnoresPlaceAndHeading_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("frame");
    QTest::newRow("walk") << QString("walk_cmu_05_01.bvh") << 200;
    QTest::newRow("dance") << QString("dance_cmu_05_02.bvh") << 500;
    QTest::newRow("iclone punch") << QString("punch_cmu_02_05_iclone.bvh") << 300;
}

void TestPoseDistance::rootAlignedIgnoresPlaceAndHeading()
{
    QFETCH(QString, clip);
    QFETCH(int, frame);
    const Motion motion = test::loadClip(clip);
    const Ground ground = estimateGround(motion);
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    shift[(ground.upAxis + 1) % 3] = 150.0;
    shift[(ground.upAxis + 2) % 3] = -80.0;
    const Motion moved = movedCopy(motion, frame, 137.0, shift, ground);
    const PoseDistance distance(motion.skeleton());
    const PoseSpace aligned{true, false};
    QVERIFY(distance.positional(motion, frame, ground, moved, 0, ground, PoseSpace{}) > 1.0);
    const double p = distance.positional(motion, frame, ground, moved, 0, ground, aligned);
    const double r = distance.rotational(motion, frame, ground, moved, 0, ground, aligned);
    QVERIFY2(p < 1e-12 * distance.positional(motion, frame, ground, motion, frame + 40, ground, aligned) + 1e-12,
             qPrintable(QString::number(p)));
    QVERIFY2(r < 1e-12, qPrintable(QString::number(r)));
    // A different pose is still different once aligned.
    QVERIFY(distance.positional(motion, frame, ground, motion, frame + 40, ground, aligned) > 1.0);
}

void TestPoseDistance::scaleFreeAcrossUnits()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh").slice(0, 100);
    const Motion big = test::scaledCopy(motion, 100.0);
    const Ground g = estimateGround(motion), bigGround = estimateGround(big);
    const PoseDistance distance(motion.skeleton());
    const PoseSpace space{true, true};
    const double small = distance.positional(motion, 10, g, motion, 70, g, space);
    const double across = distance.positional(motion, 10, g, big, 70, bigGround, space);
    QVERIFY(std::abs(small - across) < 1e-9 * small);
    QVERIFY(distance.positional(motion, 10, g, big, 10, bigGround, space) < 1e-20);
    const double rotSmall = distance.rotational(motion, 10, g, motion, 70, g, space);
    const double rotAcross = distance.rotational(motion, 10, g, big, 70, bigGround, space);
    QVERIFY(std::abs(rotSmall - rotAcross) < 1e-9 * rotSmall);
}

void TestPoseDistance::badWeightsFallBack()
{
    const Skeleton s = twoBones();
    PoseDistance distance(s);
    distance.setPointWeights({5.0, NAN, -1.0});
    QCOMPARE(distance.pointWeights(), (std::vector<double>{5.0, 2.0, 3.0}));
    distance.setPointWeights({1.0});  // wrong size: the defaults
    QCOMPARE(distance.pointWeights(), PoseDistance::hierarchyWeights(s));
    distance.setJointWeights({0.0, 4.0});
    QCOMPARE(distance.jointWeights(), (std::vector<double>{0.0, 4.0}));
    distance.setRootPositionWeight(INFINITY);
    QVERIFY(std::isfinite(distance.rootPositionWeight()));
}

QTEST_APPLESS_MAIN(TestPoseDistance)
#include "test_posedistance.moc"
