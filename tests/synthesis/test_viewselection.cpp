#include "testdata.h"

#include <synthesis/projection.h>
#include <synthesis/viewselection.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <QTest>

#include <cmath>

using namespace kinema;

namespace {

// Three flat, elongated groups of targets, each tilted its own way (the
// situation of the pose trees paper's Figure 5a: groups seen edge-on).
Eigen::MatrixXd tiltedGroups()
{
    Eigen::MatrixXd out(3, 90);
    const Eigen::Vector3d centres[3] = {{-6, 0, 0}, {0, 5, 1}, {6, -1, -2}};
    const Eigen::Quaterniond tilts[3] = {
        Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 0.3, 0).normalized())),
        Eigen::Quaterniond(Eigen::AngleAxisd(-0.9, Eigen::Vector3d(0.2, 1, 0.5).normalized())),
        Eigen::Quaterniond(Eigen::AngleAxisd(1.5, Eigen::Vector3d(0, 0.4, 1).normalized()))};
    uint64_t s = 12345;
    auto next = [&] {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
    };
    for (int g = 0; g < 3; ++g)
        for (int i = 0; i < 30; ++i) {
            const Eigen::Vector3d local(3.0 * next(), 1.5 * next(), 0.1 * next());
            out.col(30 * g + i) = centres[g] + tilts[g] * local;
        }
    return out;
}

Eigen::MatrixXd clusterOf(const Eigen::MatrixXd& p, const std::vector<int>& labels, int c)
{
    std::vector<int> members;
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == c)
            members.push_back(static_cast<int>(i));
    Eigen::MatrixXd out(3, static_cast<Eigen::Index>(members.size()));
    for (size_t i = 0; i < members.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = p.col(members[i]);
    return out;
}

Eigen::Matrix3d covarianceOf(const Eigen::MatrixXd& p)
{
    const Eigen::MatrixXd c = p.colwise() - p.rowwise().mean();
    return c * c.transpose() / static_cast<double>(p.cols());
}

// The share of a cluster's spread the screen shows: variance in the image
// plane over the total.
double shownShare(const Eigen::MatrixXd& p, const ViewFrame& view)
{
    const Eigen::Matrix3d cov = covarianceOf(p);
    const Eigen::Vector3d r = view.right.normalized(), u = view.up.normalized();
    return (r.dot(cov * r) + u.dot(cov * u)) / cov.trace();
}

ViewFrame obliqueView()
{
    ViewFrame v;
    v.center = Eigen::Vector3d(1, 2, -3);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
    v.right = turn * Eigen::Vector3d::UnitX();
    v.up = turn * Eigen::Vector3d::UnitY();
    v.width = 16.0;
    v.height = 9.0;
    return v;
}

}  // namespace

class TestViewSelection : public QObject {
    Q_OBJECT

private slots:
    void clustersFaceTheView_data();
    void clustersFaceTheView();
    void layoutIsCentredAndFitted();
    void clusterShapesAreKept();
    void controlTargetsOfARealClip();
    void smallAndDegenerateSets();
    void badInputIsRefused();
};

void TestViewSelection::clustersFaceTheView_data()
{
    QTest::addColumn<int>("clusters");
    QTest::newRow("three clusters") << 3;
    QTest::newRow("single cluster") << 1;
    QTest::newRow("five clusters") << 5;
}

void TestViewSelection::clustersFaceTheView()
{
    QFETCH(int, clusters);
    const Eigen::MatrixXd before = tiltedGroups();
    const ViewFrame view = obliqueView();
    ViewSelectionOptions options;
    options.clusters = clusters;
    const ViewSelection s = selectViewLayout(before, view, options);
    QCOMPARE(s.clusters, clusters);
    QCOMPARE(s.positions.cols(), before.cols());
    QVERIFY(s.positions.allFinite());
    for (int c = 0; c < s.clusters; ++c) {
        const Eigen::MatrixXd was = clusterOf(before, s.labels, c), now = clusterOf(s.positions, s.labels, c);
        if (was.cols() < 3)
            continue;
        const double a = shownShare(was, view), b = shownShare(now, view);
        QVERIFY2(b >= a - 1e-12, qPrintable(QString("cluster %1: %2 -> %3").arg(c).arg(a).arg(b)));
        // The third principal axis is the view normal, so the screen shows
        // the two largest variances in full.
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covarianceOf(now));
        const Eigen::Vector3d least = eig.eigenvectors().col(0);
        QVERIFY2(std::abs(std::abs(least.dot(view.normal())) - 1.0) < 1e-9,
                 qPrintable(QString("cluster %1: %2").arg(c).arg(least.dot(view.normal()))));
        QVERIFY(std::abs(b - (eig.eigenvalues()[1] + eig.eigenvalues()[2]) / eig.eigenvalues().sum()) < 1e-9);
    }
    if (clusters == 3) {
        // The groups are the clusters, and each was seen badly before.
        for (int g = 0; g < 3; ++g)
            for (int i = 1; i < 30; ++i)
                QCOMPARE(s.labels[30 * g + i], s.labels[30 * g]);
        for (int c = 0; c < 3; ++c)
            QVERIFY(shownShare(clusterOf(s.positions, s.labels, c), view) > 0.99);
    }
}

void TestViewSelection::layoutIsCentredAndFitted()
{
    const ViewFrame view = obliqueView();
    ViewSelectionOptions options;
    options.clusters = 3;
    options.fill = 0.75;
    const ViewSelection s = selectViewLayout(tiltedGroups(), view, options);
    const Eigen::Vector3d r = view.right.normalized(), u = view.up.normalized(), n = view.normal();
    const Eigen::MatrixXd local = (Eigen::Matrix3d() << r.transpose(), u.transpose(), n.transpose()).finished() *
                                  (s.positions.colwise() - view.center);
    const Eigen::Vector3d low = local.rowwise().minCoeff(), high = local.rowwise().maxCoeff();
    QVERIFY(std::abs(low[0] + high[0]) < 1e-9);
    QVERIFY(std::abs(low[1] + high[1]) < 1e-9);
    QVERIFY(std::abs(local.row(2).mean()) < 1e-9);
    // One side fills exactly, the other fits.
    const double fx = (high[0] - low[0]) / view.width, fy = (high[1] - low[1]) / view.height;
    QVERIFY(std::abs(std::max(fx, fy) - 0.75) < 1e-12);
    QVERIFY(std::min(fx, fy) <= 0.75 + 1e-12);
}

void TestViewSelection::clusterShapesAreKept()
{
    // Within a cluster only a rotation and the common scale apply: distances
    // between its targets all change by the same factor.
    const Eigen::MatrixXd before = tiltedGroups();
    ViewSelectionOptions options;
    options.clusters = 3;
    const ViewSelection s = selectViewLayout(before, obliqueView(), options);
    double factor = 0.0;
    for (int c = 0; c < 3; ++c) {
        const Eigen::MatrixXd was = clusterOf(before, s.labels, c), now = clusterOf(s.positions, s.labels, c);
        for (Eigen::Index i = 1; i < was.cols(); ++i) {
            const double f = (now.col(i) - now.col(0)).norm() / (was.col(i) - was.col(0)).norm();
            if (factor == 0.0)
                factor = f;
            QVERIFY(std::abs(f - factor) < 1e-9 * factor);
        }
        // A proper rotation, not a mirror: the handedness of a triple is kept.
        const double detWas =
            (Eigen::Matrix3d() << was.col(1) - was.col(0), was.col(2) - was.col(0), was.col(3) - was.col(0))
                .finished()
                .determinant();
        const double detNow =
            (Eigen::Matrix3d() << now.col(1) - now.col(0), now.col(2) - now.col(0), now.col(3) - now.col(0))
                .finished()
                .determinant();
        QVERIFY(detWas * detNow > 0.0);
    }
}

void TestViewSelection::controlTargetsOfARealClip()
{
    // Control targets of an embedded clip (pca3), seen from an arbitrary view.
    const Motion motion = test::loadClip("long_basketball_cmu_06_13.bvh");
    const Eigen::MatrixXd f = poseFeatureMatrix(motion, PoseMetric::Positional, 0, 1200);
    Eigen::MatrixXd targets(3, 120);
    const Eigen::MatrixXd layout = pcaProject(f, 3);
    for (int i = 0; i < 120; ++i)
        targets.col(i) = layout.col(10 * i);
    const ViewFrame view = obliqueView();
    for (int clusters : {1, 4}) {
        ViewSelectionOptions options;
        options.clusters = clusters;
        const ViewSelection s = selectViewLayout(targets, view, options);
        for (int c = 0; c < s.clusters; ++c) {
            const Eigen::MatrixXd was = clusterOf(targets, s.labels, c), now = clusterOf(s.positions, s.labels, c);
            if (was.cols() >= 3)
                QVERIFY(shownShare(now, view) >= shownShare(was, view) - 1e-12);
        }
        QVERIFY(selectView(targets, view, clusters) == s.positions);
    }
}

void TestViewSelection::smallAndDegenerateSets()
{
    const ViewFrame view;
    QCOMPARE(selectView(Eigen::MatrixXd(3, 0), view).cols(), Eigen::Index(0));
    // One target: moved to the view centre, nothing else.
    const Eigen::MatrixXd one = selectView(Eigen::Vector3d(4, 5, 6), view);
    QVERIFY(one.col(0).isZero(1e-12));
    // Two targets along the normal: turned into the image plane, filling it.
    Eigen::MatrixXd two(3, 2);
    two << 0, 0, 0, 0, -1, 1;
    const Eigen::MatrixXd turned = selectView(two, view);
    QVERIFY(std::abs(turned(2, 0)) < 1e-12 && std::abs(turned(2, 1)) < 1e-12);
    QVERIFY(std::abs(std::abs(turned(0, 1) - turned(0, 0)) - 0.8 * view.width) < 1e-12);
    // Identical targets, more clusters than targets, a skewed up axis.
    ViewFrame skewed;
    skewed.up = Eigen::Vector3d(0.5, 1, 0);
    QVERIFY(selectView(Eigen::MatrixXd::Ones(3, 5), skewed, 3).allFinite());
    QVERIFY(selectView(two, skewed, 7).allFinite());
}

void TestViewSelection::badInputIsRefused()
{
    const ViewFrame view;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectView(Eigen::MatrixXd::Zero(2, 4), view));
    Eigen::MatrixXd nan = Eigen::MatrixXd::Zero(3, 4);
    nan(2, 2) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectView(nan, view));
    ViewFrame parallel;
    parallel.up = 2.0 * parallel.right;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectView(Eigen::MatrixXd::Zero(3, 4), parallel));
    ViewFrame flat;
    flat.height = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectView(Eigen::MatrixXd::Zero(3, 4), flat));
    ViewSelectionOptions options;
    options.fill = 1.5;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, selectViewLayout(Eigen::MatrixXd::Zero(3, 4), view, options));
}

QTEST_GUILESS_MAIN(TestViewSelection)
#include "test_viewselection.moc"
