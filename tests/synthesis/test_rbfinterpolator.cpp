#include "testdata.h"

#include <runtime/parallel.h>
#include <synthesis/poseencoding.h>
#include <synthesis/rbfinterpolator.h>

#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>

using namespace kinema;

namespace {

// splitmix64: the same numbers on every standard library.
class Random {
public:
    explicit Random(uint64_t seed) : m_state(seed) {}
    double uniform(double lo = -1.0, double hi = 1.0)
    {
        uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
    }
    Eigen::MatrixXd matrix(int rows, int cols, double scale = 1.0)
    {
        Eigen::MatrixXd m(rows, cols);
        for (int j = 0; j < cols; ++j)
            for (int i = 0; i < rows; ++i)
                m(i, j) = scale * uniform();
        return m;
    }

private:
    uint64_t m_state;
};

// Largest error over the targets, relative to the values' magnitude.
double targetError(const RbfInterpolator& rbf)
{
    double worst = 0.0;
    const double scale = std::max(1.0, rbf.values().cwiseAbs().maxCoeff());
    for (int i = 0; i < rbf.targetCount(); ++i) {
        const Eigen::VectorXd f = rbf.evaluate(rbf.positions().col(i));
        worst = std::max(worst, (f - rbf.values().row(i).transpose()).cwiseAbs().maxCoeff() / scale);
    }
    return worst;
}

double difference(const RbfInterpolator& a, const RbfInterpolator& b, const Eigen::MatrixXd& cursors)
{
    double worst = 0.0;
    for (int i = 0; i < cursors.cols(); ++i)
        worst = std::max(worst, (a.evaluate(cursors.col(i)) - b.evaluate(cursors.col(i))).cwiseAbs().maxCoeff());
    return worst;
}

RbfInterpolator freshSolve(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& values)
{
    RbfInterpolator fresh;
    if (!fresh.solve(positions, values).empty())
        qFatal("a fresh solve of the test layout failed");
    return fresh;
}

// Positions along a growing spiral: distinct, in 2D or 3D.
Eigen::MatrixXd spiral(int dims, int n)
{
    Eigen::MatrixXd p(dims, n);
    for (int i = 0; i < n; ++i) {
        const double t = 0.37 * i;
        p(0, i) = (1.0 + 0.05 * i) * std::cos(t);
        p(1, i) = (1.0 + 0.05 * i) * std::sin(t);
        if (dims == 3)
            p(2, i) = std::sin(1.7 * t) + 0.01 * i;
    }
    return p;
}

}  // namespace

class TestRbfInterpolator : public QObject {
    Q_OBJECT

private slots:
    void exactAtTargets_data();
    void exactAtTargets();
    void exactOnRealPoses_data();
    void exactOnRealPoses();
    void continuous_data();
    void continuous();
    void degenerateLayouts_data();
    void degenerateLayouts();
    void coincidentEqualValuesMerge();
    void refusals_data();
    void refusals();
    void addTargetsEqualsFreshSolve_data();
    void addTargetsEqualsFreshSolve();
    void addTargetsRefusalKeepsSolution();
    void addTargetsMergesCoincident();
    void setValuesEqualsFreshSolve();
    void cardinalWeightsReproduceChangedValues();
    void progressAndCancel();
    void copiesAreIndependent();
    void singlePrecisionBatchAgrees();
    void moveTargetsEqualsFreshSolve_data();
    void moveTargetsEqualsFreshSolve();
    void moveBackIsBitForBit();
    void updateTargetValues();
    void illConditionedMoveSolvesAfresh();
    void structuralMovesSolveAfresh();
    void moveRefusalsKeepSolution();
};

void TestRbfInterpolator::exactAtTargets_data()
{
    QTest::addColumn<int>("dims");
    QTest::addColumn<int>("targets");
    QTest::addColumn<int>("valueSize");
    for (int dims : {2, 3})
        for (int n : {3, 4, 10, 57, 400}) {
            const std::string name = std::to_string(dims) + "d, " + std::to_string(n) + " targets";
            QTest::newRow(name.c_str()) << dims << n << 7;
        }
    // Past one chunk of columns and several pieces of the factorisation: the
    // paths that run on more than one core.
    QTest::newRow("3d, 700 targets, 300 values") << 3 << 700 << 300;
}

void TestRbfInterpolator::exactAtTargets()
{
    QFETCH(int, dims);
    QFETCH(int, targets);
    QFETCH(int, valueSize);
    Random random(42 + targets);
    // Offset and scaled far from the unit box: the normalisation must cope.
    const Eigen::MatrixXd positions = (random.matrix(dims, targets, 300.0).array() + 1000.0).matrix();
    const Eigen::MatrixXd values = random.matrix(targets, valueSize, 5.0);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    QVERIFY(rbf.isSolved());
    QCOMPARE(rbf.dimensions(), dims);
    QCOMPARE(rbf.targetCount(), targets);
    QCOMPARE(rbf.valueSize(), valueSize);
    QVERIFY2(targetError(rbf) < 1e-9, std::to_string(targetError(rbf)).c_str());
}

void TestRbfInterpolator::exactOnRealPoses_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("dims");
    QTest::newRow("walk 2d") << "walk_cmu_05_01.bvh" << 2;
    QTest::newRow("dance 3d") << "dance_cmu_05_02.bvh" << 3;
    QTest::newRow("runleap 3d") << "runleap_cmu_49_04_makehuman.bvh" << 3;
}

void TestRbfInterpolator::exactOnRealPoses()
{
    QFETCH(QString, clip);
    QFETCH(int, dims);
    const Motion motion = test::loadClip(clip);
    const int n = std::min(300, motion.frameCount());
    const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
    Eigen::MatrixXd values(n, encoding.size());
    for (int i = 0; i < n; ++i)
        values.row(i) = encoding.encode(motion.pose(i * motion.frameCount() / n)).transpose();
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(spiral(dims, n), values), std::string());
    QVERIFY2(targetError(rbf) < 1e-9, std::to_string(targetError(rbf)).c_str());
}

void TestRbfInterpolator::continuous_data()
{
    QTest::addColumn<int>("dims");
    QTest::newRow("2d") << 2;
    QTest::newRow("3d") << 3;
}

void TestRbfInterpolator::continuous()
{
    QFETCH(int, dims);
    Random random(7);
    const Eigen::MatrixXd positions = random.matrix(dims, 40);
    const Eigen::MatrixXd values = random.matrix(40, 5);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    // |r| is Lipschitz, so f is: the change over a step shrinks with the
    // step, near targets (where the kernel has its kink) and between them.
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd c =
            trial < 10 ? Eigen::VectorXd(positions.col(trial)) : Eigen::VectorXd(random.matrix(dims, 1));
        const Eigen::VectorXd direction = random.matrix(dims, 1).normalized();
        double previousRatio = 0.0;
        for (double h : {1e-2, 1e-4, 1e-6}) {
            const double change = (rbf.evaluate(c + h * direction) - rbf.evaluate(c)).norm();
            const double ratio = change / h;
            QVERIFY2(std::isfinite(ratio), "non-finite change");
            if (previousRatio > 0.0)
                QVERIFY2(ratio < 10.0 * previousRatio + 1e-3, "change does not shrink with the step");
            previousRatio = ratio;
        }
    }
}

void TestRbfInterpolator::degenerateLayouts_data()
{
    QTest::addColumn<Eigen::MatrixXd>("positions");
    auto matrix = [](int dims, std::initializer_list<double> v) {
        const int n = static_cast<int>(v.size()) / dims;
        return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(v.begin(), dims, n));
    };
    QTest::newRow("one target 2d") << matrix(2, {0.5, 0.25});
    QTest::newRow("one target 3d") << matrix(3, {0.5, 0.25, 1.0});
    QTest::newRow("two targets 2d") << matrix(2, {0, 0, 1, 2});
    QTest::newRow("two targets 3d") << matrix(3, {0, 0, 0, 1, 2, 3});
    QTest::newRow("collinear 2d") << matrix(2, {0, 0, 1, 1, 2, 2, 5, 5, -3, -3});
    QTest::newRow("collinear 3d") << matrix(3, {0, 0, 1, 1, 2, 3, 2, 4, 5, -1, -2, -3});
    QTest::newRow("three in 3d") << matrix(3, {0, 0, 0, 1, 0, 0, 0, 1, 1});
    QTest::newRow("coplanar 3d") << matrix(3, {0, 0, 2, 1, 0, 2, 0, 1, 2, 3, 4, 2, -1, 2, 2, 0.5, -2, 2});
}

void TestRbfInterpolator::degenerateLayouts()
{
    QFETCH(Eigen::MatrixXd, positions);
    const int n = static_cast<int>(positions.cols());
    Random random(3);
    const Eigen::MatrixXd values = random.matrix(n, 4);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    QVERIFY2(targetError(rbf) < 1e-12, std::to_string(targetError(rbf)).c_str());
    // Finite everywhere, also off the targets' span.
    for (int i = 0; i < 50; ++i) {
        const Eigen::VectorXd f = rbf.evaluate(random.matrix(static_cast<int>(positions.rows()), 1, 10.0));
        QVERIFY(f.allFinite());
    }
    if (n == 1) {
        const Eigen::VectorXd f = rbf.evaluate(Eigen::VectorXd::Constant(positions.rows(), 7.0));
        QVERIFY((f - values.row(0).transpose()).norm() < 1e-12);
    }
    if (n == 2) {
        // The unique interpolant along a line is the straight blend.
        const Eigen::VectorXd mid = rbf.evaluate(0.5 * (positions.col(0) + positions.col(1)));
        QVERIFY((mid - 0.5 * (values.row(0) + values.row(1)).transpose()).norm() < 1e-12);
    }
}

void TestRbfInterpolator::coincidentEqualValuesMerge()
{
    Random random(11);
    Eigen::MatrixXd positions = random.matrix(2, 20);
    Eigen::MatrixXd values = random.matrix(20, 3);
    positions.col(13) = positions.col(4);
    values.row(13) = values.row(4);
    positions.col(17) = positions.col(4);
    values.row(17) = values.row(4);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    QCOMPARE(rbf.targetCount(), 20);
    QVERIFY(targetError(rbf) < 1e-12);

    // All at one place: a constant.
    RbfInterpolator same;
    QCOMPARE(same.solve(Eigen::MatrixXd::Ones(3, 4), Eigen::MatrixXd::Constant(4, 2, 0.5)), std::string());
    QVERIFY((same.evaluate(Eigen::Vector3d(4, 5, 6)) - Eigen::Vector2d(0.5, 0.5)).norm() < 1e-12);
}

void TestRbfInterpolator::refusals_data()
{
    QTest::addColumn<Eigen::MatrixXd>("positions");
    QTest::addColumn<Eigen::MatrixXd>("values");
    QTest::addColumn<QString>("message");
    Random random(5);
    const Eigen::MatrixXd p = random.matrix(2, 8);
    const Eigen::MatrixXd v = random.matrix(8, 3);
    Eigen::MatrixXd coincident = p;
    coincident.col(6) = coincident.col(2);
    Eigen::MatrixXd nanPosition = p;
    nanPosition(1, 3) = std::numeric_limits<double>::quiet_NaN();
    Eigen::MatrixXd infValue = v;
    infValue(5, 2) = std::numeric_limits<double>::infinity();
    QTest::newRow("coincident, different values")
        << coincident << v << "targets 2 and 6 coincide at (" + QString::number(p(0, 2)).left(4);
    QTest::newRow("nan position") << nanPosition << v << "target 3 has a non-finite position";
    QTest::newRow("infinite value") << p << infValue << "target 5 has a non-finite value";
    QTest::newRow("four dimensions") << Eigen::MatrixXd(random.matrix(4, 8)) << v << "2 or 3 rows";
    QTest::newRow("one dimension") << Eigen::MatrixXd(random.matrix(1, 8)) << v << "2 or 3 rows";
    QTest::newRow("size mismatch") << p << Eigen::MatrixXd(v.topRows(7)) << "8 positions but 7 value rows";
    QTest::newRow("no targets") << Eigen::MatrixXd(2, 0) << Eigen::MatrixXd(0, 3) << "no targets";
}

void TestRbfInterpolator::refusals()
{
    QFETCH(Eigen::MatrixXd, positions);
    QFETCH(Eigen::MatrixXd, values);
    QFETCH(QString, message);
    RbfInterpolator rbf;
    const std::string error = rbf.solve(positions, values);
    QVERIFY2(QString::fromStdString(error).contains(message), error.c_str());
    QVERIFY(!rbf.isSolved());
    QCOMPARE(rbf.evaluate(Eigen::Vector2d(0.1, 0.2)).size(), 0);
}

void TestRbfInterpolator::addTargetsEqualsFreshSolve_data()
{
    QTest::addColumn<int>("dims");
    QTest::addColumn<int>("base");
    QTest::addColumn<QList<int>>("additions");
    QTest::newRow("2d, 3 to 60") << 2 << 60 << QList<int>{3};
    QTest::newRow("3d, 3 to 200") << 3 << 200 << QList<int>{3};
    QTest::newRow("3d, repeated") << 3 << 200 << QList<int>{3, 1, 5, 2};
    QTest::newRow("2d, past 10% refactors") << 2 << 40 << QList<int>{2, 6, 9};
    QTest::newRow("2d, to a single target") << 2 << 1 << QList<int>{1, 3};
}

void TestRbfInterpolator::addTargetsEqualsFreshSolve()
{
    QFETCH(int, dims);
    QFETCH(int, base);
    QFETCH(QList<int>, additions);
    Random random(99);
    int total = base;
    for (int k : additions)
        total += k;
    const Eigen::MatrixXd positions = random.matrix(dims, total, 2.0);
    const Eigen::MatrixXd values = random.matrix(total, 6);
    const Eigen::MatrixXd cursors = random.matrix(dims, 50, 2.5);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(base), values.topRows(base)), std::string());
    int n = base;
    for (int k : additions) {
        QCOMPARE(rbf.addTargets(positions.middleCols(n, k), values.middleRows(n, k)), std::string());
        n += k;
        QCOMPARE(rbf.targetCount(), n);
        RbfInterpolator fresh;
        QCOMPARE(fresh.solve(positions.leftCols(n), values.topRows(n)), std::string());
        QVERIFY2(difference(rbf, fresh, cursors) < 1e-9, std::to_string(difference(rbf, fresh, cursors)).c_str());
        QVERIFY(targetError(rbf) < 1e-9);
    }
    QCOMPARE(rbf.positions(), positions);
    QCOMPARE(rbf.values(), values);
}

void TestRbfInterpolator::addTargetsRefusalKeepsSolution()
{
    Random random(8);
    const Eigen::MatrixXd positions = random.matrix(3, 30);
    const Eigen::MatrixXd values = random.matrix(30, 4);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    const Eigen::Vector3d probe(0.1, -0.2, 0.3);
    const Eigen::VectorXd before = rbf.evaluate(probe);

    Eigen::MatrixXd newPositions = random.matrix(3, 2);
    newPositions.col(1) = positions.col(12);
    const std::string error = rbf.addTargets(newPositions, random.matrix(2, 4));
    QVERIFY2(error.find("targets 12 and 31 coincide") != std::string::npos, error.c_str());
    QCOMPARE(rbf.targetCount(), 30);
    QCOMPARE(rbf.evaluate(probe), before);

    Eigen::MatrixXd nan = random.matrix(3, 1);
    nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(rbf.addTargets(nan, random.matrix(1, 4)), std::string("target 30 has a non-finite position"));
    QVERIFY(rbf.addTargets(random.matrix(2, 1), random.matrix(1, 4)).find("dimensions") != std::string::npos);
    QVERIFY(rbf.addTargets(random.matrix(3, 1), random.matrix(1, 5)).find("columns") != std::string::npos);
    QCOMPARE(rbf.evaluate(probe), before);
}

void TestRbfInterpolator::addTargetsMergesCoincident()
{
    Random random(12);
    const Eigen::MatrixXd positions = random.matrix(2, 30);
    const Eigen::MatrixXd values = random.matrix(30, 3);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    Eigen::MatrixXd more = random.matrix(2, 2);
    more.col(0) = positions.col(5);
    Eigen::MatrixXd moreValues = random.matrix(2, 3);
    moreValues.row(0) = values.row(5);
    QCOMPARE(rbf.addTargets(more, moreValues), std::string());
    QCOMPARE(rbf.targetCount(), 32);
    QVERIFY(targetError(rbf) < 1e-9);
}

void TestRbfInterpolator::setValuesEqualsFreshSolve()
{
    Random random(21);
    const Eigen::MatrixXd positions = random.matrix(3, 120);
    const Eigen::MatrixXd cursors = random.matrix(3, 30);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(117), random.matrix(117, 5)), std::string());
    QCOMPARE(rbf.addTargets(positions.rightCols(3), random.matrix(3, 5)), std::string());
    for (int valueSize : {5, 9}) {
        const Eigen::MatrixXd values = random.matrix(120, valueSize);
        QCOMPARE(rbf.setValues(values), std::string());
        QCOMPARE(rbf.values(), values);
        RbfInterpolator fresh;
        QCOMPARE(fresh.solve(positions, values), std::string());
        QVERIFY(difference(rbf, fresh, cursors) < 1e-9);
        QVERIFY(targetError(rbf) < 1e-9);
    }
    QVERIFY(rbf.setValues(random.matrix(119, 5)).find("119 value rows for 120 targets") != std::string::npos);
    RbfInterpolator unsolved;
    QVERIFY(!unsolved.setValues(random.matrix(3, 2)).empty());
}

void TestRbfInterpolator::cardinalWeightsReproduceChangedValues()
{
    Random random(31);
    const Eigen::MatrixXd positions = random.matrix(2, 80);
    const Eigen::MatrixXd values = random.matrix(80, 4);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(78), values.topRows(78)), std::string());
    QCOMPARE(rbf.addTargets(positions.rightCols(2), values.bottomRows(2)), std::string());
    const std::vector<int> targets{3, 41, 79};
    const RbfInterpolator::Cardinal cardinal = rbf.cardinalWeights(targets);
    QCOMPARE(cardinal.targets(), targets);
    Eigen::MatrixXd changed = values;
    for (int t : targets)
        changed.row(t) = random.matrix(1, 4);
    RbfInterpolator fresh;
    QCOMPARE(fresh.solve(positions, changed), std::string());
    for (int i = 0; i < 40; ++i) {
        const Eigen::VectorXd c =
            i < 3 ? Eigen::VectorXd(positions.col(targets[i])) : Eigen::VectorXd(random.matrix(2, 1));
        const Eigen::VectorXd beta = cardinal.weights(c);
        Eigen::VectorXd blended = rbf.evaluate(c);
        for (size_t k = 0; k < targets.size(); ++k)
            blended += beta(k) * (changed.row(targets[k]) - values.row(targets[k])).transpose();
        QVERIFY((blended - fresh.evaluate(c)).cwiseAbs().maxCoeff() < 1e-9);
        if (i < 3)  // cardinal: 1 at its own target, 0 at the others
            QVERIFY((beta - Eigen::Vector3d::Unit(i)).cwiseAbs().maxCoeff() < 1e-9);
    }
    // Over every target the weights reproduce constants: they sum to one.
    std::vector<int> all(80);
    for (int i = 0; i < 80; ++i)
        all[i] = i;
    const Eigen::VectorXd sum = rbf.cardinalWeights(all).weights(Eigen::Vector2d(0.3, -2.0));
    QVERIFY(std::abs(sum.sum() - 1.0) < 1e-9);
    QCOMPARE(RbfInterpolator().cardinalWeights({0, 1}).weights(Eigen::Vector2d(0, 0)), Eigen::VectorXd::Zero(2));
}

void TestRbfInterpolator::progressAndCancel()
{
    Random random(41);
    const Eigen::MatrixXd positions = random.matrix(2, 600);
    const Eigen::MatrixXd values = random.matrix(600, 3);
    std::vector<double> seen;
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values,
                       [&](double f) {
                           seen.push_back(f);
                           return true;
                       }),
             std::string());
    QVERIFY(seen.size() >= 3);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    QCOMPARE(seen.back(), 1.0);
    int calls = 0;
    QCOMPARE(rbf.solve(positions, values, [&](double) { return ++calls < 2; }), std::string("cancelled"));
    QVERIFY(!rbf.isSolved());
}

void TestRbfInterpolator::copiesAreIndependent()
{
    Random random(51);
    const Eigen::MatrixXd positions = random.matrix(3, 50);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(48), random.matrix(48, 2)), std::string());
    RbfInterpolator copy = rbf;
    const Eigen::Vector3d probe(0.2, 0.1, 0.0);
    const Eigen::VectorXd before = rbf.evaluate(probe);
    QCOMPARE(copy.evaluate(probe), before);
    QCOMPARE(copy.addTargets(positions.rightCols(2), random.matrix(2, 2)), std::string());
    QCOMPARE(rbf.targetCount(), 48);
    QCOMPARE(rbf.evaluate(probe), before);
    RbfInterpolator moved = std::move(copy);
    QCOMPARE(moved.targetCount(), 50);
    QVERIFY(targetError(moved) < 1e-9);
}

void TestRbfInterpolator::singlePrecisionBatchAgrees()
{
    Random random(61);
    const Eigen::MatrixXd positions = random.matrix(3, 300, 4.0);
    const Eigen::MatrixXd values = random.matrix(300, 40, 3.0);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    const RbfInterpolator::SinglePrecision single = rbf.singlePrecision();
    QCOMPARE(single.valueSize(), 40);
    // Targets, points between them, and one cursor that is not a place.
    Eigen::MatrixXd cursors(3, 101);
    cursors.leftCols(50) = positions.leftCols(50);
    cursors.middleCols(50, 50) = random.matrix(3, 50, 4.0);
    cursors.col(100) = Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    Eigen::MatrixXf batch;
    single.evaluate(cursors, batch);
    QCOMPARE(batch.rows(), Eigen::Index(40));
    QCOMPARE(batch.cols(), Eigen::Index(101));
    const double scale = values.cwiseAbs().maxCoeff();
    double worst = 0.0;
    for (Eigen::Index c = 0; c < 100; ++c)
        worst = std::max(worst, (batch.col(c).cast<double>() - rbf.evaluate(cursors.col(c))).cwiseAbs().maxCoeff());
    QVERIFY2(worst < 1e-3 * scale, std::to_string(worst).c_str());
    // The cursor that is no place gives zeros, not NaN.
    QVERIFY(batch.col(100).isZero(0.0));
    Eigen::MatrixXf again;
    single.evaluate(cursors, again);
    QCOMPARE(again, batch);
    // A copy made before the interpolator changes keeps the old solution.
    QCOMPARE(rbf.addTargets(Eigen::Vector3d(9.0, 9.0, 9.0), Eigen::MatrixXd::Constant(1, 40, 100.0)), std::string());
    single.evaluate(cursors, again);
    QCOMPARE(again, batch);
    // An unsolved interpolator's copy and a batch of the wrong dimension: zeros.
    RbfInterpolator unsolved;
    unsolved.singlePrecision().evaluate(cursors, again);
    QCOMPARE(again.size(), Eigen::Index(0));
    single.evaluate(cursors.topRows(2), again);
    QVERIFY(again.isZero(0.0));
}

void TestRbfInterpolator::moveTargetsEqualsFreshSolve_data()
{
    QTest::addColumn<int>("dims");
    QTest::addColumn<bool>("poses");
    QTest::newRow("2d, random values") << 2 << false;
    QTest::newRow("3d, random values") << 3 << false;
    QTest::newRow("3d, a clip's poses") << 3 << true;
}

void TestRbfInterpolator::moveTargetsEqualsFreshSolve()
{
    // Many moves, some of them drags of one target, on a space with targets
    // added later too: every state within 1e-9 of a fresh solve of it, on
    // one thread and on all of them alike.
    QFETCH(int, dims);
    QFETCH(bool, poses);
    Random random(71 + dims);
    const int n = 400;
    Eigen::MatrixXd positions = spiral(dims, n + 3);
    Eigen::MatrixXd values = random.matrix(n + 3, 8, 2.0);
    if (poses) {
        const Motion motion = test::loadClip("dance_cmu_05_02.bvh");
        const PoseEncoding encoding(motion.skeleton(), motion.pose(0));
        values.resize(n + 3, encoding.size());
        for (int i = 0; i < n + 3; ++i)
            values.row(i) = encoding.encode(motion.pose(i * motion.frameCount() / (n + 3))).transpose();
    }
    const double extent = positions.cwiseAbs().maxCoeff();
    const Eigen::MatrixXd cursors = random.matrix(dims, 60, extent);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(n), values.topRows(n)), std::string());
    QCOMPARE(rbf.addTargets(positions.rightCols(3), values.bottomRows(3)), std::string());
    double worst = 0.0;
    int bordered = 0;  // steps the kept factorisation took (the rest solved afresh past 10%)
    for (int step = 0; step < 30; ++step) {
        // Every third step drags the previous target on; targets 401 and 402
        // were bordered from the start.
        const int target = step % 3 == 2 ? static_cast<int>(std::abs(random.uniform()) * (n + 2))
                                         : (step % 3 == 1 ? n + 1 : 17 * step % n);
        const Eigen::VectorXd to = positions.col(target) + random.matrix(dims, 1, 0.05 * extent);
        QCOMPARE(rbf.moveTarget(target, to), std::string());
        positions.col(target) = to;
        const RbfInterpolator fresh = freshSolve(positions, values);
        worst = std::max(worst, difference(rbf, fresh, cursors));
        bordered += difference(rbf, fresh, cursors) > 0.0;
        QVERIFY2(difference(rbf, fresh, cursors) < 1e-9, std::to_string(difference(rbf, fresh, cursors)).c_str());
        QVERIFY(targetError(rbf) < 1e-9);
    }
    qInfo("largest difference to a fresh solve over 30 moves: %.1e (%d of them bordered)", worst, bordered);
    QVERIFY(bordered >= 20);
    QCOMPARE(rbf.positions(), positions);
    QCOMPARE(rbf.values(), values);
    // Cardinal functions and the single-precision copy follow the moves.
    const RbfInterpolator::Cardinal cardinal = rbf.cardinalWeights({17, n + 1});
    QVERIFY((cardinal.weights(positions.col(n + 1)) - Eigen::Vector2d(0.0, 1.0)).cwiseAbs().maxCoeff() < 1e-9);
    Eigen::MatrixXf single;
    rbf.singlePrecision().evaluate(cursors.leftCols(1), single);
    QVERIFY((single.col(0).cast<double>() - rbf.evaluate(cursors.col(0))).cwiseAbs().maxCoeff() <
            1e-3 * values.cwiseAbs().maxCoeff());

    // The same moves on one thread give the same bits.
    RbfInterpolator again;
    QCOMPARE(again.solve(spiral(dims, n + 3).leftCols(n), values.topRows(n)), std::string());
    QCOMPARE(again.addTargets(spiral(dims, n + 3).rightCols(3), values.bottomRows(3)), std::string());
    {
        runtime::ThreadLimit one(1);
        const Eigen::MatrixXd start = spiral(dims, n + 3);
        for (int t = 0; t < n + 3; ++t)
            if (positions.col(t) != start.col(t))
                QCOMPARE(again.moveTarget(t, positions.col(t)), std::string());
    }
    RbfInterpolator direct;
    QCOMPARE(direct.solve(spiral(dims, n + 3).leftCols(n), values.topRows(n)), std::string());
    QCOMPARE(direct.addTargets(spiral(dims, n + 3).rightCols(3), values.bottomRows(3)), std::string());
    for (int t = 0; t < n + 3; ++t)
        if (positions.col(t) != spiral(dims, n + 3).col(t))
            QCOMPARE(direct.moveTarget(t, positions.col(t)), std::string());
    QCOMPARE(difference(again, direct, cursors), 0.0);
}

void TestRbfInterpolator::moveBackIsBitForBit()
{
    Random random(81);
    const Eigen::MatrixXd positions = spiral(3, 300);
    const Eigen::MatrixXd values = random.matrix(300, 5);
    const Eigen::MatrixXd cursors = random.matrix(3, 40, 10.0);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions.leftCols(297), values.topRows(297)), std::string());
    QCOMPARE(rbf.addTargets(positions.rightCols(3), values.bottomRows(3)), std::string());
    const RbfInterpolator before = rbf;
    // A drag of one target, then back where it was: the solution it had.
    Eigen::Vector3d at = positions.col(40);
    for (int step = 0; step < 12; ++step) {
        at += Eigen::Vector3d(0.03, -0.02, 0.01);
        QCOMPARE(rbf.moveTarget(40, at), std::string());
    }
    RbfInterpolator direct = before;
    QCOMPARE(direct.moveTarget(40, at), std::string());
    QCOMPARE(difference(rbf, direct, cursors), 0.0);  // a drag ends as one move there
    QVERIFY(difference(rbf, before, cursors) > 1e-6);
    QCOMPARE(rbf.moveTarget(40, positions.col(40)), std::string());
    QCOMPARE(difference(rbf, before, cursors), 0.0);
    QCOMPARE(rbf.evaluate(positions.col(40)), before.evaluate(positions.col(40)));

    // Undone in the reverse order, each step gives back the one before it.
    QCOMPARE(rbf.moveTarget(12, Eigen::Vector3d(positions.col(12) + Eigen::Vector3d(0.2, 0.1, 0.0))), std::string());
    const RbfInterpolator afterFirst = rbf;
    QCOMPARE(rbf.moveTarget(298, Eigen::Vector3d(positions.col(298) + Eigen::Vector3d(0.0, 0.3, 0.1))), std::string());
    QCOMPARE(rbf.moveTarget(150, Eigen::Vector3d(positions.col(150) - Eigen::Vector3d(0.1, 0.1, 0.1))), std::string());
    QCOMPARE(rbf.moveTarget(150, positions.col(150)), std::string());
    QCOMPARE(rbf.moveTarget(298, positions.col(298)), std::string());
    QCOMPARE(difference(rbf, afterFirst, cursors), 0.0);
    QCOMPARE(rbf.moveTarget(12, positions.col(12)), std::string());
    QCOMPARE(difference(rbf, before, cursors), 0.0);
}

void TestRbfInterpolator::updateTargetValues()
{
    Random random(91);
    Eigen::MatrixXd positions = spiral(2, 250);
    Eigen::MatrixXd values = random.matrix(250, 4);
    const Eigen::MatrixXd cursors = random.matrix(2, 40, 12.0);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    const RbfInterpolator before = rbf;
    // New values, one of them moved as well, in one update.
    const std::vector<int> targets{5, 80, 249};
    Eigen::MatrixXd to(2, 3), newValues = random.matrix(3, 4);
    for (int k = 0; k < 3; ++k)
        to.col(k) = positions.col(targets[k]);
    to.col(1) += Eigen::Vector2d(0.1, -0.1);
    QCOMPARE(rbf.updateTargets(targets, to, newValues), std::string());
    for (int k = 0; k < 3; ++k) {
        positions.col(targets[k]) = to.col(k);
        values.row(targets[k]) = newValues.row(k);
    }
    QCOMPARE(rbf.values(), values);
    QVERIFY(difference(rbf, freshSolve(positions, values), cursors) < 1e-9);
    QVERIFY(targetError(rbf) < 1e-9);
    // setValues takes the border's values into the factorisation's own.
    values.row(7) = random.matrix(1, 4);
    QCOMPARE(rbf.setValues(values), std::string());
    QVERIFY(difference(rbf, freshSolve(positions, values), cursors) < 1e-9);
    // Old places and values back: the first solution, bit for bit.
    values.row(7) = before.values().row(7);
    QCOMPARE(rbf.setValues(values), std::string());
    Eigen::MatrixXd back(2, 3);
    for (int k = 0; k < 3; ++k)
        back.col(k) = before.positions().col(targets[k]);
    QCOMPARE(rbf.updateTargets(targets, back, before.values()(targets, Eigen::all)), std::string());
    QCOMPARE(difference(rbf, before, cursors), 0.0);
}

void TestRbfInterpolator::illConditionedMoveSolvesAfresh()
{
    // A target dragged next to another (1e-7 of the layout, outside the
    // coincidence tolerance): the bordered update loses the accuracy a
    // fresh solve has, so the fresh solve is the result (the same bits),
    // and the kept factorisation takes the next moves.
    Random random(101);
    Eigen::MatrixXd positions = random.matrix(3, 300);
    const Eigen::MatrixXd values = random.matrix(300, 6);
    const Eigen::MatrixXd cursors = random.matrix(3, 40);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, values), std::string());
    const RbfInterpolator before = rbf;
    for (double gap : {1e-6, 1e-7}) {
        const Eigen::Vector3d near = positions.col(7) + Eigen::Vector3d(gap, 0.0, 0.0);
        QCOMPARE(rbf.moveTarget(3, near), std::string());
        Eigen::MatrixXd moved = positions;
        moved.col(3) = near;
        QCOMPARE(difference(rbf, freshSolve(moved, values), cursors), 0.0);
    }
    const Eigen::Vector3d away = positions.col(3) + Eigen::Vector3d(0.05, 0.0, 0.0);
    QCOMPARE(rbf.moveTarget(3, away), std::string());
    positions.col(3) = away;
    const RbfInterpolator fresh = freshSolve(positions, values);
    QVERIFY(difference(rbf, fresh, cursors) > 0.0);  // bordered again
    QVERIFY(difference(rbf, fresh, cursors) < 1e-9);
    QCOMPARE(rbf.moveTarget(3, before.positions().col(3)), std::string());
    QCOMPARE(difference(rbf, before, cursors), 0.0);
}

void TestRbfInterpolator::structuralMovesSolveAfresh()
{
    Random random(111);
    const Eigen::MatrixXd cursors = random.matrix(2, 30, 3.0);
    // Collinear targets: moving one off their line gives the polynomial a
    // direction; back on it, the solution is the first fresh solve's.
    Eigen::MatrixXd line(2, 40);
    for (int i = 0; i < 40; ++i)
        line.col(i) << 0.1 * i, 0.05 * i;
    const Eigen::MatrixXd lineValues = random.matrix(40, 3);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(line, lineValues), std::string());
    const RbfInterpolator onLine = rbf;
    Eigen::MatrixXd off = line;
    off.col(11) += Eigen::Vector2d(0.0, 0.5);
    QCOMPARE(rbf.moveTarget(11, off.col(11)), std::string());
    QCOMPARE(difference(rbf, freshSolve(off, lineValues), cursors), 0.0);
    QCOMPARE(rbf.moveTarget(20, Eigen::Vector2d(off.col(20) + Eigen::Vector2d(0.1, 0.3))), std::string());
    off.col(20) += Eigen::Vector2d(0.1, 0.3);
    QVERIFY(difference(rbf, freshSolve(off, lineValues), cursors) < 1e-9);
    QCOMPARE(rbf.moveTarget(20, line.col(20)), std::string());
    QCOMPARE(rbf.moveTarget(11, line.col(11)), std::string());
    QVERIFY(difference(rbf, onLine, cursors) < 1e-9);

    // Onto another target with its value: merged, as a solve merges; with
    // another value: refused, naming both, the solution kept.
    const Eigen::MatrixXd positions = random.matrix(2, 60);
    Eigen::MatrixXd values = random.matrix(60, 3);
    values.row(9) = values.row(4);
    QCOMPARE(rbf.solve(positions, values), std::string());
    const RbfInterpolator before = rbf;
    const std::string refused = rbf.moveTarget(5, positions.col(4));
    QVERIFY2(refused.find("targets 4 and 5 coincide") != std::string::npos, refused.c_str());
    QCOMPARE(difference(rbf, before, cursors), 0.0);
    QCOMPARE(rbf.moveTarget(9, positions.col(4)), std::string());
    Eigen::MatrixXd merged = positions;
    merged.col(9) = positions.col(4);
    QCOMPARE(difference(rbf, freshSolve(merged, values), cursors), 0.0);
    QVERIFY(targetError(rbf) < 1e-9);
    // ... and apart again.
    QCOMPARE(rbf.moveTarget(9, positions.col(9)), std::string());
    QVERIFY(difference(rbf, before, cursors) < 1e-9);
}

void TestRbfInterpolator::moveRefusalsKeepSolution()
{
    Random random(121);
    const Eigen::MatrixXd positions = random.matrix(3, 30);
    RbfInterpolator rbf;
    QCOMPARE(rbf.solve(positions, random.matrix(30, 2)), std::string());
    const RbfInterpolator before = rbf;
    const Eigen::MatrixXd cursors = random.matrix(3, 10);
    QVERIFY(rbf.moveTarget(30, Eigen::Vector3d::Zero()).find("no target 30") != std::string::npos);
    QVERIFY(rbf.moveTarget(-1, Eigen::Vector3d::Zero()).find("no target -1") != std::string::npos);
    QCOMPARE(rbf.moveTarget(4, Eigen::Vector3d(0.0, std::nan(""), 0.0)),
             std::string("target 4 has a non-finite position"));
    QVERIFY(rbf.moveTarget(4, Eigen::Vector2d::Zero()).find("dimensions") != std::string::npos);
    Eigen::MatrixXd two = random.matrix(3, 2);
    QVERIFY(rbf.updateTargets({3, 3}, two, random.matrix(2, 2)).find("listed twice") != std::string::npos);
    QVERIFY(rbf.updateTargets({3, 6}, two, random.matrix(2, 3)).find("columns") != std::string::npos);
    QVERIFY(rbf.updateTargets({3}, two, random.matrix(2, 2)).find("1 targets but 2 positions") != std::string::npos);
    Eigen::MatrixXd infinite = random.matrix(2, 2);
    infinite(1, 0) = std::numeric_limits<double>::infinity();
    QCOMPARE(rbf.updateTargets({3, 6}, two, infinite), std::string("target 6 has a non-finite value"));
    QCOMPARE(difference(rbf, before, cursors), 0.0);
    QCOMPARE(rbf.positions(), before.positions());
    QCOMPARE(RbfInterpolator().moveTarget(0, Eigen::Vector3d::Zero()), std::string("the interpolator is not solved"));
}

QTEST_GUILESS_MAIN(TestRbfInterpolator)
#include "test_rbfinterpolator.moc"
