#include "testdata.h"

#include <analysis/kmeans.h>
#include <analysis/posefeatures.h>
#include <analysis/random.h>
#include <motion/forwardkinematics.h>

#include <QTest>

#include <set>

using namespace kinema;

Q_DECLARE_METATYPE(KMeansStart)

namespace {

constexpr KMeansStart kStarts[] = {KMeansStart::PlusPlus, KMeansStart::Bisecting};

const char* startName(KMeansStart start)
{
    return start == KMeansStart::PlusPlus ? "k-means++" : "bisecting";
}

KMeansOptions startingWith(KMeansStart start, uint64_t seed = 1)
{
    KMeansOptions options;
    options.start = start;
    options.seed = seed;
    return options;
}

void addStartColumn()
{
    QTest::addColumn<KMeansStart>("start");
}

// Points around `centres` (dims x k), `perCluster` each, spread `radius`.
Eigen::MatrixXd blobs(const Eigen::MatrixXd& centres, int perCluster, double radius, uint64_t seed)
{
    Random random(seed);
    Eigen::MatrixXd out(centres.rows(), centres.cols() * perCluster);
    for (Eigen::Index c = 0; c < centres.cols(); ++c)
        for (int i = 0; i < perCluster; ++i)
            for (Eigen::Index r = 0; r < centres.rows(); ++r)
                out(r, c * perCluster + i) = centres(r, c) + radius * (random.uniform() - 0.5);
    return out;
}

double inertiaOf(const Eigen::MatrixXd& points, const KMeansResult& r)
{
    double s = 0.0;
    for (Eigen::Index i = 0; i < points.cols(); ++i)
        s += (points.col(i) - r.centroids.col(r.labels[i])).squaredNorm();
    return s;
}

// What Lloyd's algorithm converges to: every point at its nearest centroid,
// every centroid the mean of its points, no cluster empty.
void verifyLloydFixedPoint(const Eigen::MatrixXd& points, const KMeansResult& r)
{
    const Eigen::Index k = r.centroids.cols();
    QCOMPARE(r.labels.size(), size_t(points.cols()));
    std::vector<int> sizes(k, 0);
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(points.rows(), k);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
        QVERIFY(r.labels[i] >= 0 && r.labels[i] < k);
        ++sizes[r.labels[i]];
        sums.col(r.labels[i]) += points.col(i);
        Eigen::Index nearest;
        (r.centroids.colwise() - points.col(i)).colwise().squaredNorm().minCoeff(&nearest);
        const double own = (r.centroids.col(r.labels[i]) - points.col(i)).squaredNorm();
        const double best = (r.centroids.col(nearest) - points.col(i)).squaredNorm();
        QVERIFY2(own <= best * (1 + 1e-12) + 1e-300, qPrintable(QString("point %1").arg(i)));
    }
    for (Eigen::Index c = 0; c < k; ++c) {
        QVERIFY2(sizes[c] > 0, qPrintable(QString("cluster %1 is empty").arg(c)));
        QVERIFY((sums.col(c) / sizes[c] - r.centroids.col(c)).norm() <= 1e-9 * (1 + r.centroids.col(c).norm()));
    }
    QVERIFY(std::abs(inertiaOf(points, r) - r.inertia) <= 1e-9 * (1 + r.inertia));
}

// World positions of every point, frames [0, count): 3 x points rows.
Eigen::MatrixXd positionMatrix(const Motion& motion, int count)
{
    const std::vector<Eigen::Vector3d> positions = forwardKinematicsAll(motion);
    const int points = motion.skeleton().pointCount();
    return Eigen::Map<const Eigen::MatrixXd>(positions.data()->data(), 3 * points, count);
}

}  // namespace

class TestKMeans : public QObject {
    Q_OBJECT

private slots:
    void separatedBlobsAreFound_data();
    void separatedBlobsAreFound();
    void sameSeedSameClusters();
    void bisectingIgnoresTheSeed();
    void kIsCappedAtDistinctPoints_data();
    void kIsCappedAtDistinctPoints();
    void noClusterIsEmpty_data();
    void noClusterIsEmpty();
    void posesOfRealClips_data();
    void posesOfRealClips();
    void progressAndCancel_data();
    void progressAndCancel();
    void degenerateInput_data();
    void degenerateInput();
};

void TestKMeans::separatedBlobsAreFound_data()
{
    addStartColumn();
    QTest::addColumn<int>("dims");
    QTest::addColumn<int>("k");
    for (KMeansStart start : kStarts) {
        QTest::addRow("%s, 2D, 3 blobs", startName(start)) << start << 2 << 3;
        QTest::addRow("%s, 3D, 5 blobs", startName(start)) << start << 3 << 5;
        QTest::addRow("%s, 40D, 8 blobs", startName(start)) << start << 40 << 8;
    }
}

void TestKMeans::separatedBlobsAreFound()
{
    QFETCH(KMeansStart, start);
    QFETCH(int, dims);
    QFETCH(int, k);
    Eigen::MatrixXd centres = Eigen::MatrixXd::Zero(dims, k);
    for (int c = 0; c < k; ++c)
        centres(c % dims, c) = 10.0 * (c + 1);
    const Eigen::MatrixXd points = blobs(centres, 30, 1.0, 7 + k);
    const KMeansResult r = kMeans(points, k, startingWith(start));
    QCOMPARE(r.centroids.cols(), Eigen::Index(k));
    verifyLloydFixedPoint(points, r);
    // Each blob is one cluster, and no two blobs share one.
    std::set<int> seen;
    for (int c = 0; c < k; ++c) {
        const int label = r.labels[c * 30];
        for (int i = 0; i < 30; ++i)
            QCOMPARE(r.labels[c * 30 + i], label);
        seen.insert(label);
    }
    QCOMPARE(int(seen.size()), k);
}

void TestKMeans::sameSeedSameClusters()
{
    const Eigen::MatrixXd f = positionMatrix(test::loadClip("dance_cmu_05_02.bvh"), 600);
    const KMeansOptions options = startingWith(KMeansStart::PlusPlus, 42);
    const KMeansResult a = kMeans(f, 7, options), b = kMeans(f, 7, options);
    QCOMPARE(a.labels, b.labels);
    QVERIFY(a.centroids == b.centroids);
    QCOMPARE(a.inertia, b.inertia);
    // Another seed starts elsewhere (the result may or may not coincide,
    // but both are Lloyd fixed points).
    verifyLloydFixedPoint(f, kMeans(f, 7, startingWith(KMeansStart::PlusPlus, 43)));
}

void TestKMeans::bisectingIgnoresTheSeed()
{
    const Eigen::MatrixXd f = positionMatrix(test::loadClip("walk_cmu_05_01.bvh"), 599);
    const KMeansResult a = kMeans(f, 9, startingWith(KMeansStart::Bisecting, 1));
    const KMeansResult b = kMeans(f, 9, startingWith(KMeansStart::Bisecting, 77));
    QCOMPARE(a.labels, b.labels);
    QVERIFY(a.centroids == b.centroids);
    verifyLloydFixedPoint(f, a);
    // Without Lloyd's polish the start alone still labels every point and
    // gives each cluster its mean.
    KMeansOptions startOnly = startingWith(KMeansStart::Bisecting);
    startOnly.maxIterations = 0;
    const KMeansResult rough = kMeans(f, 9, startOnly);
    QCOMPARE(rough.centroids.cols(), Eigen::Index(9));
    QVERIFY(std::abs(inertiaOf(f, rough) - rough.inertia) <= 1e-9 * rough.inertia);
    QVERIFY(a.inertia <= rough.inertia * (1 + 1e-12));
}

void TestKMeans::kIsCappedAtDistinctPoints_data()
{
    addStartColumn();
    for (KMeansStart start : kStarts)
        QTest::newRow(startName(start)) << start;
}

void TestKMeans::kIsCappedAtDistinctPoints()
{
    QFETCH(KMeansStart, start);
    const KMeansOptions options = startingWith(start);
    Eigen::MatrixXd points(2, 9);
    for (int i = 0; i < 9; ++i)
        points.col(i) = Eigen::Vector2d(i % 3, 0.5 * (i % 3));  // three distinct points, three times each
    const KMeansResult r = kMeans(points, 5, options);
    QCOMPARE(r.centroids.cols(), Eigen::Index(3));
    QCOMPARE(r.inertia, 0.0);
    verifyLloydFixedPoint(points, r);
    for (int i = 0; i < 9; ++i)
        QCOMPARE(r.labels[i], r.labels[i % 3]);
    // All identical: one cluster.
    QCOMPARE(kMeans(Eigen::MatrixXd::Ones(4, 10), 3, options).centroids.cols(), Eigen::Index(1));
    // Identical values whose mean rounds off them (0.1 is not a binary
    // fraction): still one cluster.
    QCOMPARE(kMeans(Eigen::MatrixXd::Constant(3, 7, 0.1), 4, options).centroids.cols(), Eigen::Index(1));
    // k above n.
    QCOMPARE(kMeans(Eigen::MatrixXd::Identity(3, 3), 10, options).centroids.cols(), Eigen::Index(3));
}

void TestKMeans::noClusterIsEmpty_data()
{
    kIsCappedAtDistinctPoints_data();
}

void TestKMeans::noClusterIsEmpty()
{
    QFETCH(KMeansStart, start);
    // A layout that empties clusters in plain Lloyd: one far outlier and a
    // tight crowd, many clusters asked for, over many seeds.
    Eigen::MatrixXd points = blobs(Eigen::MatrixXd::Zero(2, 1), 40, 0.01, 3);
    points.conservativeResize(2, 41);
    points.col(40) = Eigen::Vector2d(1000, 1000);
    for (uint64_t seed = 1; seed <= 30; ++seed) {
        const KMeansResult r = kMeans(points, 12, startingWith(start, seed));
        QCOMPARE(r.centroids.cols(), Eigen::Index(12));
        verifyLloydFixedPoint(points, r);
    }
}

void TestKMeans::posesOfRealClips_data()
{
    addStartColumn();
    QTest::addColumn<QString>("clip");
    for (KMeansStart start : kStarts)
        for (const char* clip : test::kAllClips)
            QTest::addRow("%s %s", startName(start), clip) << start << QString(clip);
}

void TestKMeans::posesOfRealClips()
{
    QFETCH(KMeansStart, start);
    QFETCH(QString, clip);
    const Motion motion = test::loadClip(clip);
    // The 17 features of every 4th frame, read in place from the frame-major
    // buffer through a strided map.
    const std::vector<PoseFeatureVector> features = PoseFeatures::compute(motion);
    const Eigen::Index frames = (std::min<Eigen::Index>(features.size(), 800) + 3) / 4;
    const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> every4th(
        features.data()->data(), kPoseFeatureCount, frames, Eigen::OuterStride<>(4 * kPoseFeatureCount));
    const Eigen::MatrixXd f = every4th;
    const KMeansResult r = kMeans(every4th, 6, startingWith(start));
    QCOMPARE(r.centroids.cols(), Eigen::Index(std::min<Eigen::Index>(6, f.cols())));
    verifyLloydFixedPoint(f, r);
    // The map and a copy are the same input.
    QCOMPARE(kMeans(f, 6, startingWith(start)).labels, r.labels);
    // More clusters never fit worse (starts differ, so compare with the
    // single cluster, whose inertia is the total scatter).
    const KMeansResult one = kMeans(f, 1, startingWith(start));
    QVERIFY(r.inertia < one.inertia);
}

void TestKMeans::progressAndCancel_data()
{
    kIsCappedAtDistinctPoints_data();
}

void TestKMeans::progressAndCancel()
{
    QFETCH(KMeansStart, start);
    const Eigen::MatrixXd f = positionMatrix(test::loadClip("jump_cmu_01_01.bvh"), 600);
    KMeansOptions options = startingWith(start);
    std::vector<double> seen;
    options.progress = [&](double fraction) {
        seen.push_back(fraction);
        return true;
    };
    const KMeansResult full = kMeans(f, 20, options);
    QCOMPARE(full.centroids.cols(), Eigen::Index(20));
    QVERIFY(seen.size() > 2);
    QCOMPARE(seen.back(), 1.0);
    for (size_t i = 0; i < seen.size(); ++i) {
        QVERIFY(seen[i] >= 0.0 && seen[i] <= 1.0);
        QVERIFY(i == 0 || seen[i] >= seen[i - 1]);
    }
    // Cancelled at the third report: nothing comes back, and no report follows.
    int reports = 0;
    options.progress = [&](double) { return ++reports < 3; };
    const KMeansResult cancelled = kMeans(f, 20, options);
    QVERIFY(cancelled.labels.empty());
    QCOMPARE(cancelled.centroids.rows(), f.rows());
    QCOMPARE(cancelled.centroids.cols(), Eigen::Index(0));
    QCOMPARE(reports, 3);
}

void TestKMeans::degenerateInput_data()
{
    kIsCappedAtDistinctPoints_data();
}

void TestKMeans::degenerateInput()
{
    QFETCH(KMeansStart, start);
    const KMeansOptions options = startingWith(start);
    const KMeansResult empty = kMeans(Eigen::MatrixXd(3, 0), 4, options);
    QVERIFY(empty.labels.empty());
    QCOMPARE(empty.centroids.rows(), Eigen::Index(3));
    QCOMPARE(empty.centroids.cols(), Eigen::Index(0));
    const KMeansResult zeroK = kMeans(Eigen::MatrixXd::Identity(2, 2), 0, options);
    QCOMPARE(zeroK.centroids.cols(), Eigen::Index(1));
    Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(2, 2);
    nan(0, 1) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, kMeans(nan, 2, options));
}

QTEST_GUILESS_MAIN(TestKMeans)
#include "test_kmeans.moc"
