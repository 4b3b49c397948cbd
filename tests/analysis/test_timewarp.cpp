#include <analysis/posefeatures.h>
#include <analysis/timewarp.h>

#include <motion/rotation.h>

#include "testdata.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

using namespace kinema;

namespace {

const Motion& clip(const std::string& name)
{
    static std::map<std::string, Motion> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, test::loadClip(name.c_str())).first;
    return it->second;
}

// Frames [first, last] played `factor` times slower: frame j of the result is
// the pose at fractional frame first + j / factor (slerp of local rotations,
// lerp of translations), so its (last - first) * factor + 1 frames span the
// same motion.
Motion slowedDown(const Motion& motion, int first, int last, double factor)
{
    const int count = int(std::lround((last - first) * factor)) + 1;
    Motion out(motion.skeleton(), count, motion.frameTime());
    for (int j = 0; j < count; ++j) {
        const double t = std::min(double(last), first + j * double(last - first) / (count - 1));
        const int f0 = std::min(int(t), last - 1);
        const double u = t - f0;
        for (int joint = 0; joint < motion.jointCount(); ++joint)
            out.rotation(j, joint) = slerpShortest(motion.rotation(f0, joint), motion.rotation(f0 + 1, joint), u);
        auto dst = out.frameTranslations(j);
        const auto a = motion.frameTranslations(f0), b = motion.frameTranslations(f0 + 1);
        for (size_t k = 0; k < dst.size(); ++k)
            dst[k] = (1.0 - u) * a[k] + u * b[k];
    }
    return out;
}

// Path and warp-function contract shared by every alignment.
void checkContract(const TimeWarpResult& r, int n, int m)
{
    QVERIFY(!r.empty());
    QCOMPARE(r.path.front(), std::make_pair(0, 0));
    QCOMPARE(r.path.back(), std::make_pair(n - 1, m - 1));
    for (size_t k = 1; k < r.path.size(); ++k) {
        const int di = r.path[k].first - r.path[k - 1].first;
        const int dj = r.path[k].second - r.path[k - 1].second;
        QVERIFY(di >= 0 && di <= 1 && dj >= 0 && dj <= 1 && di + dj > 0);
    }
    QVERIFY(std::isfinite(r.cost) && r.cost >= 0.0);
    QVERIFY(std::isfinite(r.meanCost) && r.meanCost >= 0.0);

    QCOMPARE(int(r.aTimeOfB.size()), m);
    QCOMPARE(int(r.bTimeOfA.size()), n);
    if (m > 1) {
        QCOMPARE(r.aTimeOfB.front(), 0.0);
        QCOMPARE(r.aTimeOfB.back(), double(n - 1));
    }
    for (int j = 1; j < m; ++j) {
        if (n > 1)
            QVERIFY2(r.aTimeOfB[j] > r.aTimeOfB[j - 1], qPrintable(QString("not increasing at %1").arg(j)));
        else
            QVERIFY(r.aTimeOfB[j] >= r.aTimeOfB[j - 1]);
    }
    for (int i = 0; i < n; ++i) {
        QVERIFY(std::isfinite(r.bTimeOfA[i]) && r.bTimeOfA[i] >= 0.0 && r.bTimeOfA[i] <= m - 1);
        if (i > 0)
            QVERIFY(r.bTimeOfA[i] >= r.bTimeOfA[i - 1]);
        // The inverse really inverts.
        if (n > 1 && m > 1)
            QVERIFY2(std::abs(TimeWarp::evaluate(r.aTimeOfB, r.bTimeOfA[i]) - i) < 1e-6,
                     qPrintable(QString("inverse off at %1").arg(i)));
    }
}

// Slope of the least-squares line through (j, aTimeOfB[j]) over the middle
// 80% of B (the pinned ends bend the function locally).
double middleSlope(const std::vector<double>& f)
{
    const int m = int(f.size());
    const int lo = m / 10, hi = m - m / 10;
    double st = 0, sa = 0, stt = 0, sta = 0, count = 0;
    for (int j = lo; j < hi; ++j) {
        st += j;
        sa += f[j];
        stt += double(j) * j;
        sta += j * f[j];
        ++count;
    }
    return (count * sta - st * sa) / (count * stt - st * st);
}

}  // namespace

class TestTimeWarp : public QObject {
    Q_OBJECT

private slots:
    void identicalRangesGiveDiagonal_data();
    void identicalRangesGiveDiagonal();
    void recoversTimeScale_data();
    void recoversTimeScale();
    void twoWalks_data();
    void twoWalks();
    void bandRespected_data();
    void bandRespected();
    void threadsAgree();
    void degenerateInput();
};

void TestTimeWarp::identicalRangesGiveDiagonal_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");
    QTest::addColumn<int>("band");
    QTest::newRow("walk, no band") << "walk_cmu_05_01.bvh" << 1 << 400 << -1;
    QTest::newRow("walk, band 10") << "walk_cmu_05_01.bvh" << 1 << 400 << 10;
    QTest::newRow("walk, band 0") << "walk_cmu_05_01.bvh" << 1 << 400 << 0;
    QTest::newRow("gesture, iClone rig") << "armgesture_cmu_02_10_iclone.bvh" << 100 << 500 << -1;
    QTest::newRow("run-leap, MakeHuman rig") << "runleap_cmu_49_04_makehuman.bvh" << 0 << 251 << -1;
}

void TestTimeWarp::identicalRangesGiveDiagonal()
{
    QFETCH(QString, clip);
    QFETCH(int, first);
    QFETCH(int, last);
    QFETCH(int, band);
    const Motion& motion = ::clip(clip.toStdString());
    TimeWarpOptions options;
    options.band = band;
    const TimeWarpResult r = TimeWarp::align(motion, first, last, motion, first, last, options);
    const int n = last - first + 1;
    checkContract(r, n, n);
    QCOMPARE(int(r.path.size()), n);
    for (int k = 0; k < n; ++k)
        QCOMPARE(r.path[k], std::make_pair(k, k));
    QCOMPARE(r.cost, 0.0);
    for (int k = 0; k < n; ++k) {
        QVERIFY(std::abs(r.aTimeOfB[k] - k) < 1e-9);
        QVERIFY(std::abs(r.bTimeOfA[k] - k) < 1e-9);
    }
}

void TestTimeWarp::recoversTimeScale_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");
    QTest::addColumn<double>("factor");
    QTest::addColumn<int>("band");
    QTest::newRow("walk slowed 1.5x") << "walk_cmu_05_01.bvh" << 100 << 400 << 1.5 << -1;
    QTest::newRow("walk slowed 1.5x, band 20") << "walk_cmu_05_01.bvh" << 100 << 400 << 1.5 << 20;
    QTest::newRow("walk sped up 0.7x") << "walk_cmu_05_01.bvh" << 100 << 400 << 0.7 << -1;
    QTest::newRow("gesture slowed 1.5x") << "armgesture_cmu_02_10_iclone.bvh" << 20 << 600 << 1.5 << -1;
    QTest::newRow("basketball slowed 2x") << "long_basketball_cmu_06_13.bvh" << 1000 << 1600 << 2.0 << 40;
}

void TestTimeWarp::recoversTimeScale()
{
    QFETCH(QString, clip);
    QFETCH(int, first);
    QFETCH(int, last);
    QFETCH(double, factor);
    QFETCH(int, band);
    const Motion& motion = ::clip(clip.toStdString());
    const Motion slow = slowedDown(motion, first, last, factor);
    TimeWarpOptions options;
    options.band = band;
    const TimeWarpResult r = TimeWarp::align(motion, first, last, slow, 0, slow.frameCount() - 1, options);
    const int n = last - first + 1, m = slow.frameCount();
    checkContract(r, n, m);

    // Frame j of the slowed copy shows A's frame j * (n-1)/(m-1).
    const double expected = double(n - 1) / (m - 1);
    const double slope = middleSlope(r.aTimeOfB);
    QVERIFY2(std::abs(slope / expected - 1.0) < 0.02, qPrintable(QString("slope %1, expected %2").arg(slope).arg(expected)));
    double worst = 0.0;
    for (int j = m / 10; j < m - m / 10; ++j)
        worst = std::max(worst, std::abs(r.aTimeOfB[j] - j * expected));
    QVERIFY2(worst < 3.0, qPrintable(QString("worst deviation %1 frames").arg(worst)));
}

void TestTimeWarp::twoWalks_data()
{
    QTest::addColumn<QString>("clipA");
    QTest::addColumn<int>("firstA");
    QTest::addColumn<int>("lastA");
    QTest::addColumn<QString>("clipB");
    QTest::addColumn<int>("firstB");
    QTest::addColumn<int>("lastB");
    QTest::addColumn<double>("maxOffDiagonal");  // fraction of the length

    // Two gait cycles of the same walk (left foot highest at 66, 210, 354).
    QTest::newRow("two cycles of one walk") << "walk_cmu_05_01.bvh" << 66 << 210 << "walk_cmu_05_01.bvh" << 210 << 354
                                            << 0.15;
    // Different rigs (CMU names vs 3ds Max names): the 131_01 walk is
    // stylised and walks over frames ~510..780, left foot up at ~520 and ~656.
    QTest::newRow("one cycle each, two rigs")
        << "walk_cmu_05_01.bvh" << 210 << 354 << "walk_cmu_131_01_3dsmax.bvh" << 520 << 656 << 0.25;
    QTest::newRow("whole walks, two rigs")
        << "walk_cmu_05_01.bvh" << 1 << 598 << "walk_cmu_131_01_3dsmax.bvh" << 0 << 993 << 1.0;
}

void TestTimeWarp::twoWalks()
{
    QFETCH(QString, clipA);
    QFETCH(int, firstA);
    QFETCH(int, lastA);
    QFETCH(QString, clipB);
    QFETCH(int, firstB);
    QFETCH(int, lastB);
    QFETCH(double, maxOffDiagonal);
    const Motion& a = clip(clipA.toStdString());
    const Motion& b = clip(clipB.toStdString());
    const TimeWarpResult r = TimeWarp::align(a, firstA, lastA, b, firstB, lastB);
    const int n = lastA - firstA + 1, m = lastB - firstB + 1;
    checkContract(r, n, m);
    double worst = 0.0;
    for (int j = 0; j < m; ++j)
        worst = std::max(worst, std::abs(r.aTimeOfB[j] - j * double(n - 1) / (m - 1)));
    QVERIFY2(worst <= maxOffDiagonal * n, qPrintable(QString("%1 frames off the diagonal").arg(worst)));

    // The alignment is as good as the features are comparable across rigs: a
    // walk cycle matches another walk better than a washing gesture.
    const Motion& gesture = clip("armgesture_cmu_02_10_iclone.bvh");
    const TimeWarpResult other = TimeWarp::align(a, firstA, lastA, gesture, 100, 100 + m - 1);
    QVERIFY2(r.meanCost < other.meanCost, qPrintable(QString("%1 vs %2").arg(r.meanCost).arg(other.meanCost)));
}

void TestTimeWarp::bandRespected_data()
{
    QTest::addColumn<int>("lastB");
    QTest::addColumn<int>("band");
    // A is walk frames 1..400; B is another range of the same walk.
    QTest::newRow("equal lengths, band 5") << 544 << 5;
    QTest::newRow("equal lengths, band 30") << 544 << 30;
    QTest::newRow("B longer, band 10") << 598 << 10;
    QTest::newRow("B shorter, band 10") << 400 << 10;
    QTest::newRow("band 0, unequal") << 500 << 0;
}

void TestTimeWarp::bandRespected()
{
    QFETCH(int, lastB);
    QFETCH(int, band);
    const Motion& walk = clip("walk_cmu_05_01.bvh");
    const std::vector<PoseFeatureVector> features = PoseFeatures::compute(walk);
    const std::span<const PoseFeatureVector> a = std::span(features).subspan(1, 400);
    const std::span<const PoseFeatureVector> b = std::span(features).subspan(145, lastB - 145 + 1);
    TimeWarpOptions options;
    options.band = band;
    const TimeWarpResult banded = TimeWarp::align(a, b, options);
    const TimeWarpResult free = TimeWarp::align(a, b);
    const int n = int(a.size()), m = int(b.size());
    checkContract(banded, n, m);
    checkContract(free, n, m);
    QCOMPARE(banded.band, band);
    QCOMPARE(free.band, -1);

    // Every cell within the band around the scaled diagonal (one more column
    // where rounding or a steep diagonal widens a row).
    const double slope = double(m - 1) / (n - 1);
    const double allowed = std::max(double(band), (slope - 1.0) / 2.0) + 1.0;
    for (auto [i, j] : banded.path)
        QVERIFY2(std::abs(j - i * slope) <= allowed, qPrintable(QString("cell %1,%2").arg(i).arg(j)));
    // Constraining the path can only cost more.
    QVERIFY(banded.cost >= free.cost * (1.0 - 1e-5));
    if (band == 0 && n == m) {
        for (int k = 0; k < n; ++k)
            QCOMPARE(banded.path[k], std::make_pair(k, k));
    }
}

void TestTimeWarp::threadsAgree()
{
    // Without a band a large problem splits its columns over two threads; a
    // band as wide as the matrix is the same problem on one thread. The
    // arithmetic is the same, so the results are identical to the bit.
    const Motion& walk = clip("walk_cmu_05_01.bvh");
    const std::vector<PoseFeatureVector> features = PoseFeatures::compute(walk);
    const std::span<const PoseFeatureVector> a = std::span(features).subspan(1, 560);
    const std::span<const PoseFeatureVector> b = std::span(features).subspan(40, 540);
    const TimeWarpResult split = TimeWarp::align(a, b);
    TimeWarpOptions wide;
    wide.band = int(b.size()) - 1;  // covers every cell, yet is a band
    const TimeWarpResult single = TimeWarp::align(a, b, wide);
    checkContract(split, int(a.size()), int(b.size()));
    QCOMPARE(single.band, int(b.size()) - 1);
    QCOMPARE(split.cost, single.cost);
    QVERIFY(split.path == single.path);
    QVERIFY(split.aTimeOfB == single.aTimeOfB);
}

void TestTimeWarp::degenerateInput()
{
    const Motion& walk = clip("walk_cmu_05_01.bvh");
    const std::vector<PoseFeatureVector> features = PoseFeatures::compute(walk);
    const std::span<const PoseFeatureVector> all(features);

    QVERIFY(TimeWarp::align(all.subspan(0, 0), all.subspan(0, 10)).empty());
    QVERIFY(TimeWarp::align(all.subspan(0, 10), {}).empty());
    QVERIFY(TimeWarp::align(Motion(), 0, 10, walk, 0, 10).empty());

    // One frame against many, and many against one.
    TimeWarpResult r = TimeWarp::align(all.subspan(100, 1), all.subspan(100, 50));
    checkContract(r, 1, 50);
    QCOMPARE(int(r.path.size()), 50);
    r = TimeWarp::align(all.subspan(100, 50), all.subspan(100, 1));
    checkContract(r, 50, 1);
    QCOMPARE(r.aTimeOfB.front(), 24.5);
    r = TimeWarp::align(all.subspan(7, 1), all.subspan(9, 1));
    checkContract(r, 1, 1);

    // Non-finite features count as zero: still a finite, valid alignment.
    std::vector<PoseFeatureVector> broken(features.begin() + 10, features.begin() + 60);
    broken[5][3] = std::nan("");
    broken[20][0] = INFINITY;
    r = TimeWarp::align(broken, all.subspan(10, 70));
    checkContract(r, 50, 70);

    // Reversed and out-of-range frame ranges are swapped and clamped.
    r = TimeWarp::align(walk, 120, 20, walk, -5, 80);
    checkContract(r, 101, 81);

    // Odd options: a huge band is no band, NaN smoothing is no smoothing.
    TimeWarpOptions odd;
    odd.band = 1 << 30;
    odd.smoothing = std::nan("");
    r = TimeWarp::align(all.subspan(1, 200), all.subspan(150, 180), odd);
    checkContract(r, 200, 180);

    QCOMPARE(TimeWarp::evaluate({}, 3.0), 0.0);
    const std::vector<double> f = {0.0, 2.0, 3.0};
    QCOMPARE(TimeWarp::evaluate(f, 0.5), 1.0);
    QCOMPARE(TimeWarp::evaluate(f, -4.0), 0.0);
    QCOMPARE(TimeWarp::evaluate(f, 9.0), 3.0);
    QCOMPARE(TimeWarp::evaluate(f, std::nan("")), 0.0);
}

QTEST_APPLESS_MAIN(TestTimeWarp)
#include "test_timewarp.moc"
