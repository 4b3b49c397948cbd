#include <motion/spline.h>

#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

// Non-uniform knots, as key poses give them.
const std::vector<double> kKnots = {-1.0, 0.0, 0.5, 2.0, 2.2, 4.0, 7.5};

double cubic(double t) { return 0.5 * t * t * t - 2.0 * t * t + t - 3.0; }
double cubicSlope(double t) { return 1.5 * t * t - 4.0 * t + 1.0; }

std::vector<double> sample(double (*f)(double))
{
    std::vector<double> v;
    for (double k : kKnots)
        v.push_back(f(k));
    return v;
}

}  // namespace

class TestSpline : public QObject {
    Q_OBJECT

private slots:
    void interpolatesKnots_data();
    void interpolatesKnots();
    void clampedReproducesCubic();
    void naturalEndsAndLines();
    void continuity_data();
    void continuity();
    void derivativeMatchesFiniteDifferences();
    void extrapolatesLinearly();
    void vectorsMatchComponents();
    void twoAndOnePoints();
    void badInput();
    void hermiteSegment();
};

void TestSpline::interpolatesKnots_data()
{
    QTest::addColumn<bool>("clamped");
    QTest::newRow("natural") << false;
    QTest::newRow("clamped") << true;
}

void TestSpline::interpolatesKnots()
{
    QFETCH(bool, clamped);
    std::vector<double> values = {3.0, -1.0, 4.0, 1.0, 5.0, -9.0, 2.0};
    const auto end = clamped ? SplineEnd<double>::clamped(2.0) : SplineEnd<double>::natural();
    const ScalarSpline s(kKnots, values, end, end);
    QCOMPARE(s.size(), int(kKnots.size()));
    for (size_t i = 0; i < kKnots.size(); ++i)
        QVERIFY(std::abs(s.value(kKnots[i]) - values[i]) < 1e-12);
    if (clamped) {
        QVERIFY(std::abs(s.derivative(kKnots.front()) - 2.0) < 1e-12);
        QVERIFY(std::abs(s.derivative(kKnots.back()) - 2.0) < 1e-12);
    }
}

// With the true end slopes, a cubic satisfies every spline equation, so the
// clamped spline is that cubic everywhere, even on uneven knots.
void TestSpline::clampedReproducesCubic()
{
    const ScalarSpline s(kKnots, sample(cubic), SplineEnd<double>::clamped(cubicSlope(kKnots.front())),
                         SplineEnd<double>::clamped(cubicSlope(kKnots.back())));
    for (double t = kKnots.front(); t <= kKnots.back(); t += 0.013) {
        QVERIFY2(std::abs(s.value(t) - cubic(t)) < 1e-10, qPrintable(QString::number(t)));
        QVERIFY(std::abs(s.derivative(t) - cubicSlope(t)) < 1e-9);
        QVERIFY(std::abs(s.secondDerivative(t) - (3.0 * t - 4.0)) < 1e-8);
    }
}

void TestSpline::naturalEndsAndLines()
{
    const ScalarSpline s(kKnots, sample(cubic));
    QVERIFY(std::abs(s.secondDerivative(kKnots.front())) < 1e-12);
    QVERIFY(std::abs(s.secondDerivative(kKnots.back())) < 1e-12);
    // A straight line is its own natural spline.
    std::vector<double> line;
    for (double k : kKnots)
        line.push_back(2.0 * k - 1.0);
    const ScalarSpline l(kKnots, line);
    for (double t = -1.0; t <= 7.5; t += 0.1) {
        QVERIFY(std::abs(l.value(t) - (2.0 * t - 1.0)) < 1e-12);
        QVERIFY(std::abs(l.derivative(t) - 2.0) < 1e-12);
    }
}

void TestSpline::continuity_data()
{
    interpolatesKnots_data();
}

// C2 at the inner knots: value, slope and curvature agree from both sides.
void TestSpline::continuity()
{
    QFETCH(bool, clamped);
    const std::vector<double> values = {0.0, 2.0, -1.0, 3.0, 3.5, 0.0, 1.0};
    const auto end = clamped ? SplineEnd<double>::clamped(-1.0) : SplineEnd<double>::natural();
    const ScalarSpline s(kKnots, values, end, end);
    const double e = 1e-7;
    for (size_t i = 1; i + 1 < kKnots.size(); ++i) {
        const double k = kKnots[i];
        QVERIFY(std::abs(s.value(k - e) - s.value(k + e)) < 1e-5);
        QVERIFY(std::abs(s.derivative(k - e) - s.derivative(k + e)) < 1e-5);
        QVERIFY2(std::abs(s.secondDerivative(k - e) - s.secondDerivative(k + e)) < 1e-4,
                 qPrintable(QString("knot %1: %2 vs %3").arg(k).arg(s.secondDerivative(k - e)).arg(s.secondDerivative(k + e))));
    }
}

void TestSpline::derivativeMatchesFiniteDifferences()
{
    const ScalarSpline s(kKnots, {3.0, -1.0, 4.0, 1.0, 5.0, -9.0, 2.0});
    const double h = 1e-6;
    for (double t = -0.9; t < 7.4; t += 0.07) {
        const double numeric = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
        QVERIFY2(std::abs(numeric - s.derivative(t)) < 1e-4 * std::max(1.0, std::abs(numeric)),
                 qPrintable(QString::number(t)));
        const double numeric2 = (s.derivative(t + h) - s.derivative(t - h)) / (2.0 * h);
        QVERIFY(std::abs(numeric2 - s.secondDerivative(t)) < 1e-3 * std::max(1.0, std::abs(numeric2)));
    }
}

void TestSpline::extrapolatesLinearly()
{
    const ScalarSpline s(kKnots, {3.0, -1.0, 4.0, 1.0, 5.0, -9.0, 2.0});
    const double slope0 = s.derivative(kKnots.front()), slope1 = s.derivative(kKnots.back());
    QVERIFY(std::abs(s.value(-3.0) - (3.0 - 2.0 * slope0)) < 1e-12);
    QVERIFY(std::abs(s.value(10.0) - (2.0 + 2.5 * slope1)) < 1e-12);
    QCOMPARE(s.secondDerivative(10.0), 0.0);
    QCOMPARE(s.value(INFINITY), 2.0);
    QCOMPARE(s.value(-INFINITY), 3.0);
    QCOMPARE(s.value(NAN), 3.0);
}

void TestSpline::vectorsMatchComponents()
{
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::VectorXd> dynamicPoints;
    std::vector<std::vector<double>> components(3);
    for (size_t i = 0; i < kKnots.size(); ++i) {
        const Eigen::Vector3d p(std::sin(kKnots[i]), kKnots[i] * kKnots[i], 1.0 / (2.0 + kKnots[i]));
        points.push_back(p);
        dynamicPoints.push_back(p);
        for (int c = 0; c < 3; ++c)
            components[c].push_back(p[c]);
    }
    const Eigen::Vector3d startSlope(1, 0, -1), endSlope(0, 2, 0);
    const Vector3Spline fixed(kKnots, points, SplineEnd<Eigen::Vector3d>::clamped(startSlope),
                              SplineEnd<Eigen::Vector3d>::clamped(endSlope));
    const VectorSpline dynamic(kKnots, dynamicPoints, SplineEnd<Eigen::VectorXd>::clamped(startSlope),
                               SplineEnd<Eigen::VectorXd>::clamped(endSlope));
    std::vector<ScalarSpline> scalars;
    for (int c = 0; c < 3; ++c)
        scalars.emplace_back(kKnots, components[c], SplineEnd<double>::clamped(startSlope[c]),
                             SplineEnd<double>::clamped(endSlope[c]));
    for (double t = -2.0; t < 9.0; t += 0.11) {
        for (int c = 0; c < 3; ++c) {
            QVERIFY(std::abs(fixed.value(t)[c] - scalars[c].value(t)) < 1e-12);
            QVERIFY(std::abs(fixed.derivative(t)[c] - scalars[c].derivative(t)) < 1e-12);
            QVERIFY(std::abs(dynamic.value(t)[c] - scalars[c].value(t)) < 1e-12);
        }
    }
    QCOMPARE(dynamic.value(1.0).size(), Eigen::Index(3));
}

void TestSpline::twoAndOnePoints()
{
    const ScalarSpline two({0.0, 2.0}, {1.0, 5.0});
    QCOMPARE(two.value(1.0), 3.0);  // natural with two points: the line
    QCOMPARE(two.derivative(0.5), 2.0);
    const ScalarSpline clamped({0.0, 1.0}, {0.0, 1.0}, SplineEnd<double>::clamped(0.0), SplineEnd<double>::clamped(0.0));
    QVERIFY(std::abs(clamped.value(0.5) - 0.5) < 1e-12);     // smoothstep's middle
    QVERIFY(std::abs(clamped.value(0.25) - 0.15625) < 1e-12);  // 3u^2 - 2u^3
    const ScalarSpline one({4.0}, {7.0});
    QCOMPARE(one.value(-10.0), 7.0);
    QCOMPARE(one.derivative(4.0), 0.0);
}

void TestSpline::badInput()
{
    const ScalarSpline empty;
    QVERIFY(empty.empty());
    QCOMPARE(empty.value(1.0), 0.0);
    QCOMPARE(empty.derivative(1.0), 0.0);
    // Knots that do not increase, and non-finite knots or values, are dropped.
    const ScalarSpline s({0.0, 1.0, 1.0, 0.5, NAN, 2.0, 3.0, 4.0}, {0.0, 1.0, 50.0, 60.0, 70.0, 2.0, INFINITY, 4.0});
    QCOMPARE(s.knots(), (std::vector<double>{0.0, 1.0, 2.0, 4.0}));
    for (double t = -1.0; t < 5.0; t += 0.25)
        QVERIFY(std::isfinite(s.value(t)) && std::isfinite(s.derivative(t)));
    QVERIFY(std::abs(s.value(3.0) - 3.0) < 1e-12);
    // Fewer values than knots: the extra knots go.
    QCOMPARE(ScalarSpline({0.0, 1.0, 2.0}, {5.0}).size(), 1);
    // Vectors of another size are dropped; so is a clamped slope of the wrong size.
    std::vector<Eigen::VectorXd> mixed = {Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(2)};
    const VectorSpline v({0.0, 1.0, 2.0}, mixed, SplineEnd<Eigen::VectorXd>::clamped(Eigen::VectorXd::Ones(5)));
    QCOMPARE(v.size(), 2);
    QVERIFY(v.value(0.5).isApprox(Eigen::VectorXd::Constant(2, 0.25)));
    QCOMPARE(VectorSpline().value(0.0).size(), Eigen::Index(0));
    // A non-finite clamped slope counts as natural.
    const ScalarSpline natural({0.0, 1.0, 3.0}, {0.0, 1.0, 0.0});
    const ScalarSpline nanSlope({0.0, 1.0, 3.0}, {0.0, 1.0, 0.0}, SplineEnd<double>::clamped(NAN));
    QCOMPARE(nanSlope.value(0.5), natural.value(0.5));
}

void TestSpline::hermiteSegment()
{
    QCOMPARE(hermite(1.0, 5.0, 3.0, -2.0, 0.0), 1.0);
    QCOMPARE(hermite(1.0, 5.0, 3.0, -2.0, 1.0), 3.0);
    const double h = 1e-6;
    QVERIFY(std::abs((hermite(1.0, 5.0, 3.0, -2.0, h) - 1.0) / h - 5.0) < 1e-4);
    QVERIFY(std::abs((3.0 - hermite(1.0, 5.0, 3.0, -2.0, 1.0 - h)) / h + 2.0) < 1e-4);
    const Eigen::Vector3d a(0, 0, 0), b(1, 2, 3);
    QVERIFY(hermite<Eigen::Vector3d>(a, b - a, b, b - a, 0.5).isApprox(0.5 * b));
}

QTEST_APPLESS_MAIN(TestSpline)
#include "test_spline.moc"
