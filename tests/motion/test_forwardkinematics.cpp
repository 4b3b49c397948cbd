#include "testdata.h"

#include <motion/forwardkinematics.h>

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace kinema;

namespace {

Eigen::Quaterniond axisRotation(const Eigen::Vector3d& axis, double degrees)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, axis));
}

Joint makeJoint(const char* name, int parent, const Eigen::Vector3d& offset, bool translated)
{
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    if (translated)
        j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    for (Channel c : {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation})
        j.channels.push_back(c);
    return j;
}

// The reference: affine transforms composed along each joint's parent chain,
// T = T_parent * translate(local) * rotate(q), written without the FK code's
// flat plan, quaternion composition or threads.
std::vector<Eigen::Vector3d> referencePositions(const Motion& motion, int frame,
                                                std::vector<Eigen::Quaterniond>* world = nullptr)
{
    const Skeleton& s = motion.skeleton();
    std::vector<Eigen::Affine3d> transforms(s.jointCount());
    std::vector<Eigen::Vector3d> points(s.pointCount());
    for (int j = 0; j < s.jointCount(); ++j) {
        const Eigen::Affine3d local = Eigen::Translation3d(motion.localTranslation(frame, j))
                                      * Eigen::Affine3d(motion.rotation(frame, j).toRotationMatrix());
        transforms[j] = s.joint(j).parent < 0 ? local : transforms[s.joint(j).parent] * local;
        points[j] = transforms[j].translation();
    }
    for (int e = 0; e < s.endSiteCount(); ++e)
        points[s.jointCount() + e] = transforms[s.endSites()[e].parent] * s.endSites()[e].offset;
    if (world) {
        world->clear();
        for (const Eigen::Affine3d& t : transforms)
            world->push_back(Eigen::Quaterniond(t.rotation()));
    }
    return points;
}

double median(std::vector<double> values)
{
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

}  // namespace

class TestForwardKinematics : public QObject {
    Q_OBJECT

private slots:
    void threeJointChain();
    void translatedChildReplacesOffset();
    void matchesReference_data();
    void matchesReference();
    void allFramesEqualPerFrame_data();
    void allFramesEqualPerFrame();
    void shortBuffersAreRefused();
    void estimateGround_data();
    void estimateGround();
    void estimateGroundZUp();
    void emptyMotion();
};

void TestForwardKinematics::threeJointChain()
{
    Skeleton s;
    s.addJoint(makeJoint("root", -1, Eigen::Vector3d(9, 9, 9), true));  // the channels replace this offset
    s.addJoint(makeJoint("mid", 0, Eigen::Vector3d(1, 0, 0), false));
    s.addJoint(makeJoint("tip", 1, Eigen::Vector3d(0, 1, 0), false));
    s.addEndSite({2, Eigen::Vector3d(0, 0, 1)});
    Motion m(s, 1, 1.0 / 30.0);
    m.setLocalTranslation(0, 0, Eigen::Vector3d(1, 2, 3));
    m.rotation(0, 0) = axisRotation(Eigen::Vector3d::UnitZ(), 90);
    m.rotation(0, 1) = axisRotation(Eigen::Vector3d::UnitX(), 90);
    m.rotation(0, 2) = Eigen::Quaterniond::Identity();

    // By hand: Rz90 takes x to y; Rx90 takes y to z and z to -y.
    const std::vector<Eigen::Vector3d> expected = {{1, 2, 3}, {1, 3, 3}, {1, 3, 4}, {2, 3, 4}};
    std::vector<Eigen::Vector3d> positions(4);
    std::vector<Eigen::Quaterniond> world(3);
    forwardKinematics(s, m.frameRotations(0), m.frameTranslations(0), positions, world);
    for (int i = 0; i < 4; ++i)
        QVERIFY2((positions[i] - expected[i]).norm() < 1e-14, qPrintable(QString("point %1").arg(i)));
    QVERIFY(world[0].angularDistance(m.rotation(0, 0)) < 1e-14);
    QVERIFY(world[2].angularDistance(m.rotation(0, 0) * m.rotation(0, 1)) < 1e-14);
    QCOMPARE(forwardKinematics(m, 0), positions);
}

void TestForwardKinematics::translatedChildReplacesOffset()
{
    Skeleton s;
    s.addJoint(makeJoint("root", -1, Eigen::Vector3d::Zero(), false));
    s.addJoint(makeJoint("slider", 0, Eigen::Vector3d(5, 5, 5), true));
    Motion m(s, 1, 1.0 / 30.0);
    m.rotation(0, 0) = axisRotation(Eigen::Vector3d::UnitY(), 180);
    m.setLocalTranslation(0, 1, Eigen::Vector3d(1, 0, 0));
    const auto p = forwardKinematics(m, 0);
    QVERIFY((p[1] - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-14);
    // The rest pose keeps the offset.
    QVERIFY((forwardKinematics(s, m.restPose())[1] - Eigen::Vector3d(5, 5, 5)).norm() < 1e-14);
}

void TestForwardKinematics::matchesReference_data()
{
    test::addClipRows();
}

void TestForwardKinematics::matchesReference()
{
    QFETCH(QString, clip);
    const Motion m = test::loadClip(clip);
    const double scale = m.skeleton().height();
    const int step = std::max(1, m.frameCount() / 60);
    std::vector<Eigen::Quaterniond> world(m.jointCount()), expectedWorld;
    std::vector<Eigen::Vector3d> positions(m.skeleton().pointCount());
    double worst = 0.0, worstRotation = 0.0;
    for (int f = 0; f < m.frameCount(); f += step) {
        forwardKinematics(m.skeleton(), m.frameRotations(f), m.frameTranslations(f), positions, world);
        const auto expected = referencePositions(m, f, &expectedWorld);
        for (size_t i = 0; i < positions.size(); ++i)
            worst = std::max(worst, (positions[i] - expected[i]).norm());
        for (int j = 0; j < m.jointCount(); ++j)
            worstRotation = std::max(worstRotation, world[j].angularDistance(expectedWorld[j]));
    }
    QVERIFY2(worst < 1e-11 * scale, qPrintable(QString::number(worst)));
    QVERIFY2(worstRotation < 1e-11, qPrintable(QString::number(worstRotation)));
}

void TestForwardKinematics::allFramesEqualPerFrame_data()
{
    matchesReference_data();
}

void TestForwardKinematics::allFramesEqualPerFrame()
{
    QFETCH(QString, clip);
    const Motion m = test::loadClip(clip);
    const int points = m.skeleton().pointCount();
    const auto all = forwardKinematicsAll(m);
    QCOMPARE(all.size(), size_t(points) * m.frameCount());
    for (int f = 0; f < m.frameCount(); ++f) {
        const auto one = forwardKinematics(m, f);
        QVERIFY2(std::equal(one.begin(), one.end(), all.begin() + size_t(f) * points),
                 qPrintable(QString("frame %1").arg(f)));
    }
    // A range, into a fresh vector and into a caller's buffer.
    const int first = m.frameCount() / 3, count = m.frameCount() / 4;
    const auto range = forwardKinematicsRange(m, first, count);
    QVERIFY(std::equal(range.begin(), range.end(), all.begin() + size_t(first) * points));
    std::vector<Eigen::Vector3d> buffer(range.size(), Eigen::Vector3d::Constant(-1));
    forwardKinematicsRange(m, first, count, buffer);
    QVERIFY(buffer == range);
    // Ranges past the end are clamped.
    QCOMPARE(forwardKinematicsRange(m, m.frameCount() - 2, 100).size(), size_t(2) * points);
    QVERIFY(forwardKinematicsRange(m, -5, 0).empty());
}

void TestForwardKinematics::shortBuffersAreRefused()
{
    const Motion m = test::loadClip("walk_cmu_05_01.bvh");
    std::vector<Eigen::Vector3d> tooShort(m.skeleton().pointCount() - 1, Eigen::Vector3d::Constant(7));
    forwardKinematics(m.skeleton(), m.frameRotations(0), m.frameTranslations(0), tooShort);
    QVERIFY(std::all_of(tooShort.begin(), tooShort.end(), [](const auto& p) { return p == Eigen::Vector3d::Constant(7); }));
    std::vector<Eigen::Vector3d> positions(m.skeleton().pointCount(), Eigen::Vector3d::Constant(7));
    forwardKinematics(m.skeleton(), m.frameRotations(0).first(3), m.frameTranslations(0), positions);
    QCOMPARE(positions[0], Eigen::Vector3d::Constant(7).eval());
    std::vector<Eigen::Vector3d> range(10, Eigen::Vector3d::Constant(7));
    forwardKinematicsRange(m, 0, 5, range);
    QCOMPARE(range[0], Eigen::Vector3d::Constant(7).eval());
    // A frame outside the clip gives zeros rather than reading past the end.
    const auto outside = forwardKinematics(m, m.frameCount());
    QVERIFY(std::all_of(outside.begin(), outside.end(), [](const auto& p) { return p.isZero(); }));
}

void TestForwardKinematics::estimateGround_data()
{
    matchesReference_data();
}

// Up is Y on every shipped clip, including the iClone run whose RL_BoneRoot
// bind is Z-up and whose frames turn it upright; the feet are on the floor.
void TestForwardKinematics::estimateGround()
{
    QFETCH(QString, clip);
    const Motion m = test::loadClip(clip);
    const Skeleton& s = m.skeleton();
    const auto all = forwardKinematicsAll(m);
    const Ground ground = kinema::estimateGround(m, all);
    QCOMPARE(ground.upAxis, 1);
    QCOMPARE(ground.upSign, 1.0);
    const Ground again = kinema::estimateGround(m);
    QCOMPARE(again.floorHeight, ground.floorHeight);

    const int points = s.pointCount();
    std::vector<double> lowestFoot, head, pelvis;
    for (int f = 0; f < m.frameCount(); ++f) {
        double low = INFINITY;
        for (JointRole r : {JointRole::LeftFoot, JointRole::RightFoot, JointRole::LeftToe, JointRole::RightToe})
            low = std::min(low, ground.height(all[size_t(f) * points + s.roleJoint(r)]));
        lowestFoot.push_back(low);
        head.push_back(ground.height(all[size_t(f) * points + s.roleJoint(JointRole::Head)]));
        pelvis.push_back(ground.height(all[size_t(f) * points + s.roleJoint(JointRole::Pelvis)]));
    }
    const double stature = median(head);
    QVERIFY(stature > 0.0);
    const double footMedian = median(lowestFoot) / stature;
    const double footLowest = *std::min_element(lowestFoot.begin(), lowestFoot.end()) / stature;
    const double onFloor = std::count_if(lowestFoot.begin(), lowestFoot.end(), [&](double h) { return h < 0.1 * stature; })
                           / double(lowestFoot.size());
    const QString figures = QString("foot median %1, lowest %2, on floor %3, pelvis %4")
                                .arg(footMedian)
                                .arg(footLowest)
                                .arg(onFloor)
                                .arg(median(pelvis) / stature);
    QVERIFY2(footMedian < 0.08, qPrintable(figures));
    QVERIFY2(footLowest > -0.1, qPrintable(figures));
    QVERIFY2(onFloor > 0.75, qPrintable(figures));
    QVERIFY2(median(pelvis) / stature > 0.45 && median(pelvis) / stature < 0.8, qPrintable(figures));
}

// The same walk turned to Z-up: up follows the figure, not a fixed axis.
void TestForwardKinematics::estimateGroundZUp()
{
    Motion m = test::loadClip("walk_cmu_05_01.bvh");
    const Ground yUp = kinema::estimateGround(m);
    const Eigen::Quaterniond turn = axisRotation(Eigen::Vector3d::UnitX(), 90);  // Y to Z
    for (int f = 0; f < m.frameCount(); ++f) {
        m.rotation(f, 0) = turn * m.rotation(f, 0);
        m.setLocalTranslation(f, 0, turn * m.rootTranslation(f));
    }
    const Ground zUp = kinema::estimateGround(m);
    QCOMPARE(zUp.upAxis, 2);
    QCOMPARE(zUp.upSign, 1.0);
    QVERIFY(std::abs(zUp.floorHeight - yUp.floorHeight) < 1e-9 * m.skeleton().height());

    // Upside down: up is -Z, and the floor is measured along it.
    const Eigen::Quaterniond flip = axisRotation(Eigen::Vector3d::UnitX(), 180);
    for (int f = 0; f < m.frameCount(); ++f) {
        m.rotation(f, 0) = flip * m.rotation(f, 0);
        m.setLocalTranslation(f, 0, flip * m.rootTranslation(f));
    }
    const Ground down = kinema::estimateGround(m);
    QCOMPARE(down.upAxis, 2);
    QCOMPARE(down.upSign, -1.0);
    QVERIFY(std::abs(down.floorHeight - yUp.floorHeight) < 1e-9 * m.skeleton().height());
}

void TestForwardKinematics::emptyMotion()
{
    const Motion empty;
    QVERIFY(forwardKinematicsAll(empty).empty());
    const Ground g = kinema::estimateGround(empty);
    QCOMPARE(g.upAxis, 1);
    QCOMPARE(g.floorHeight, 0.0);
    // A span of positions that does not cover the motion is not read.
    const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    std::vector<Eigen::Vector3d> few(3, Eigen::Vector3d::Zero());
    const Ground fallback = kinema::estimateGround(walk, few);
    QVERIFY(std::isfinite(fallback.floorHeight));
}

QTEST_APPLESS_MAIN(TestForwardKinematics)
#include "test_forwardkinematics.moc"
