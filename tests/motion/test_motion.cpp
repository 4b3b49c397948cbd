#include "testdata.h"

#include <motion/motion.h>
#include <motion/rotation.h>

#include <QTest>

using namespace kinema;

namespace {

// Eigen quaternions have no operator==; compare coefficients exactly.
bool same(const std::vector<Eigen::Quaterniond>& a, const std::vector<Eigen::Quaterniond>& b)
{
    return a.size() == b.size()
           && std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) { return x.coeffs() == y.coeffs(); });
}

}  // namespace

class TestMotion : public QObject {
    Q_OBJECT

private slots:
    void layoutOfTheClips_data();
    void layoutOfTheClips();
    void resizeRepeatsTheLastFrame();
    void sliceCopiesFrames();
    void posesOutOfRange();
};

void TestMotion::layoutOfTheClips_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("translated");
    QTest::newRow("cgspeed walk") << "walk_cmu_05_01.bvh" << 599 << 31 << 1;
    QTest::newRow("iClone run") << "run_cmu_02_03_iclone.bvh" << 86 << 101 << 1;
    QTest::newRow("MakeHuman") << "runleap_cmu_49_04_makehuman.bvh" << 252 << 165 << 1;
}

void TestMotion::layoutOfTheClips()
{
    QFETCH(QString, clip);
    QFETCH(int, frames);
    QFETCH(int, joints);
    QFETCH(int, translated);
    const Motion m = test::loadClip(clip.toUtf8().constData());
    QCOMPARE(m.frameCount(), frames);
    QCOMPARE(m.jointCount(), joints);
    QCOMPARE(m.skeleton().translatedJointCount(), translated);
    QCOMPARE(m.rotations().size(), size_t(frames) * joints);
    QCOMPARE(m.translations().size(), size_t(frames) * translated);
    QCOMPARE(m.frameRotations(frames - 1).data(), m.rotations().data() + size_t(frames - 1) * joints);
    QVERIFY(std::abs(m.duration() - frames * m.frameTime()) < 1e-12);
    // Joints without position channels sit at their offset.
    QCOMPARE(m.localTranslation(5, 1), m.skeleton().joint(1).offset);
    QCOMPARE(m.rootTranslation(5), m.frameTranslations(5)[0]);
}

void TestMotion::resizeRepeatsTheLastFrame()
{
    Motion m = test::loadClip("walk_cmu_05_01.bvh").slice(10, 20);
    const Pose last = m.pose(19);
    m.resize(25);
    QCOMPARE(m.frameCount(), 25);
    for (int f = 20; f < 25; ++f) {
        QVERIFY(same(m.pose(f).rotations, last.rotations));
        QCOMPARE(m.pose(f).translations, last.translations);
    }
    m.resize(3);
    QCOMPARE(m.frameCount(), 3);
    m.resize(-4);
    QCOMPARE(m.frameCount(), 0);
    // From nothing: the rest pose, offsets as translations.
    m.resize(2);
    QVERIFY(same(m.pose(1).rotations, m.restPose().rotations));
    QCOMPARE(m.rootTranslation(1), m.skeleton().joint(0).offset);
}

void TestMotion::sliceCopiesFrames()
{
    const Motion m = test::loadClip("walk_cmu_131_01_3dsmax.bvh");
    const Motion s = m.slice(100, 50);
    QCOMPARE(s.frameCount(), 50);
    QCOMPARE(s.frameTime(), m.frameTime());
    for (int f = 0; f < 50; ++f)
        QVERIFY(same(s.pose(f).rotations, m.pose(100 + f).rotations));
    QCOMPARE(m.slice(990, 100).frameCount(), 4);
    QCOMPARE(m.slice(-10, 5).frameCount(), 5);
    QCOMPARE(m.slice(5000, 5).frameCount(), 0);
    QCOMPARE(s.skeleton().roleJoint(JointRole::LeftHand), m.skeleton().roleJoint(JointRole::LeftHand));
}

void TestMotion::posesOutOfRange()
{
    Motion m = test::loadClip("walk_cmu_05_01.bvh").slice(0, 4);
    const Motion before = m;
    QVERIFY(same(m.pose(-1).rotations, m.restPose().rotations));
    QCOMPARE(m.pose(4).translations, m.restPose().translations);
    Pose wrong = m.pose(2);
    m.setPose(9, wrong);
    m.setPose(-1, wrong);
    for (int f = 0; f < 4; ++f)
        QVERIFY(same(m.pose(f).rotations, before.pose(f).rotations));
    // A pose with more joints than the skeleton fills what fits.
    wrong.rotations.resize(100, quaternionFromEuler(Eigen::Vector3d(0, 90, 0), RotationOrder::XYZ));
    m.setPose(1, wrong);
    QVERIFY(same(m.pose(1).rotations, std::vector<Eigen::Quaterniond>(wrong.rotations.begin(), wrong.rotations.begin() + 31)));
    QVERIFY(same(m.pose(2).rotations, before.pose(2).rotations));
    // And one with fewer leaves the rest of the frame alone.
    Pose shorter;
    shorter.rotations.assign(2, Eigen::Quaterniond::Identity());
    m.setPose(3, shorter);
    QVERIFY(m.rotation(3, 0).isApprox(Eigen::Quaterniond::Identity()));
    QCOMPARE(m.rotation(3, 5).coeffs(), before.rotation(3, 5).coeffs());
}

QTEST_APPLESS_MAIN(TestMotion)
#include "test_motion.moc"
