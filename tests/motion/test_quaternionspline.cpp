#include "testdata.h"

#include <motion/quaternionspline.h>
#include <motion/rotation.h>

#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

const std::vector<double> kKnots = {0.0, 0.4, 1.5, 1.7, 3.0, 4.1};

std::vector<Eigen::Quaterniond> wobbly()
{
    std::vector<Eigen::Quaterniond> q;
    for (double k : kKnots)
        q.push_back(quaternionFromEuler(Eigen::Vector3d(40 * std::sin(k), 70 * std::cos(1.3 * k), 25 * k), RotationOrder::ZXY));
    return q;
}

}  // namespace

class TestQuaternionSpline : public QObject {
    Q_OBJECT

private slots:
    void exactAtKnotsAndUnit_data();
    void exactAtKnotsAndUnit();
    void constantVelocityIsSlerp_data();
    void constantVelocityIsSlerp();
    void angularVelocityIsContinuous();
    void angularVelocityMatchesDerivative();
    void signsDoNotMatter();
    void endVelocities();
    void convergesFasterThanSlerp();
    void beatsSlerpOnMocap_data();
    void beatsSlerpOnMocap();
    void hermiteSegmentMatchesSpline();
    void badInput();
};

void TestQuaternionSpline::exactAtKnotsAndUnit_data()
{
    QTest::addColumn<int>("count");
    QTest::newRow("two") << 2;
    QTest::newRow("three") << 3;
    QTest::newRow("six") << 6;
}

void TestQuaternionSpline::exactAtKnotsAndUnit()
{
    QFETCH(int, count);
    std::vector<double> knots(kKnots.begin(), kKnots.begin() + count);
    std::vector<Eigen::Quaterniond> q = wobbly();
    q.resize(count);
    const QuaternionSpline s(knots, q);
    QCOMPARE(s.size(), count);
    for (int i = 0; i < count; ++i) {
        QVERIFY(angularDistance(s.value(knots[i]), q[i]) < 1e-15);
        QCOMPARE(s.value(knots[i]).coeffs(), s.rotations()[i].coeffs());  // exact, not just close
    }
    for (double t = knots.front(); t <= knots.back(); t += 0.01)
        QVERIFY(std::abs(s.value(t).norm() - 1.0) < 1e-13);
    // Outside the knots: the end rotations.
    QVERIFY(angularDistance(s.value(-5.0), q.front()) < 1e-15);
    QVERIFY(angularDistance(s.value(99.0), q.back()) < 1e-15);
}

void TestQuaternionSpline::constantVelocityIsSlerp_data()
{
    QTest::addColumn<bool>("uniform");
    QTest::newRow("uniform knots") << true;
    QTest::newRow("uneven knots") << false;
}

// A rotation at constant angular velocity is reproduced exactly, in between
// the knots too: the three-point tangents see no curvature.
void TestQuaternionSpline::constantVelocityIsSlerp()
{
    QFETCH(bool, uniform);
    const Eigen::Quaterniond start = quaternionFromEuler(Eigen::Vector3d(10, -20, 30), RotationOrder::XYZ);
    const Eigen::Vector3d omega = Eigen::Vector3d(0.3, -0.5, 0.8);  // rad per unit of t
    std::vector<double> knots = uniform ? std::vector<double>{0, 1, 2, 3, 4} : std::vector<double>{0, 0.3, 1.9, 2.2, 4};
    std::vector<Eigen::Quaterniond> q;
    for (double k : knots)
        q.push_back(start * quaternionExp(omega * k));
    const QuaternionSpline s(knots, q);
    for (double t = 0.0; t <= 4.0; t += 0.037) {
        QVERIFY2(angularDistance(s.value(t), start * quaternionExp(omega * t)) < 1e-12, qPrintable(QString::number(t)));
        QVERIFY((s.angularVelocity(t) - omega).norm() < 1e-12);
    }
}

void TestQuaternionSpline::angularVelocityIsContinuous()
{
    const QuaternionSpline s(kKnots, wobbly());
    for (size_t i = 1; i + 1 < kKnots.size(); ++i) {
        const Eigen::Vector3d before = s.angularVelocity(kKnots[i] - 1e-9);
        const Eigen::Vector3d after = s.angularVelocity(kKnots[i] + 1e-9);
        QVERIFY2((before - after).norm() < 1e-6 * std::max(1.0, before.norm()),
                 qPrintable(QString("knot %1: %2").arg(i).arg((before - after).norm())));
        QVERIFY((s.angularVelocity(kKnots[i]) - s.knotVelocities()[i]).norm() < 1e-9);
    }
}

void TestQuaternionSpline::angularVelocityMatchesDerivative()
{
    const QuaternionSpline s(kKnots, wobbly());
    const double h = 1e-6;
    for (double t = 0.05; t < 4.05; t += 0.09) {
        // q(t + h) = q(t) exp(v h) to first order.
        const Eigen::Vector3d numeric = quaternionLog(s.value(t - h).conjugate() * s.value(t + h)) / (2.0 * h);
        QVERIFY2((numeric - s.angularVelocity(t)).norm() < 1e-5 * std::max(1.0, numeric.norm()),
                 qPrintable(QString::number(t)));
    }
}

void TestQuaternionSpline::signsDoNotMatter()
{
    std::vector<Eigen::Quaterniond> q = wobbly();
    const QuaternionSpline reference(kKnots, q);
    q[1].coeffs() *= -1.0;
    q[4].coeffs() *= -1.0;
    q[2].coeffs() *= 2.5;  // not unit either
    const QuaternionSpline flipped(kKnots, q);
    for (double t = 0.0; t <= 4.1; t += 0.05)
        QVERIFY(angularDistance(reference.value(t), flipped.value(t)) < 1e-12);
    // The stored rotations are aligned: each within 90 degrees of the one before.
    for (int i = 1; i < flipped.size(); ++i)
        QVERIFY(flipped.rotations()[i].dot(flipped.rotations()[i - 1]) >= 0.0);
}

void TestQuaternionSpline::endVelocities()
{
    QuaternionSpline::Options options;
    options.startVelocity = Eigen::Vector3d::Zero();
    options.endVelocity = Eigen::Vector3d(0, 1, 0);
    const QuaternionSpline s(kKnots, wobbly(), options);
    QVERIFY(s.angularVelocity(kKnots.front()).norm() < 1e-12);
    QVERIFY((s.angularVelocity(kKnots.back()) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-12);
    QVERIFY(angularDistance(s.value(kKnots.back()), wobbly().back()) < 1e-12);
}

// On a smooth curve the spline's error falls with the cube of the knot
// spacing (slerp's with the square): halving the spacing gains about 8x.
void TestQuaternionSpline::convergesFasterThanSlerp()
{
    auto truth = [](double t) { return quaternionExp(Eigen::Vector3d(0.8 * std::sin(t), 0.5 * std::cos(0.7 * t), 0.3 * t)); };
    auto errors = [&](double h) {
        std::vector<double> knots;
        std::vector<Eigen::Quaterniond> q;
        for (int i = 0; i * h <= 10.0 + 1e-9; ++i) {
            knots.push_back(i * h);
            q.push_back(truth(i * h));
        }
        const QuaternionSpline s(knots, q);
        double spline = 0.0, slerp = 0.0;
        for (double t = 1.0; t < 9.0; t += 0.0137) {
            const int i = int(t / h);
            spline = std::max(spline, angularDistance(s.value(t), truth(t)));
            slerp = std::max(slerp, angularDistance(kinema::slerpShortest(q[i], q[i + 1], t / h - i), truth(t)));
        }
        return std::make_pair(spline, slerp);
    };
    const auto coarse = errors(0.2), fine = errors(0.1);
    QVERIFY2(coarse.first / fine.first > 6.0, qPrintable(QString::number(coarse.first / fine.first)));
    QVERIFY(coarse.second / fine.second < 4.5);
    QVERIFY(fine.first < 0.05 * fine.second);
}

void TestQuaternionSpline::beatsSlerpOnMocap_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<QString>("joint");
    QTest::newRow("walk elbow") << "walk_cmu_05_01.bvh" << "LeftForeArm";
    QTest::newRow("dance shoulder") << "dance_cmu_05_02.bvh" << "RightArm";
    QTest::newRow("iClone punch forearm") << "punch_cmu_02_05_iclone.bvh" << "CC_Base_R_Forearm";
}

// Rebuilding a joint's rotation curve from every 16th frame: the spline errs
// less than piecewise slerp. (At finer steps both are down to the capture's
// jitter, about 0.1 degree on CMU data, and tie.)
void TestQuaternionSpline::beatsSlerpOnMocap()
{
    QFETCH(QString, clip);
    QFETCH(QString, joint);
    const Motion m = test::loadClip(clip.toUtf8().constData());
    const int j = m.skeleton().findJoint(joint.toStdString());
    QVERIFY(j >= 0);
    const int step = 16;
    std::vector<double> knots;
    std::vector<Eigen::Quaterniond> q;
    for (int f = 1; f < m.frameCount(); f += step) {  // frame 0 is a T-pose in several files
        knots.push_back(f);
        q.push_back(m.rotation(f, j));
    }
    const QuaternionSpline s(knots, q);
    double splineError = 0.0, slerpError = 0.0;
    for (int f = int(knots.front()); f <= int(knots.back()); ++f) {
        const int i = std::min(int((f - knots.front()) / step), int(q.size()) - 2);
        const double u = (f - knots[i]) / step;
        splineError += angularDistance(s.value(f), m.rotation(f, j));
        slerpError += angularDistance(kinema::slerpShortest(q[i], q[i + 1], u), m.rotation(f, j));
    }
    QVERIFY2(splineError < 0.9 * slerpError, qPrintable(QString("%1 vs %2").arg(splineError).arg(slerpError)));
}

void TestQuaternionSpline::hermiteSegmentMatchesSpline()
{
    const std::vector<Eigen::Quaterniond> q = wobbly();
    const QuaternionSpline s(kKnots, q);
    const int i = 2;
    const double h = kKnots[i + 1] - kKnots[i];
    for (double u = 0.0; u <= 1.0; u += 0.1) {
        const Eigen::Quaterniond a = QuaternionSpline::hermite(s.rotations()[i], s.knotVelocities()[i] * h,
                                                               s.rotations()[i + 1], s.knotVelocities()[i + 1] * h, u);
        QVERIFY(angularDistance(a, s.value(kKnots[i] + u * h)) < 1e-12);
    }
    const Eigen::Vector3d v = QuaternionSpline::knotVelocity(q[1], kKnots[2] - kKnots[1], q[2], q[3], kKnots[3] - kKnots[2]);
    QVERIFY((v - s.knotVelocities()[2]).norm() < 1e-12);
}

void TestQuaternionSpline::badInput()
{
    const QuaternionSpline empty;
    QVERIFY(empty.empty());
    QCOMPARE(empty.value(1.0).coeffs(), Eigen::Quaterniond::Identity().coeffs());
    QVERIFY(empty.angularVelocity(0.0).isZero());
    const Eigen::Quaterniond a = quaternionFromEuler(Eigen::Vector3d(0, 30, 0), RotationOrder::XYZ);
    const Eigen::Quaterniond b = quaternionFromEuler(Eigen::Vector3d(0, 60, 0), RotationOrder::XYZ);
    const QuaternionSpline s({0.0, 1.0, 1.0, NAN, 2.0, 3.0},
                             {a, b, a, a, Eigen::Quaterniond(0, 0, 0, 0), Eigen::Quaterniond(NAN, 0, 0, 0)});
    QCOMPARE(s.size(), 2);
    QVERIFY(angularDistance(s.value(0.5), kinema::slerpShortest(a, b, 0.5)) < 1e-12);
    QVERIFY(angularDistance(s.value(NAN), a) < 1e-15);
    const QuaternionSpline one({5.0}, {b});
    QVERIFY(angularDistance(one.value(0.0), b) < 1e-15);
    QVERIFY(one.angularVelocity(5.0).isZero());
    // Half-turn steps: the short way, still unit and exact at the knots.
    std::vector<Eigen::Quaterniond> turns;
    for (int k = 0; k < 5; ++k)
        turns.push_back(quaternionFromEuler(Eigen::Vector3d(0, 0, 179.0 * k), RotationOrder::XYZ));
    const QuaternionSpline fast({0, 1, 2, 3, 4}, turns);
    for (double t = 0; t <= 4.0; t += 0.01)
        QVERIFY(std::abs(fast.value(t).norm() - 1.0) < 1e-12 && fast.value(t).coeffs().allFinite());
    for (int k = 0; k < 5; ++k)
        QVERIFY(angularDistance(fast.value(k), turns[k]) < 1e-12);
}

QTEST_APPLESS_MAIN(TestQuaternionSpline)
#include "test_quaternionspline.moc"
