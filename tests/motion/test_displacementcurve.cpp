#include "testdata.h"

#include <motion/displacementcurve.h>
#include <motion/rotation.h>

#include <QTest>

#include <cmath>
#include <cstring>

using namespace kinema;

namespace {

bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::memcmp(a.coeffs().data(), b.coeffs().data(), sizeof(double) * 4) == 0;
}

bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

}  // namespace

class TestDisplacementCurve : public QObject {
    Q_OBJECT

private slots:
    void weights_data();
    void weights();
    void zeroSlopeAtEndsAndKey();
    void derivativeMatchesFiniteDifferences();
    void barsAtTheKey();
    void affectedFrames();
    void applyOnWalk();
    void overlappingBarsCompose();
    void badInput();
};

void TestDisplacementCurve::weights_data()
{
    QTest::addColumn<double>("t");
    QTest::addColumn<double>("expected");
    // Bar [10, 40] with the key at 20: halfway on each side weighs one half.
    QTest::newRow("before") << 5.0 << 0.0;
    QTest::newRow("start") << 10.0 << 0.0;
    QTest::newRow("quarter") << 12.5 << 0.15625;
    QTest::newRow("middle left") << 15.0 << 0.5;
    QTest::newRow("key") << 20.0 << 1.0;
    QTest::newRow("middle right") << 30.0 << 0.5;
    QTest::newRow("three quarters right") << 35.0 << 0.15625;
    QTest::newRow("end") << 40.0 << 0.0;
    QTest::newRow("after") << 41.0 << 0.0;
    QTest::newRow("far after") << 1e9 << 0.0;
}

void TestDisplacementCurve::weights()
{
    QFETCH(double, t);
    QFETCH(double, expected);
    DisplacementCurve curve;
    QCOMPARE(curve.addKey(10.0, 20.0, 40.0), 0);
    QVERIFY(std::abs(curve.weight(0, t) - expected) < 1e-15);
    if (expected == 0.0 || expected == 1.0)
        QCOMPARE(curve.weight(0, t), expected);  // exactly
}

void TestDisplacementCurve::zeroSlopeAtEndsAndKey()
{
    const DisplacementKey key{10.0, 20.0, 40.0};
    for (double t : {10.0, 10.0 + 1e-9, 20.0 - 1e-9, 20.0, 20.0 + 1e-9, 40.0 - 1e-9, 40.0})
        QVERIFY2(std::abs(DisplacementCurve::weightDerivative(key, t)) < 1e-8, qPrintable(QString::number(t)));
    for (double t = 9.0; t < 41.0; t += 0.1) {
        const double w = DisplacementCurve::weight(key, t);
        QVERIFY(w >= 0.0 && w <= 1.0);
        // Rising before the key, falling after.
        const double d = DisplacementCurve::weightDerivative(key, t);
        QVERIFY(t < 20.0 ? d >= 0.0 : d <= 0.0);
    }
}

void TestDisplacementCurve::derivativeMatchesFiniteDifferences()
{
    const DisplacementKey key{-3.0, 1.5, 2.0};
    const double h = 1e-7;
    for (double t = -2.9; t < 2.0; t += 0.05) {
        if (std::abs(t - 1.5) < 1e-6)
            continue;
        const double numeric = (DisplacementCurve::weight(key, t + h) - DisplacementCurve::weight(key, t - h)) / (2 * h);
        QVERIFY2(std::abs(numeric - DisplacementCurve::weightDerivative(key, t)) < 1e-5, qPrintable(QString::number(t)));
    }
}

void TestDisplacementCurve::barsAtTheKey()
{
    DisplacementCurve curve;
    curve.addKey(5.0, 5.0, 9.0);   // starts at its key
    curve.addKey(3.0, 1.0, 0.0);   // given backwards: ordered to [1, 3] around... the key
    QCOMPARE(curve.weight(0, 5.0), 1.0);
    QCOMPARE(curve.weight(0, 4.999), 0.0);
    QVERIFY(curve.weight(0, 6.0) > 0.5);
    const DisplacementKey& k = curve.keys()[1];
    QVERIFY(k.start <= k.key && k.key <= k.end);
    QCOMPARE(curve.weight(1, k.key), 1.0);
    // A bar of zero length still weighs 1 at its key.
    curve.addKey(7.0, 7.0, 7.0);
    QCOMPARE(curve.weight(2, 7.0), 1.0);
    QCOMPARE(curve.weight(2, 7.0001), 0.0);
}

void TestDisplacementCurve::affectedFrames()
{
    DisplacementCurve curve;
    QVERIFY(curve.affectedFrames(100).first > curve.affectedFrames(100).second);
    curve.addKey(10.0, 20.0, 40.0);
    QCOMPARE(curve.affectedFrames(100), std::make_pair(11, 39));
    curve.addKey(60.5, 70.0, 120.0);
    QCOMPARE(curve.affectedFrames(100), std::make_pair(11, 99));
    DisplacementCurve point;
    point.addKey(3.0, 3.0, 3.0);
    QCOMPARE(point.affectedFrames(10), std::make_pair(3, 3));
    QVERIFY(point.affectedFrames(0).first > point.affectedFrames(0).second);
}

void TestDisplacementCurve::applyOnWalk()
{
    const Motion original = test::loadClip("walk_cmu_05_01.bvh");
    Motion edited = original;
    const int elbow = original.skeleton().roleJoint(JointRole::LeftElbow);
    const int root = 0;
    DisplacementCurve curve;
    curve.addKey(100.0, 130.0, 190.0);
    curve.addKey(300.0, 320.0, 330.0);
    PoseOffset bend;
    bend.rotations[elbow] = quaternionExp(Eigen::Vector3d(0, 0, 0.8));
    bend.translations[root] = Eigen::Vector3d(0, 2, 0);
    PoseOffset twist;
    twist.rotations[elbow] = quaternionExp(Eigen::Vector3d(0.5, 0, 0));
    const std::vector<PoseOffset> offsets = {bend, twist};
    curve.apply(edited, offsets);

    QCOMPARE(edited.frameCount(), original.frameCount());
    for (int f = 0; f < original.frameCount(); ++f) {
        const bool inside = (f > 100 && f < 190) || (f > 300 && f < 330);
        for (int j = 0; j < original.jointCount(); ++j) {
            const bool same = sameBits(edited.rotation(f, j), original.rotation(f, j));
            if (!inside || j != elbow)
                QVERIFY2(same, qPrintable(QString("frame %1 joint %2").arg(f).arg(j)));
        }
        const bool rootSame = sameBits(edited.rootTranslation(f), original.rootTranslation(f));
        QVERIFY(rootSame == !(f > 100 && f < 190));
        if (!inside)
            continue;
        // The elbow turned by exactly w times the offset's angle about its axis.
        const int k = f < 200 ? 0 : 1;
        const double w = curve.weight(k, f);
        const Eigen::Quaterniond applied = original.rotation(f, elbow).conjugate() * edited.rotation(f, elbow);
        const Eigen::Vector3d expected = w * quaternionLog(offsets[k].rotations.at(elbow));
        QVERIFY2((quaternionLog(applied) - expected).norm() < 1e-12, qPrintable(QString("frame %1").arg(f)));
        if (k == 0)
            QVERIFY((edited.rootTranslation(f) - original.rootTranslation(f) - w * Eigen::Vector3d(0, 2, 0)).norm() < 1e-12);
    }
    // In full at the keys.
    QVERIFY(angularDistance(edited.rotation(130, elbow), original.rotation(130, elbow) * bend.rotations[elbow]) < 1e-14);
    QVERIFY(angularDistance(edited.rotation(320, elbow), original.rotation(320, elbow) * twist.rotations[elbow]) < 1e-14);

    // One offset for every key: the propagation case.
    Motion propagated = original;
    curve.apply(propagated, bend);
    QVERIFY(angularDistance(propagated.rotation(320, elbow), original.rotation(320, elbow) * bend.rotations[elbow]) < 1e-14);
    QVERIFY(sameBits(propagated.rotation(250, elbow), original.rotation(250, elbow)));
}

void TestDisplacementCurve::overlappingBarsCompose()
{
    Skeleton s;
    Joint j;
    j.name = "root";
    j.channels = {Channel::Zrotation};
    s.addJoint(j);
    Motion m(s, 30, 1.0 / 30.0);
    DisplacementCurve curve;
    curve.addKey(0.0, 10.0, 20.0);
    curve.addKey(5.0, 15.0, 25.0);
    PoseOffset a, b;
    a.rotations[0] = quaternionExp(Eigen::Vector3d(0, 0, 0.4));
    b.rotations[0] = quaternionExp(Eigen::Vector3d(0, 0, 0.2));
    curve.apply(m, std::vector<PoseOffset>{a, b});
    // Offsets about one axis add their weighted angles.
    for (int f = 0; f < 30; ++f) {
        const double expected = 0.4 * curve.weight(0, f) + 0.2 * curve.weight(1, f);
        QVERIFY(std::abs(quaternionLog(m.rotation(f, 0)).z() - expected) < 1e-12);
    }
}

void TestDisplacementCurve::badInput()
{
    DisplacementCurve curve;
    QCOMPARE(curve.addKey(NAN, 1.0, 2.0), -1);
    QCOMPARE(curve.addKey(0.0, INFINITY, 2.0), -1);
    QCOMPARE(curve.keyCount(), 0);
    QCOMPARE(curve.weight(3, 1.0), 0.0);
    QCOMPARE(curve.weight(-1, 1.0), 0.0);
    QCOMPARE(DisplacementCurve::weight(DisplacementKey{0, 1, 2}, NAN), 0.0);

    Motion m = test::loadClip("walk_cmu_05_01.bvh");
    const Motion original = m;
    curve.addKey(10.0, 20.0, 30.0);
    curve.addKey(40.0, 50.0, 60.0);
    PoseOffset bad;
    bad.rotations[-1] = Eigen::Quaterniond::Identity();
    bad.rotations[9999] = Eigen::Quaterniond::Identity();
    bad.rotations[3] = Eigen::Quaterniond(0, 0, 0, 0);
    bad.rotations[4] = Eigen::Quaterniond(NAN, 0, 0, 0);
    bad.translations[5] = Eigen::Vector3d(1, 1, 1);  // joint 5 has no position channels
    bad.translations[0] = Eigen::Vector3d(NAN, 0, 0);
    // Fewer offsets than keys: the second key has none.
    curve.apply(m, std::span<const PoseOffset>(&bad, 1));
    for (int f = 0; f < m.frameCount(); ++f) {
        for (int j = 0; j < m.jointCount(); ++j)
            QVERIFY(sameBits(m.rotation(f, j), original.rotation(f, j)));
        QVERIFY(sameBits(m.rootTranslation(f), original.rootTranslation(f)));
    }
    // Bars beyond the clip touch nothing and do not crash.
    DisplacementCurve outside;
    outside.addKey(-50.0, -20.0, -1.0);
    outside.addKey(1e6, 2e6, 3e6);
    PoseOffset ok;
    ok.rotations[1] = quaternionExp(Eigen::Vector3d(0.1, 0, 0));
    outside.apply(m, ok);
    for (int f = 0; f < m.frameCount(); ++f)
        QVERIFY(sameBits(m.rotation(f, 1), original.rotation(f, 1)));
}

QTEST_APPLESS_MAIN(TestDisplacementCurve)
#include "test_displacementcurve.moc"
