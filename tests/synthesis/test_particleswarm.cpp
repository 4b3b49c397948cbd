#include "testdata.h"

#include <synthesis/particleswarm.h>
#include <synthesis/projection.h>

#include <QTest>

#include <cmath>
#include <limits>

using namespace kinema;

namespace {

// The suggestion problem on real poses: targets are every 10th frame of a
// clip at their PCA positions; the pose at c is the inverse-distance blend
// of the targets' eq. 1 features (positions relative to the root); the
// error is the blend's distance to a frame that is not a target.
struct PoseProblem {
    Eigen::MatrixXd positions;  // 2 x targets
    Eigen::MatrixXd features;   // features x targets
    Eigen::VectorXd wanted;

    double operator()(const Eigen::VectorXd& c) const
    {
        const Eigen::VectorXd d2 = (positions.colwise() - c).colwise().squaredNorm().transpose();
        Eigen::Index nearest;
        if (d2.minCoeff(&nearest) == 0.0)
            return (features.col(nearest) - wanted).norm();
        const Eigen::VectorXd w = d2.cwiseInverse();
        return (features * w / w.sum() - wanted).norm();
    }
};

PoseProblem poseProblem(const char* clip, int wantedFrame)
{
    // The first 600 frames keep the Debug run short: 60 targets, 60 particles.
    const Motion full = test::loadClip(clip);
    const Motion motion = full.slice(0, std::min(full.frameCount(), 600));
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional);
    const Eigen::MatrixXd layout = pcaProject(f, 2);
    PoseProblem p;
    const int n = (motion.frameCount() + 9) / 10;
    p.positions.resize(2, n);
    p.features.resize(f.rows(), n);
    for (int i = 0; i < n; ++i) {
        p.positions.col(i) = layout.col(10 * i);
        p.features.col(i) = f.col(10 * i);
    }
    p.wanted = f.col(wantedFrame);
    return p;
}

double bestStart(const Eigen::MatrixXd& starts, const std::function<double(const Eigen::VectorXd&)>& e)
{
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < starts.cols(); ++i)
        best = std::min(best, e(starts.col(i)));
    return best;
}

}  // namespace

class TestParticleSwarm : public QObject {
    Q_OBJECT

private slots:
    void neverWorseThanTheBestStart_data();
    void neverWorseThanTheBestStart();
    void improvesOnASmoothBowl();
    void seededAndReproducible();
    void batchAndSingleAgree();
    void countsEvaluations();
    void nonFiniteErrorsAreNeverChosen();
    void degenerateStarts();
};

void TestParticleSwarm::neverWorseThanTheBestStart_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("frame");
    QTest::addColumn<int>("seed");
    QTest::newRow("walk, frame 45") << QString("walk_cmu_05_01.bvh") << 45 << 1;
    QTest::newRow("walk, frame 45, seed 9") << QString("walk_cmu_05_01.bvh") << 45 << 9;
    QTest::newRow("jump, frame 333") << QString("jump_cmu_01_01.bvh") << 333 << 1;
    QTest::newRow("basketball, frame 598") << QString("long_basketball_cmu_06_13.bvh") << 598 << 2;
    QTest::newRow("punch, frame 101") << QString("punch_cmu_02_05_iclone.bvh") << 101 << 3;
    QTest::newRow("runleap, frame 77") << QString("runleap_cmu_49_04_makehuman.bvh") << 77 << 5;
}

void TestParticleSwarm::neverWorseThanTheBestStart()
{
    QFETCH(QString, clip);
    QFETCH(int, frame);
    QFETCH(int, seed);
    const PoseProblem problem = poseProblem(clip.toUtf8().constData(), frame);
    ParticleSwarmOptions options;
    options.seed = static_cast<uint64_t>(seed);
    const ParticleSwarmResult r = particleSwarm(problem.positions, problem, options);
    const double start = bestStart(problem.positions, problem);
    QVERIFY(r.best.allFinite());
    QCOMPARE(r.best.size(), Eigen::Index(2));
    QCOMPARE(r.error, problem(r.best));  // the error reported is the error there
    QVERIFY2(r.error <= start, qPrintable(QString("%1 > %2").arg(r.error).arg(start)));
}

void TestParticleSwarm::improvesOnASmoothBowl()
{
    // Minimum at (0.3, -0.2, 0.1), starts on a grid that misses it.
    Eigen::MatrixXd starts(3, 27);
    for (int i = 0; i < 27; ++i)
        starts.col(i) = Eigen::Vector3d(i % 3, (i / 3) % 3, i / 9) - Eigen::Vector3d::Ones();
    const Eigen::Vector3d minimum(0.3, -0.2, 0.1);
    auto bowl = [&](const Eigen::VectorXd& c) { return (c - minimum).squaredNorm(); };
    const ParticleSwarmResult r = particleSwarm(starts, bowl);
    QVERIFY(r.error < 0.01 * bestStart(starts, bowl));
    QVERIFY((r.best - minimum).norm() < 0.05);
}

void TestParticleSwarm::seededAndReproducible()
{
    const PoseProblem problem = poseProblem("dance_cmu_05_02.bvh", 512 % 600);
    ParticleSwarmOptions options;
    options.seed = 11;
    const ParticleSwarmResult a = particleSwarm(problem.positions, problem, options);
    const ParticleSwarmResult b = particleSwarm(problem.positions, problem, options);
    QVERIFY(a.best == b.best);
    QCOMPARE(a.error, b.error);
    QCOMPARE(a.evaluations, b.evaluations);
    // Another seed takes other steps (seen where every step finds better).
    const Eigen::MatrixXd starts = Eigen::MatrixXd::Identity(2, 5);
    auto bowl = [](const Eigen::VectorXd& c) { return (c - Eigen::Vector2d(0.3, 0.4)).squaredNorm(); };
    const ParticleSwarmResult x = particleSwarm(starts, bowl, options);
    options.seed = 12;
    const ParticleSwarmResult y = particleSwarm(starts, bowl, options);
    QVERIFY(x.best != y.best);
}

void TestParticleSwarm::batchAndSingleAgree()
{
    const PoseProblem problem = poseProblem("walk_cmu_131_01_3dsmax.bvh", 203);
    int calls = 0;
    const ParticleSwarmResult batch =
        particleSwarmBatch(problem.positions, [&](const Eigen::MatrixXd& points, Eigen::Ref<Eigen::VectorXd> out) {
            ++calls;
            for (Eigen::Index c = 0; c < points.cols(); ++c)
                out[c] = problem(points.col(c));
        });
    const ParticleSwarmResult single = particleSwarm(problem.positions, problem);
    QVERIFY(batch.best == single.best);
    QCOMPARE(batch.error, single.error);
    QCOMPARE(batch.evaluations, single.evaluations);
    QVERIFY(calls <= 101);  // the starts, then one call per iteration
}

void TestParticleSwarm::countsEvaluations()
{
    const Eigen::MatrixXd starts = Eigen::MatrixXd::Random(2, 15);
    int evaluations = 0;
    auto e = [&](const Eigen::VectorXd& c) {
        ++evaluations;
        return std::sin(3 * c[0]) + c.squaredNorm();
    };
    ParticleSwarmOptions options;
    options.iterations = 40;
    const ParticleSwarmResult r = particleSwarm(starts, e, options);
    QCOMPARE(r.evaluations, evaluations);
    QVERIFY(r.evaluations >= 15 && r.evaluations <= 15 * 41);
    options.iterations = 0;
    const ParticleSwarmResult none = particleSwarm(starts, e, options);
    QCOMPARE(none.evaluations, 15);
    QCOMPARE(none.error, bestStart(starts, e));
}

void TestParticleSwarm::nonFiniteErrorsAreNeverChosen()
{
    // NaN on the left half-plane, a bowl on the right.
    Eigen::MatrixXd starts(2, 6);
    starts << -1, -2, -3, 1, 2, 3, 0, 1, -1, 0, 1, -1;
    auto e = [](const Eigen::VectorXd& c) {
        return c[0] < 0 ? std::nan("") : (c - Eigen::Vector2d(1.5, 0)).squaredNorm();
    };
    const ParticleSwarmResult r = particleSwarm(starts, e);
    QVERIFY(std::isfinite(r.error));
    QVERIFY(r.best[0] >= 0);
    // Every start NaN: no usable location, said with an infinite error.
    const ParticleSwarmResult none = particleSwarm(starts, [](const Eigen::VectorXd&) { return std::nan(""); });
    QVERIFY(std::isinf(none.error));
}

void TestParticleSwarm::degenerateStarts()
{
    const ParticleSwarmResult empty = particleSwarm(Eigen::MatrixXd(3, 0), [](const Eigen::VectorXd&) { return 0.0; });
    QCOMPARE(empty.evaluations, 0);
    QCOMPARE(empty.best.size(), Eigen::Index(3));
    QVERIFY(std::isinf(empty.error));
    // One particle: it is its own and the swarm's best, so it never moves.
    const Eigen::MatrixXd one = Eigen::Vector2d(0.5, 0.25);
    const ParticleSwarmResult single = particleSwarm(one, [](const Eigen::VectorXd& c) { return c.squaredNorm(); });
    QVERIFY(single.best == one.col(0));
    QCOMPARE(single.evaluations, 1);
    QVERIFY(std::isinf(particleSwarm(one, {}).error));
}

QTEST_GUILESS_MAIN(TestParticleSwarm)
#include "test_particleswarm.moc"
