#include <motion/rotation.h>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace kinema;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d axisMatrix(int axis, double degrees)
{
    return Eigen::AngleAxisd(degrees * kDeg, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// R = R_first * R_second * R_third, built from matrices independently of the quaternion code.
Eigen::Matrix3d referenceMatrix(const Eigen::Vector3d& degreesXYZ, RotationOrder order)
{
    const auto axes = rotationAxes(order);
    return axisMatrix(axes[0], degreesXYZ[axes[0]]) * axisMatrix(axes[1], degreesXYZ[axes[1]])
           * axisMatrix(axes[2], degreesXYZ[axes[2]]);
}

struct AngleRow {
    const char* name;
    double first, second, third;  // by position in the order
    bool gimbal;
};

// Angles by position in the order: first, middle, last axis. The middle one
// decides gimbal lock (+-90).
const AngleRow kAngles[] = {
    {"zero", 0, 0, 0, false},
    {"small", 10, 20, 30, false},
    {"negative", -45, 60, -120, false},
    {"large outer", 170, -80, -175, false},
    {"near lock", 30, 89.999, -40, false},
    {"very near lock", 30, 89.9999999, -40, false},
    {"just under -90", -100, -89.99, 120, false},
    {"lock +90", 25, 90, 40, true},
    {"lock -90", -60, -90, 15, true},
    {"lock +90 outer 180", 180, 90, -180, true},
    {"half turns", 180, 0, 180, false},
    {"quarter turns", 90, 45, -90, false},
};

}  // namespace

class TestRotation : public QObject {
    Q_OBJECT

private slots:
    void orderNames();
    void eulerRoundTrip_data();
    void eulerRoundTrip();
    void compositionMatchesMatrices_data();
    void compositionMatchesMatrices();
    void nearUnwrapping_data();
    void nearUnwrapping();
    void nearPicksTurnsAndSecondSolution();
    void gimbalLockSplitNearHint();
    void badQuaternionGivesFiniteAngles();
    void slerpShortest();
    void logExp_data();
    void logExp();
    void angularDistancePrecision();
};

void TestRotation::orderNames()
{
    for (RotationOrder order : kAllRotationOrders) {
        QCOMPARE(rotationOrderFromName(rotationOrderName(order)), std::optional(order));
        const auto axes = rotationAxes(order);
        QCOMPARE(rotationOrderFromAxes(axes[0], axes[1], axes[2]), std::optional(order));
    }
    QVERIFY(!rotationOrderFromName("XXY"));
    QVERIFY(!rotationOrderFromAxes(0, 0, 1));
    QCOMPARE(rotationOrderName(RotationOrder::ZXY), std::string_view("ZXY"));
}

static void addAngleRows()
{
    QTest::addColumn<int>("order");
    QTest::addColumn<double>("first");
    QTest::addColumn<double>("second");
    QTest::addColumn<double>("third");
    QTest::addColumn<bool>("gimbal");
    for (RotationOrder order : kAllRotationOrders)
        for (const AngleRow& row : kAngles)
            QTest::addRow("%s %s", rotationOrderName(order).data(), row.name)
                << static_cast<int>(order) << row.first << row.second << row.third << row.gimbal;
}

static Eigen::Vector3d byAxis(RotationOrder order, double first, double second, double third)
{
    const auto axes = rotationAxes(order);
    Eigen::Vector3d angles;
    angles[axes[0]] = first;
    angles[axes[1]] = second;
    angles[axes[2]] = third;
    return angles;
}

void TestRotation::eulerRoundTrip_data()
{
    addAngleRows();
}

void TestRotation::eulerRoundTrip()
{
    QFETCH(int, order);
    QFETCH(double, first);
    QFETCH(double, second);
    QFETCH(double, third);
    QFETCH(bool, gimbal);
    const auto o = static_cast<RotationOrder>(order);
    const Eigen::Vector3d angles = byAxis(o, first, second, third);
    const Eigen::Quaterniond q = quaternionFromEuler(angles, o);
    QVERIFY(std::abs(q.norm() - 1.0) < 1e-14);

    const Eigen::Vector3d back = eulerFromQuaternion(q, o);
    QVERIFY(back.allFinite());
    // The same rotation, always.
    const double error = angularDistance(q, quaternionFromEuler(back, o));
    // Near the lock either branch of the extraction loses about 1e-8 rad.
    QVERIFY2(error < 1e-8, qPrintable(QString::number(error)));
    // The principal triple: middle angle in [-90, 90], outer ones in (-180, 180].
    const auto axes = rotationAxes(o);
    QVERIFY(std::abs(back[axes[1]]) <= 90.0 + 1e-9);
    QVERIFY(std::abs(back[axes[0]]) <= 180.0 + 1e-9 && std::abs(back[axes[2]]) <= 180.0 + 1e-9);
    // Principal input comes back unchanged, except in gimbal lock where only
    // the sum is determined and the last angle is 0 by convention.
    const bool principal = std::abs(second) < 90.0 && first > -180.0 && first < 180.0 && third > -180.0
                           && third < 180.0;
    if (principal && std::abs(second) < 89.9999) {
        QVERIFY2((back - angles).norm() < 1e-9, qPrintable(QString("%1 %2 %3").arg(back.x()).arg(back.y()).arg(back.z())));
    }
    if (gimbal) {
        QCOMPARE(back[axes[2]], 0.0);
        QVERIFY(std::abs(std::abs(back[axes[1]]) - 90.0) < 1e-9);
    }
}

void TestRotation::compositionMatchesMatrices_data()
{
    addAngleRows();
}

void TestRotation::compositionMatchesMatrices()
{
    QFETCH(int, order);
    QFETCH(double, first);
    QFETCH(double, second);
    QFETCH(double, third);
    const auto o = static_cast<RotationOrder>(order);
    const Eigen::Vector3d angles = byAxis(o, first, second, third);
    const Eigen::Matrix3d expected = referenceMatrix(angles, o);
    const Eigen::Matrix3d actual = quaternionFromEuler(angles, o).toRotationMatrix();
    QVERIFY2((expected - actual).norm() < 1e-13, qPrintable(QString::number((expected - actual).norm())));
    // And the extracted angles rebuild the same matrix through the reference.
    const Eigen::Matrix3d rebuilt = referenceMatrix(eulerFromQuaternion(quaternionFromEuler(angles, o), o), o);
    QVERIFY((expected - rebuilt).norm() < 1e-8);
}

void TestRotation::nearUnwrapping_data()
{
    QTest::addColumn<int>("order");
    for (RotationOrder order : kAllRotationOrders)
        QTest::newRow(rotationOrderName(order).data()) << static_cast<int>(order);
}

// A curve that winds past +-180 on the outer axes and takes its middle angle
// through 90 and beyond: frame by frame, `near` must follow it continuously
// where the principal solution jumps.
void TestRotation::nearUnwrapping()
{
    QFETCH(int, order);
    const auto o = static_cast<RotationOrder>(order);
    const auto axes = rotationAxes(o);
    const int frames = 400;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    double maxStep = 0.0;
    int jumpsWithoutNear = 0;
    Eigen::Vector3d previousPrincipal = Eigen::Vector3d::Zero();
    for (int f = 0; f < frames; ++f) {
        const double s = static_cast<double>(f) / (frames - 1);
        Eigen::Vector3d angles;
        angles[axes[0]] = 30.0 + 500.0 * s;          // winds through 180, 360, 540
        angles[axes[1]] = 40.0 + 80.0 * std::sin(3.0 * s);  // up to 120: past the lock
        angles[axes[2]] = -20.0 - 400.0 * s * s;
        const Eigen::Quaterniond q = quaternionFromEuler(angles, o);
        const Eigen::Vector3d e = eulerFromQuaternion(q, o, f == 0 ? nullptr : &previous);
        QVERIFY(angularDistance(q, quaternionFromEuler(e, o)) < 1e-9);
        if (f > 0) {
            maxStep = std::max(maxStep, (e - previous).cwiseAbs().maxCoeff());
            const Eigen::Vector3d principal = eulerFromQuaternion(q, o);
            if ((principal - previousPrincipal).cwiseAbs().maxCoeff() > 90.0)
                ++jumpsWithoutNear;
            previousPrincipal = principal;
        } else {
            previousPrincipal = e;
        }
        // Away from the lock the followed curve is the input curve itself.
        if (std::abs(std::cos(angles[axes[1]] * kDeg)) > 0.05)
            QVERIFY2((e - angles).norm() < 1e-6,
                     qPrintable(QString("frame %1: %2 %3 %4").arg(f).arg(e.x()).arg(e.y()).arg(e.z())));
        previous = e;
    }
    // Input steps are at most about 2.5 degrees per frame.
    QVERIFY2(maxStep < 3.0, qPrintable(QString::number(maxStep)));
    QVERIFY(jumpsWithoutNear > 0);  // the test curve does exercise unwrapping
}

void TestRotation::nearPicksTurnsAndSecondSolution()
{
    const Eigen::Vector3d angles(10.0, 20.0, 30.0);
    const Eigen::Quaterniond q = quaternionFromEuler(angles, RotationOrder::ZYX);
    const Eigen::Vector3d nearTurns(730.0, -340.0, 395.0);
    const Eigen::Vector3d e = eulerFromQuaternion(q, RotationOrder::ZYX, &nearTurns);
    QVERIFY((e - Eigen::Vector3d(730.0, -340.0, 390.0)).norm() < 1e-9);

    // Near the second triple (x+180, 180-y, z+180 for ZYX, whose middle is Y).
    const Eigen::Vector3d second(190.0, 160.0, 210.0);
    const Eigen::Vector3d e2 = eulerFromQuaternion(q, RotationOrder::ZYX, &second);
    QVERIFY((e2 - second).norm() < 1e-9);
}

void TestRotation::gimbalLockSplitNearHint()
{
    // In lock only x + s z is determined; the hint decides the split.
    for (RotationOrder order : kAllRotationOrders) {
        const auto axes = rotationAxes(order);
        Eigen::Vector3d angles;
        angles[axes[0]] = 50.0;
        angles[axes[1]] = 90.0;
        angles[axes[2]] = 20.0;
        const Eigen::Quaterniond q = quaternionFromEuler(angles, order);
        const Eigen::Vector3d hint = angles + Eigen::Vector3d(0.5, -0.25, 0.75);
        const Eigen::Vector3d e = eulerFromQuaternion(q, order, &hint);
        QVERIFY(angularDistance(q, quaternionFromEuler(e, order)) < 1e-9);
        QVERIFY2((e - angles).norm() < 1.0, qPrintable(QString("%1 %2 %3").arg(e.x()).arg(e.y()).arg(e.z())));
    }
}

void TestRotation::badQuaternionGivesFiniteAngles()
{
    const Eigen::Quaterniond zero(0, 0, 0, 0);
    QCOMPARE(eulerFromQuaternion(zero, RotationOrder::XYZ), Eigen::Vector3d::Zero().eval());
    const Eigen::Quaterniond nan(NAN, 0, 0, 0);
    QVERIFY(eulerFromQuaternion(nan, RotationOrder::ZXY).allFinite());
    const Eigen::Vector3d hint(360.0, 0.0, -360.0);
    QVERIFY((eulerFromQuaternion(zero, RotationOrder::ZXY, &hint) - hint).norm() < 1e-12);
    // A non-unit quaternion means the same rotation as its normalisation.
    const Eigen::Quaterniond q = quaternionFromEuler(Eigen::Vector3d(10, 20, 30), RotationOrder::YZX);
    const Eigen::Quaterniond scaled(q.coeffs() * 3.0);
    QVERIFY((eulerFromQuaternion(scaled, RotationOrder::YZX) - Eigen::Vector3d(10, 20, 30)).norm() < 1e-9);
}

void TestRotation::slerpShortest()
{
    const Eigen::Quaterniond a = quaternionFromEuler(Eigen::Vector3d(0, 0, 0), RotationOrder::XYZ);
    const Eigen::Quaterniond b = quaternionFromEuler(Eigen::Vector3d(0, 100, 0), RotationOrder::XYZ);
    QVERIFY(angularDistance(kinema::slerpShortest(a, b, 0.0), a) < 1e-12);
    QVERIFY(angularDistance(kinema::slerpShortest(a, b, 1.0), b) < 1e-12);
    const Eigen::Quaterniond mid = kinema::slerpShortest(a, b, 0.5);
    QVERIFY(std::abs(angularDistance(a, mid) - 50.0 * kDeg) < 1e-12);
    QVERIFY(std::abs(mid.norm() - 1.0) < 1e-14);
    // -b is the same rotation; the interpolation still takes the short way.
    const Eigen::Quaterniond minusB(-b.coeffs());
    QVERIFY(angularDistance(kinema::slerpShortest(a, minusB, 0.5), mid) < 1e-12);
    // Extrapolation continues along the great circle.
    QVERIFY(std::abs(angularDistance(a, kinema::slerpShortest(a, b, 1.5)) - 150.0 * kDeg) < 1e-9);
    // Nearly equal rotations fall back to normalised lerp without losing accuracy.
    const Eigen::Quaterniond c = quaternionFromEuler(Eigen::Vector3d(0, 1e-4, 0), RotationOrder::XYZ);
    QVERIFY(std::abs(angularDistance(a, kinema::slerpShortest(a, c, 0.25)) - 0.25e-4 * kDeg) < 1e-12);
}

void TestRotation::logExp_data()
{
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("z");
    QTest::newRow("zero") << 0.0 << 0.0 << 0.0;
    QTest::newRow("tiny") << 1e-14 << -2e-14 << 3e-15;
    QTest::newRow("small") << 1e-6 << 2e-6 << -1e-6;
    QTest::newRow("one radian") << 0.6 << 0.0 << 0.8;
    QTest::newRow("large") << -1.5 << 2.0 << 1.0;
    QTest::newRow("almost pi") << 0.0 << 0.0 << std::numbers::pi - 1e-9;
}

void TestRotation::logExp()
{
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, z);
    const Eigen::Vector3d v(x, y, z);
    const Eigen::Quaterniond q = quaternionExp(v);
    QVERIFY(std::abs(q.norm() - 1.0) < 1e-14);
    const Eigen::Quaterniond reference(Eigen::AngleAxisd(v.norm(), v.norm() > 0 ? v.normalized() : Eigen::Vector3d::UnitX()));
    QVERIFY(angularDistance(q, reference) < 1e-12);
    QVERIFY((quaternionLog(q) - v).norm() < 1e-12);
    // q and -q are one rotation and have one log.
    QVERIFY((quaternionLog(Eigen::Quaterniond(-q.coeffs())) - v).norm() < 1e-12);
}

void TestRotation::angularDistancePrecision()
{
    const Eigen::Quaterniond a = quaternionFromEuler(Eigen::Vector3d(10, 20, 30), RotationOrder::ZXY);
    for (double angle : {1e-9, 1e-6, 0.1, 1.0, 3.0}) {
        const Eigen::Quaterniond b = a * quaternionExp(Eigen::Vector3d(0, angle, 0));
        QVERIFY2(std::abs(angularDistance(a, b) - angle) < 1e-12 * std::max(1.0, angle),
                 qPrintable(QString("%1 vs %2").arg(angularDistance(a, b)).arg(angle)));
        QVERIFY(std::abs(angularDistance(a, Eigen::Quaterniond(-b.coeffs())) - angle) < 1e-12 * std::max(1.0, angle));
    }
}

QTEST_APPLESS_MAIN(TestRotation)
#include "test_rotation.moc"
