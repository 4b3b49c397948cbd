#include "testdata.h"

#include <analysis/posedistance.h>
#include <motion/forwardkinematics.h>
#include <synthesis/projection.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <QTest>

#include <cmath>
#include <map>
#include <stdexcept>

using namespace kinema;

Q_DECLARE_METATYPE(kinema::PoseMetric)

namespace {

// Deterministic pseudo-random matrix (a tiny LCG; the tests must not depend
// on the library's generator to check the library).
Eigen::MatrixXd noise(Eigen::Index rows, Eigen::Index cols, uint64_t seed)
{
    Eigen::MatrixXd m(rows, cols);
    uint64_t s = seed * 2862933555777941757ull + 3037000493ull;
    for (Eigen::Index c = 0; c < cols; ++c)
        for (Eigen::Index r = 0; r < rows; ++r) {
            s = s * 6364136223846793005ull + 1442695040888963407ull;
            m(r, c) = static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
        }
    return m;
}

// An orthonormal d x k basis from noise.
Eigen::MatrixXd orthonormal(Eigen::Index d, Eigen::Index k, uint64_t seed)
{
    return Eigen::HouseholderQR<Eigen::MatrixXd>(noise(d, k, seed)).householderQ() * Eigen::MatrixXd::Identity(d, k);
}

// Kruskal's stress of a layout against target distances.
double stress(const Eigen::MatrixXd& layout, const Eigen::MatrixXd& distances)
{
    const Eigen::MatrixXd d = distanceMatrix(layout);
    return std::sqrt((d - distances).squaredNorm() / distances.squaredNorm());
}

// The clips the feature identity reads four times each, loaded once.
struct CachedClip {
    Motion motion;
    Ground ground;
};
const CachedClip& cachedClip(const QString& name)
{
    static std::map<QString, CachedClip> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        Motion m = test::loadClip(name);
        const Ground g = estimateGround(m);
        it = cache.emplace(name, CachedClip{std::move(m), g}).first;
    }
    return it->second;
}

// Frames spread over the clip.
std::vector<int> sampleFrames(const Motion& m, int count)
{
    std::vector<int> frames;
    for (int i = 0; i < count; ++i)
        frames.push_back(static_cast<int>(static_cast<long>(m.frameCount() - 1) * i / std::max(count - 1, 1)));
    return frames;
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& m, const std::vector<int>& which)
{
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(which.size()));
    for (size_t i = 0; i < which.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = m.col(which[i]);
    return out;
}

}  // namespace

class TestProjection : public QObject {
    Q_OBJECT

private slots:
    void methodNames();
    void featureDistancesAreTheSeedEquations_data();
    void featureDistancesAreTheSeedEquations();
    void featureShortFormUsesTheDefaults();
    void featureRangeIsClamped();
    void distanceMatrixIsExact();
    void pcaFindsTheAxesInOrder();
    void pcaSignIsDeterministic();
    void pcaOfRealPosesMatchesSvd();
    void mdsRecoversEuclideanLayouts_data();
    void mdsRecoversEuclideanLayouts();
    void mdsOfPoseDistancesMatchesPca();
    void forceSchemeLowersStress_data();
    void forceSchemeLowersStress();
    void forceSchemeIsSeeded();
    void forceSchemeSeparatesCoincidentPoints();
    void lampPlacesControlsExactly();
    void lampMovesTheRestWhenAControlMoves();
    void lampIsExactOnIsometricData_data();
    void lampIsExactOnIsometricData();
    void lampHandlesFewAndDuplicateControls_data();
    void lampHandlesFewAndDuplicateControls();
    void lampOfKeyPosesKeepsNeighbours();
    void badInputIsRefused();
};

void TestProjection::methodNames()
{
    for (ProjectionMethod m :
         {ProjectionMethod::Pca, ProjectionMethod::Mds, ProjectionMethod::Force, ProjectionMethod::Lamp})
        QCOMPARE(projectionMethodFromName(projectionMethodName(m)), std::optional<ProjectionMethod>(m));
    QCOMPARE(projectionMethodName(ProjectionMethod::Force), std::string_view("force"));
    QVERIFY(!projectionMethodFromName("tsne"));
    QVERIFY(!projectionMethodFromName("PCA"));
}

void TestProjection::featureDistancesAreTheSeedEquations_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<PoseMetric>("metric");
    QTest::addColumn<bool>("aligned");
    QTest::addColumn<bool>("scaleFree");
    for (const char* clip : test::kAllClips) {
        for (const auto& [metric, name] : {std::pair{PoseMetric::Positional, "eq1"}, {PoseMetric::Rotational, "eq2"}}) {
            QTest::addRow("%s %s default space", clip, name) << QString(clip) << metric << true << true;
            QTest::addRow("%s %s world", clip, name) << QString(clip) << metric << false << false;
        }
    }
    QTest::addRow("walk eq1 aligned only") << QString("walk_cmu_05_01.bvh") << PoseMetric::Positional << true << false;
    QTest::addRow("walk eq2 scale-free only")
        << QString("walk_cmu_05_01.bvh") << PoseMetric::Rotational << false << true;
}

void TestProjection::featureDistancesAreTheSeedEquations()
{
    QFETCH(QString, clip);
    QFETCH(PoseMetric, metric);
    QFETCH(bool, aligned);
    QFETCH(bool, scaleFree);
    const Motion& motion = cachedClip(clip).motion;
    QVERIFY(motion.frameCount() > 40);
    const Ground& ground = cachedClip(clip).ground;
    PoseDistance distance(motion.skeleton());
    const PoseSpace space{aligned, scaleFree};
    // A window in the middle of the clip, so `first` is exercised.
    const int first = motion.frameCount() / 3, count = 40;
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, metric, distance, ground, space, first, count);
    QCOMPARE(f.cols(), Eigen::Index(count));
    QCOMPARE(f.rows(), Eigen::Index(metric == PoseMetric::Positional ? 3 * motion.skeleton().pointCount()
                                                                     : 10 * motion.jointCount() + 3));
    QVERIFY(f.allFinite());
    double largest = 0.0;
    for (int a = 0; a < count; a += 3)
        for (int b = a + 1; b < count; b += 7) {
            const double expected =
                metric == PoseMetric::Positional
                    ? distance.positional(motion, first + a, ground, motion, first + b, ground, space)
                    : distance.rotational(motion, first + a, ground, motion, first + b, ground, space);
            const double got = (f.col(a) - f.col(b)).squaredNorm();
            largest = std::max(largest, expected);
            if (std::abs(got - expected) > 1e-9 * std::max(expected, 1e-12) + 1e-12)
                QFAIL(qPrintable(QString("frames %1, %2: features give %3, PoseDistance %4")
                                     .arg(first + a)
                                     .arg(first + b)
                                     .arg(got, 0, 'g', 17)
                                     .arg(expected, 0, 'g', 17)));
        }
    QVERIFY(largest > 0.0);  // the window is not one repeated pose
}

void TestProjection::featureShortFormUsesTheDefaults()
{
    const Motion motion = test::loadClip("run_cmu_02_03_iclone.bvh");
    QCOMPARE(featureSpace().rootAligned, true);
    QCOMPARE(featureSpace().scaleFree, true);
    for (PoseMetric metric : {PoseMetric::Positional, PoseMetric::Rotational}) {
        const Eigen::MatrixXd shortForm = poseFeatureMatrix(motion, metric, 5, 20);
        const Eigen::MatrixXd full = poseFeatureMatrix(motion, metric, PoseDistance(motion.skeleton()),
                                                       estimateGround(motion), featureSpace(), 5, 20);
        QCOMPARE(shortForm.cols(), Eigen::Index(20));
        QVERIFY(shortForm == full);
    }
    // Scale-free: the same clip in other units gives the same features.
    const Motion big = test::scaledCopy(motion, 2.54);
    const Eigen::MatrixXd a = poseFeatureMatrix(motion, PoseMetric::Positional, 0, 30);
    const Eigen::MatrixXd b = poseFeatureMatrix(big, PoseMetric::Positional, 0, 30);
    QVERIFY((a - b).norm() <= 1e-9 * a.norm());
}

void TestProjection::featureRangeIsClamped()
{
    const Motion motion = test::loadClip("jump_cmu_01_01.bvh");
    const int n = motion.frameCount();
    QCOMPARE(poseFeatureMatrix(motion, PoseMetric::Positional).cols(), Eigen::Index(n));
    QCOMPARE(poseFeatureMatrix(motion, PoseMetric::Positional, n - 5).cols(), Eigen::Index(5));
    QCOMPARE(poseFeatureMatrix(motion, PoseMetric::Rotational, n - 5, 100).cols(), Eigen::Index(5));
    QCOMPARE(poseFeatureMatrix(motion, PoseMetric::Rotational, n + 3, 10).cols(), Eigen::Index(0));
    QCOMPARE(poseFeatureMatrix(motion, PoseMetric::Positional, -7, 4).cols(), Eigen::Index(4));
    QCOMPARE(poseFeatureMatrix(Motion(), PoseMetric::Positional).cols(), Eigen::Index(0));
}

void TestProjection::distanceMatrixIsExact()
{
    Eigen::MatrixXd data = noise(7, 60, 3) * 1000.0;
    data.colwise() += Eigen::VectorXd::Constant(7, 1e6);  // far from the origin: cancellation-prone
    data.col(5) = data.col(9);
    data.col(11) = data.col(12) + Eigen::VectorXd::Constant(7, 1e-7);
    const Eigen::MatrixXd d = distanceMatrix(data);
    QCOMPARE(d.rows(), Eigen::Index(60));
    for (Eigen::Index i = 0; i < 60; ++i) {
        QCOMPARE(d(i, i), 0.0);
        for (Eigen::Index j = 0; j < 60; ++j) {
            QCOMPARE(d(i, j), d(j, i));
            const double direct = (data.col(i) - data.col(j)).norm();
            QVERIFY2(std::abs(d(i, j) - direct) <= 1e-9 * direct + 1e-12, qPrintable(QString("%1 %2").arg(i).arg(j)));
        }
    }
    QCOMPARE(d(5, 9), 0.0);
    QVERIFY(std::abs(d(11, 12) - (data.col(11) - data.col(12)).norm()) < 1e-6 * d(11, 12));
    QVERIFY(d(11, 12) > 0.0);
    QCOMPARE(distanceMatrix(Eigen::MatrixXd(3, 0)).size(), Eigen::Index(0));
}

void TestProjection::pcaFindsTheAxesInOrder()
{
    // Variances 9, 4, 1 along three orthonormal directions in R^6.
    const Eigen::MatrixXd basis = orthonormal(6, 3, 11);
    Eigen::MatrixXd coefficients = noise(3, 500, 12);
    coefficients.row(0) *= 30.0;
    coefficients.row(1) *= 10.0;
    coefficients.row(2) *= 3.0;
    const Eigen::MatrixXd data = (basis * coefficients).colwise() + Eigen::VectorXd::LinSpaced(6, 1, 6);
    const Eigen::MatrixXd y = pcaProject(data, 3);
    QCOMPARE(y.rows(), Eigen::Index(3));
    QCOMPARE(y.cols(), Eigen::Index(500));
    const Eigen::VectorXd variances = y.rowwise().squaredNorm() / 500.0;
    QVERIFY(variances[0] > variances[1] && variances[1] > variances[2]);
    // Rank 3: the three coordinates keep every distance.
    QVERIFY((distanceMatrix(y) - distanceMatrix(data)).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY(y.rowwise().mean().norm() < 1e-9);
    // Asking for more dimensions than the data has pads with zero rows.
    const Eigen::MatrixXd wide = pcaProject(data.topRows(2), 4);
    QCOMPARE(wide.rows(), Eigen::Index(4));
    QVERIFY(wide.bottomRows(2).isZero(0.0));
}

void TestProjection::pcaSignIsDeterministic()
{
    const Eigen::MatrixXd data = noise(5, 80, 21) * Eigen::VectorXd::LinSpaced(80, 1, 2).asDiagonal();
    const Eigen::MatrixXd y = pcaProject(data, 2);
    // The same points in reverse order: the same layout, reversed.
    const Eigen::MatrixXd reversed = data.rowwise().reverse();
    const Eigen::MatrixXd yr = pcaProject(reversed, 2);
    QVERIFY((yr.rowwise().reverse() - y).cwiseAbs().maxCoeff() < 1e-9);
    // Mirrored data: the axes keep their sign, so coordinates flip.
    const Eigen::MatrixXd ym = pcaProject(-data, 2);
    QVERIFY((ym + y).cwiseAbs().maxCoeff() < 1e-9);
}

void TestProjection::pcaOfRealPosesMatchesSvd()
{
    const Motion motion = test::loadClip("dance_cmu_05_02.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional, 0, 300);
    const Eigen::MatrixXd y = pcaProject(f, 3);
    const Eigen::MatrixXd centred = f.colwise() - f.rowwise().mean();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
    for (int k = 0; k < 3; ++k) {
        const double sv = svd.singularValues()[k];
        QVERIFY(std::abs(y.row(k).norm() - sv) <= 1e-8 * sv);
        // Same axis up to sign.
        const Eigen::VectorXd reference = svd.matrixU().col(k).transpose() * centred;
        QVERIFY(std::abs(std::abs(y.row(k).dot(reference.transpose())) - sv * sv) <= 1e-7 * sv * sv);
    }
}

void TestProjection::mdsRecoversEuclideanLayouts_data()
{
    QTest::addColumn<int>("points");
    QTest::addColumn<int>("dims");
    QTest::newRow("60 points, 2D (direct)") << 60 << 2;
    QTest::newRow("60 points, 3D (direct)") << 60 << 3;
    QTest::newRow("700 points, 2D (subspace iteration)") << 700 << 2;
    QTest::newRow("700 points, 3D (subspace iteration)") << 700 << 3;
}

void TestProjection::mdsRecoversEuclideanLayouts()
{
    QFETCH(int, points);
    QFETCH(int, dims);
    // Points of a dims-dimensional layout seen in 9 dimensions: classical MDS
    // gives that layout back up to a rigid motion, so the distances match.
    Eigen::MatrixXd layout = noise(dims, points, 31 + dims);
    layout.row(0) *= 4.0;
    const Eigen::MatrixXd data = orthonormal(9, dims, 5) * layout;
    const Eigen::MatrixXd d = distanceMatrix(data);
    const Eigen::MatrixXd y = classicalMds(d, dims);
    QCOMPARE(y.rows(), Eigen::Index(dims));
    QCOMPARE(y.cols(), Eigen::Index(points));
    QVERIFY2((distanceMatrix(y) - d).cwiseAbs().maxCoeff() < 1e-7,
             qPrintable(QString::number((distanceMatrix(y) - d).cwiseAbs().maxCoeff())));
    // Deterministic.
    QVERIFY(classicalMds(d, dims) == y);
}

void TestProjection::mdsOfPoseDistancesMatchesPca()
{
    // Eq. 1 distances are Euclidean in the feature space, so classical MDS
    // and PCA give the same layout up to the sign of each axis.
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional, 0, 450);
    const Eigen::MatrixXd mds = classicalMds(distanceMatrix(f), 2);
    const Eigen::MatrixXd pca = pcaProject(f, 2);
    for (int k = 0; k < 2; ++k) {
        const double scale = pca.row(k).norm();
        QVERIFY2(std::min((mds.row(k) - pca.row(k)).norm(), (mds.row(k) + pca.row(k)).norm()) < 1e-6 * scale,
                 qPrintable(QString("axis %1").arg(k)));
    }
}

void TestProjection::forceSchemeLowersStress_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<PoseMetric>("metric");
    QTest::newRow("walk eq1") << QString("walk_cmu_05_01.bvh") << PoseMetric::Positional;
    QTest::newRow("dance eq1") << QString("dance_cmu_05_02.bvh") << PoseMetric::Positional;
    QTest::newRow("punch eq2") << QString("punch_cmu_02_05_iclone.bvh") << PoseMetric::Rotational;
    QTest::newRow("basketball eq2") << QString("long_basketball_cmu_06_13.bvh") << PoseMetric::Rotational;
}

void TestProjection::forceSchemeLowersStress()
{
    QFETCH(QString, clip);
    QFETCH(PoseMetric, metric);
    const Motion motion = test::loadClip(clip);
    const Eigen::MatrixXd f = columns(poseFeatureMatrix(motion, metric), sampleFrames(motion, 120));
    const Eigen::MatrixXd d = distanceMatrix(f);
    const Eigen::MatrixXd y = forceScheme(d, 2);
    QCOMPARE(y.rows(), Eigen::Index(2));
    QVERIFY(y.allFinite());
    ForceSchemeOptions none;
    none.iterations = 0;
    const double before = stress(forceScheme(d, 2, none), d), after = stress(y, d);
    // The best any 2D layout does is classical MDS's neighbourhood; the force
    // scheme should come near it and far below its random start.
    const double mds = stress(classicalMds(d, 2), d);
    QVERIFY2(after < 0.5 * before, qPrintable(QString("stress %1 -> %2").arg(before).arg(after)));
    QVERIFY2(after < 1.5 * mds + 0.02, qPrintable(QString("force %1, mds %2").arg(after).arg(mds)));
    QVERIFY(y.rowwise().mean().norm() < 1e-9 * d.maxCoeff());
}

void TestProjection::forceSchemeIsSeeded()
{
    const Eigen::MatrixXd d = distanceMatrix(noise(4, 50, 41));
    ForceSchemeOptions a;
    a.seed = 7;
    const Eigen::MatrixXd first = forceScheme(d, 2, a);
    QVERIFY(forceScheme(d, 2, a) == first);
    ForceSchemeOptions b = a;
    b.seed = 8;
    QVERIFY(forceScheme(d, 2, b) != first);
    const Eigen::MatrixXd three = forceScheme(d, 3, a);
    QCOMPARE(three.rows(), Eigen::Index(3));
    QVERIFY(stress(three, d) < stress(first, d) + 1e-9);  // a third axis can only help (same target)
}

void TestProjection::forceSchemeSeparatesCoincidentPoints()
{
    // Two groups of identical points: no direction between them to start
    // from, and their target distance is zero within a group.
    Eigen::MatrixXd data(2, 20);
    for (int i = 0; i < 20; ++i)
        data.col(i) = i < 10 ? Eigen::Vector2d(0, 0) : Eigen::Vector2d(3, 4);
    const Eigen::MatrixXd d = distanceMatrix(data);
    const Eigen::MatrixXd y = forceScheme(d, 2);
    QVERIFY(y.allFinite());
    QVERIFY(stress(y, d) < 0.05);
    // A single point, and all points identical.
    QCOMPARE(forceScheme(Eigen::MatrixXd::Zero(1, 1), 2).cols(), Eigen::Index(1));
    QVERIFY(forceScheme(Eigen::MatrixXd::Zero(6, 6), 2).allFinite());
}

void TestProjection::lampPlacesControlsExactly()
{
    const Motion motion = test::loadClip("walk_cmu_131_01_3dsmax.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional);
    const std::vector<int> keys = sampleFrames(motion, 25);
    const Eigen::MatrixXd controls = columns(f, keys);
    const Eigen::MatrixXd placed = forceScheme(distanceMatrix(controls), 2);
    const Eigen::MatrixXd y = lamp(f, controls, placed);
    QCOMPARE(y.rows(), Eigen::Index(2));
    QCOMPARE(y.cols(), f.cols());
    QVERIFY(y.allFinite());
    for (size_t i = 0; i < keys.size(); ++i)
        QVERIFY(y.col(keys[i]) == placed.col(static_cast<Eigen::Index>(i)));  // exactly, not nearly
    // Frames next to a key frame land next to it.
    for (size_t i = 0; i < keys.size(); ++i) {
        const int frame = keys[i] + 1 < motion.frameCount() ? keys[i] + 1 : keys[i] - 1;
        const double extent = (placed.rowwise().maxCoeff() - placed.rowwise().minCoeff()).norm();
        QVERIFY((y.col(frame) - placed.col(static_cast<Eigen::Index>(i))).norm() < 0.25 * extent);
    }
    // 3D control positions give a 3D layout.
    const Eigen::MatrixXd placed3 = forceScheme(distanceMatrix(controls), 3);
    const Eigen::MatrixXd y3 = lamp(f, controls, placed3);
    QCOMPARE(y3.rows(), Eigen::Index(3));
    QVERIFY(y3.col(keys[3]) == placed3.col(3));
}

void TestProjection::lampMovesTheRestWhenAControlMoves()
{
    const Motion motion = test::loadClip("jump_cmu_01_01.bvh").slice(0, 400);
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Rotational);
    const std::vector<int> keys = sampleFrames(motion, 12);
    const Eigen::MatrixXd controls = columns(f, keys);
    Eigen::MatrixXd placed = classicalMds(distanceMatrix(controls), 2);
    const Eigen::MatrixXd before = lamp(f, controls, placed);
    const Eigen::Vector2d shift(0.5 * placed.row(0).norm(), -0.3 * placed.row(1).norm());
    placed.col(4) += shift;
    const Eigen::MatrixXd after = lamp(f, controls, placed);
    QVERIFY(after.col(keys[4]) == placed.col(4));
    int moved = 0, movedWithIt = 0;
    for (Eigen::Index c = 0; c < f.cols(); ++c) {
        if (std::find(keys.begin(), keys.end(), c) != keys.end()) {
            const Eigen::Index k = std::find(keys.begin(), keys.end(), c) - keys.begin();
            QVERIFY(after.col(c) == placed.col(k));
            continue;
        }
        const Eigen::Vector2d delta = after.col(c) - before.col(c);
        if (delta.norm() > 1e-9 * shift.norm())
            ++moved;
        if (delta.dot(shift) > 0.0)
            ++movedWithIt;
    }
    // Every other frame follows a little (LAMP weighs every control), and
    // on the whole in the direction the control went.
    const int others = static_cast<int>(f.cols() - keys.size());
    QCOMPARE(moved, others);
    QVERIFY2(movedWithIt > others / 2, qPrintable(QString("%1 of %2").arg(movedWithIt).arg(others)));
}

void TestProjection::lampIsExactOnIsometricData_data()
{
    QTest::addColumn<int>("dims");
    QTest::newRow("2D") << 2;
    QTest::newRow("3D") << 3;
}

void TestProjection::lampIsExactOnIsometricData()
{
    QFETCH(int, dims);
    // Data that is a rotated copy of a low-dimensional layout: each local
    // orthogonal map LAMP fits is the inverse rotation, so every point lands
    // where the layout has it, not only the controls.
    const Eigen::MatrixXd layout = noise(dims, 300, 51) * 10.0;
    const Eigen::MatrixXd basis = orthonormal(12, dims, 52);
    const Eigen::MatrixXd data = (basis * layout).colwise() + Eigen::VectorXd::Constant(12, 3.0);
    std::vector<int> keys;
    for (int i = 0; i < 300; i += 13)
        keys.push_back(i);
    const Eigen::MatrixXd y = lamp(data, columns(data, keys), columns(layout, keys));
    QVERIFY2((y - layout).cwiseAbs().maxCoeff() < 1e-8,
             qPrintable(QString::number((y - layout).cwiseAbs().maxCoeff())));
}

void TestProjection::lampHandlesFewAndDuplicateControls_data()
{
    QTest::addColumn<int>("controls");
    QTest::addColumn<bool>("duplicate");
    QTest::newRow("one control") << 1 << false;
    QTest::newRow("two controls") << 2 << false;
    QTest::newRow("two identical controls") << 2 << true;
    QTest::newRow("five controls, two identical") << 5 << true;
}

void TestProjection::lampHandlesFewAndDuplicateControls()
{
    QFETCH(int, controls);
    QFETCH(bool, duplicate);
    const Motion motion = test::loadClip("armgesture_cmu_02_10_iclone.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional, 0, 200);
    std::vector<int> keys;
    for (int i = 0; i < controls; ++i)
        keys.push_back(17 + 37 * i);
    if (duplicate)
        keys[1] = keys[0];
    Eigen::MatrixXd placed = noise(2, controls, 61);
    const Eigen::MatrixXd y = lamp(f, columns(f, keys), placed);
    QVERIFY(y.allFinite());
    // The first of two identical controls wins for the point on them.
    for (int i = 0; i < controls; ++i) {
        const int owner = duplicate && i == 1 ? 0 : i;
        QVERIFY(y.col(keys[i]) == placed.col(owner));
    }
    if (controls == 1) {
        // One control fixes only a translation: the rest keeps its shape
        // (an orthogonal map), centred on the control.
        const Eigen::MatrixXd d = distanceMatrix(y);
        QVERIFY(d.maxCoeff() > 0.0);
    }
}

void TestProjection::lampOfKeyPosesKeepsNeighbours()
{
    // The seed's use: key poses laid out by the force scheme, every frame by
    // LAMP. Consecutive frames are similar poses, so their mapped points sit
    // much closer than two random frames'.
    const Motion motion = test::loadClip("run_cmu_02_03_iclone.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional);
    const Eigen::MatrixXd controls = columns(f, sampleFrames(motion, std::max(5, motion.frameCount() / 10)));
    const Eigen::MatrixXd y = lamp(f, controls, forceScheme(distanceMatrix(controls), 2));
    double consecutive = 0.0, apart = 0.0;
    const Eigen::Index n = y.cols();
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        consecutive += (y.col(i + 1) - y.col(i)).norm();
        apart += (y.col((i * 7919) % n) - y.col((i * 104729 + 13) % n)).norm();
    }
    QVERIFY2(consecutive < 0.25 * apart, qPrintable(QString("%1 vs %2").arg(consecutive).arg(apart)));
}

void TestProjection::badInputIsRefused()
{
    const Eigen::MatrixXd good = noise(3, 10, 71);
    Eigen::MatrixXd nan = good;
    nan(1, 4) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pcaProject(good, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pcaProject(nan, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, classicalMds(Eigen::MatrixXd::Zero(3, 4), 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, classicalMds(-distanceMatrix(good), 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, forceScheme(Eigen::MatrixXd::Zero(3, 4), 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, forceScheme(distanceMatrix(good), 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, distanceMatrix(nan));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, lamp(good, good.leftCols(3), Eigen::MatrixXd::Zero(2, 4)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, lamp(good, good.topRows(2), Eigen::MatrixXd::Zero(2, 10)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, lamp(good, Eigen::MatrixXd(3, 0), Eigen::MatrixXd(2, 0)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, lamp(nan, good.leftCols(3), Eigen::MatrixXd::Zero(2, 3)));
    try {
        lamp(nan, good.leftCols(3), Eigen::MatrixXd::Zero(2, 3));
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).contains("(1, 4)"), e.what());
    }
    // Empty but well-formed input is not an error.
    QCOMPARE(pcaProject(Eigen::MatrixXd(4, 0), 2).cols(), Eigen::Index(0));
    QCOMPARE(classicalMds(Eigen::MatrixXd(0, 0), 2).cols(), Eigen::Index(0));
    QCOMPARE(lamp(Eigen::MatrixXd(3, 0), good.leftCols(3), Eigen::MatrixXd::Zero(2, 3)).cols(), Eigen::Index(0));
}

QTEST_GUILESS_MAIN(TestProjection)
#include "test_projection.moc"
