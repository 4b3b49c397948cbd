#include "testdata.h"

#include <analysis/keyposeextractor.h>
#include <analysis/posedistance.h>
#include <analysis/posefeatures.h>
#include <analysis/reconstruction.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace kinema;

Q_DECLARE_METATYPE(KeyPoseMethod)

namespace {

constexpr KeyPoseMethod kMethods[] = {KeyPoseMethod::Features, KeyPoseMethod::Simplify, KeyPoseMethod::Cluster};

KeyPoseOptions withTarget(KeyPoseTarget target)
{
    KeyPoseOptions options;
    options.target = target;
    return options;
}

// Sorted, unique, in range, first and last frame included.
bool wellFormed(const std::vector<int>& keys, int frames)
{
    if (frames == 0)
        return keys.empty();
    if (keys.empty() || keys.front() != 0 || keys.back() != frames - 1)
        return false;
    for (size_t i = 1; i < keys.size(); ++i)
        if (keys[i] <= keys[i - 1])
            return false;
    return true;
}

Motion loadSlice(const char* clip, int first, int count)
{
    return test::loadClip(clip).slice(first, count);
}

}  // namespace

class TestKeyPoseExtractor : public QObject {
    Q_OBJECT

private slots:
    void methodNames();
    void countForRatio_data();
    void countForRatio();
    void evenlySpaced();
    void contract_data();
    void contract();
    void tinyClips_data();
    void tinyClips();
    void toleranceHonoured_data();
    void toleranceHonoured();
    void progressAndCancel_data();
    void progressAndCancel();
    void simplifyNotWorseThanEven_data();
    void simplifyNotWorseThanEven();
    void simplifyNearOptimum_data();
    void simplifyNearOptimum();
    void optimalMatchesBruteForce();
    void optimalWidensABindingWindow();
    void featuresFollowFeatureExtrema();
    void clusterFindsRepeatedPoses();
};

void TestKeyPoseExtractor::methodNames()
{
    for (KeyPoseMethod m : kMethods)
        QCOMPARE(KeyPoseExtractor::methodFromName(KeyPoseExtractor::methodName(m)), std::optional(m));
    QCOMPARE(KeyPoseExtractor::methodFromName("uniform"), std::nullopt);
    QCOMPARE(KeyPoseExtractor::methodFromName(""), std::nullopt);
}

void TestKeyPoseExtractor::countForRatio_data()
{
    QTest::addColumn<int>("frames");
    QTest::addColumn<double>("ratio");
    QTest::addColumn<int>("expected");
    QTest::newRow("5% of 599") << 599 << 0.05 << 30;  // 29.95 rounds up
    QTest::newRow("10% of 86") << 86 << 0.10 << 9;    // 8.6
    QTest::newRow("5% of 86") << 86 << 0.05 << 4;     // 4.3
    QTest::newRow("floor of two") << 20 << 0.01 << 2;
    QTest::newRow("all") << 20 << 1.0 << 20;
    QTest::newRow("more than all") << 20 << 3.0 << 20;
    QTest::newRow("negative") << 20 << -1.0 << 2;
    QTest::newRow("nan") << 20 << double(NAN) << 2;
    QTest::newRow("one frame") << 1 << 0.5 << 1;
    QTest::newRow("empty") << 0 << 0.5 << 0;
}

void TestKeyPoseExtractor::countForRatio()
{
    QFETCH(int, frames);
    QFETCH(double, ratio);
    QFETCH(int, expected);
    QCOMPARE(KeyPoseExtractor::countForRatio(frames, ratio), expected);
}

void TestKeyPoseExtractor::evenlySpaced()
{
    QCOMPARE(KeyPoseExtractor::evenlySpaced(11, 3), (std::vector<int>{0, 5, 10}));
    QCOMPARE(KeyPoseExtractor::evenlySpaced(10, 4), (std::vector<int>{0, 3, 6, 9}));
    QCOMPARE(KeyPoseExtractor::evenlySpaced(5, 9), (std::vector<int>{0, 1, 2, 3, 4}));
    QCOMPARE(KeyPoseExtractor::evenlySpaced(1, 3), (std::vector<int>{0}));
    QVERIFY(KeyPoseExtractor::evenlySpaced(0, 3).empty());
    for (int n : {2, 7, 599, 4906})
        for (int k : {2, 3, 30, 245})
            QVERIFY(wellFormed(KeyPoseExtractor::evenlySpaced(n, k), n));
}

void TestKeyPoseExtractor::contract_data()
{
    QTest::addColumn<KeyPoseMethod>("method");
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("count");
    QTest::addColumn<int>("keys");  // requested count; -1: 7% ratio
    const struct {
        const char* clip;
        int first, count;
    } clips[] = {{"walk_cmu_05_01.bvh", 0, 599},
                 {"run_cmu_02_03_iclone.bvh", 0, 86},
                 {"runleap_cmu_49_04_makehuman.bvh", 0, 252},
                 {"walk_cmu_131_01_3dsmax.bvh", 200, 300}};
    for (KeyPoseMethod m : kMethods)
        for (const auto& c : clips)
            for (int keys : {2, 3, 17, -1})
                QTest::newRow(
                    qPrintable(QString("%1 %2 %3").arg(KeyPoseExtractor::methodName(m).data(), c.clip).arg(keys)))
                    << m << QString(c.clip) << c.first << c.count << keys;
}

void TestKeyPoseExtractor::contract()
{
    QFETCH(KeyPoseMethod, method);
    QFETCH(QString, clip);
    QFETCH(int, first);
    QFETCH(int, count);
    QFETCH(int, keys);
    const Motion motion = loadSlice(clip.toUtf8().constData(), first, count);
    const int frames = motion.frameCount();
    const KeyPoseTarget target = keys > 0 ? KeyPoseTarget::count(keys) : KeyPoseTarget::ratio(0.07);
    const int expected = keys > 0 ? std::min(keys, frames) : KeyPoseExtractor::countForRatio(frames, 0.07);
    const std::vector<int> result = KeyPoseExtractor::extract(motion, method, withTarget(target));
    QVERIFY(wellFormed(result, frames));
    QCOMPARE(int(result.size()), expected);
    // Deterministic: the same call gives the same frames.
    QCOMPARE(KeyPoseExtractor::extract(motion, method, withTarget(target)), result);
    // The seed's hierarchy weights (simplify and cluster read them) keep the contract.
    KeyPoseOptions weighted = withTarget(target);
    weighted.pointWeights = PoseDistance::hierarchyWeights(motion.skeleton());
    const std::vector<int> other = KeyPoseExtractor::extract(motion, method, weighted);
    QVERIFY(wellFormed(other, frames));
    QCOMPARE(int(other.size()), expected);
}

void TestKeyPoseExtractor::tinyClips_data()
{
    QTest::addColumn<KeyPoseMethod>("method");
    QTest::addColumn<int>("frames");
    for (KeyPoseMethod m : kMethods)
        for (int n : {0, 1, 2, 3, 4})
            QTest::newRow(qPrintable(QString("%1 %2 frames").arg(KeyPoseExtractor::methodName(m).data()).arg(n)))
                << m << n;
}

void TestKeyPoseExtractor::tinyClips()
{
    QFETCH(KeyPoseMethod, method);
    QFETCH(int, frames);
    const Motion motion = loadSlice("dance_cmu_05_02.bvh", 300, frames);
    for (KeyPoseTarget target :
         {KeyPoseTarget::count(3), KeyPoseTarget::count(0), KeyPoseTarget::ratio(0.5), KeyPoseTarget::tolerance(1.0),
          KeyPoseTarget::tolerance(-3.0), KeyPoseTarget::count(1000000)}) {
        const std::vector<int> keys = KeyPoseExtractor::extract(motion, method, withTarget(target));
        QVERIFY(wellFormed(keys, frames));
        if (target.kind == KeyPoseTarget::Kind::Count)
            QCOMPARE(int(keys.size()), std::min(frames, std::max(int(target.value), 2)));
    }
}

void TestKeyPoseExtractor::toleranceHonoured_data()
{
    QTest::addColumn<KeyPoseMethod>("method");
    QTest::addColumn<double>("tolerance");
    for (KeyPoseMethod m : kMethods)
        for (double t : {1.0, 3.0, 8.0})
            QTest::newRow(qPrintable(QString("%1 %2%").arg(KeyPoseExtractor::methodName(m).data()).arg(t))) << m << t;
}

void TestKeyPoseExtractor::toleranceHonoured()
{
    QFETCH(KeyPoseMethod, method);
    QFETCH(double, tolerance);
    const Motion motion = loadSlice("walk_cmu_05_01.bvh", 1, 240);
    const std::vector<int> keys =
        KeyPoseExtractor::extract(motion, method, withTarget(KeyPoseTarget::tolerance(tolerance)));
    QVERIFY(wellFormed(keys, motion.frameCount()));
    const ReconstructionError e = Reconstruction::evaluate(motion, keys);
    QVERIFY2(e.max <= tolerance, qPrintable(QString("max %1").arg(e.max)));
    // Not the trivial answer: a walk at 120 fps needs fewer frames, and far
    // fewer for the method that optimises the rebuild.
    const int limit = method == KeyPoseMethod::Simplify ? motion.frameCount() / 3 : motion.frameCount() - 1;
    QVERIFY2(int(keys.size()) < limit, qPrintable(QString::number(keys.size())));
    // The bisection stops at a count whose predecessor failed.
    if (keys.size() > 2) {
        const auto fewer =
            KeyPoseExtractor::extract(motion, method, withTarget(KeyPoseTarget::count(int(keys.size()) - 1)));
        QVERIFY(Reconstruction::evaluate(motion, fewer).max > tolerance);
    }
}

void TestKeyPoseExtractor::progressAndCancel_data()
{
    QTest::addColumn<KeyPoseMethod>("method");
    QTest::addColumn<bool>("tolerance");
    for (KeyPoseMethod m : kMethods)
        for (bool t : {false, true})
            QTest::newRow(
                qPrintable(QString("%1%2").arg(KeyPoseExtractor::methodName(m).data(), t ? " tolerance" : "")))
                << m << t;
}

void TestKeyPoseExtractor::progressAndCancel()
{
    QFETCH(KeyPoseMethod, method);
    QFETCH(bool, tolerance);
    const Motion motion = loadSlice("jump_cmu_01_01.bvh", 0, 600);
    KeyPoseOptions options = withTarget(tolerance ? KeyPoseTarget::tolerance(2.0) : KeyPoseTarget::ratio(0.05));
    std::vector<double> seen;
    options.progress = [&](double f) {
        seen.push_back(f);
        return true;
    };
    const std::vector<int> keys = KeyPoseExtractor::extract(motion, method, options);
    QVERIFY(wellFormed(keys, motion.frameCount()));
    QVERIFY(!seen.empty());
    QCOMPARE(seen.back(), 1.0);
    for (size_t i = 0; i < seen.size(); ++i) {
        QVERIFY(seen[i] >= 0.0 && seen[i] <= 1.0);
        if (i > 0)
            QVERIFY(seen[i] >= seen[i - 1]);
    }
    int calls = 0;
    options.progress = [&](double) { return ++calls < 2; };
    QVERIFY(KeyPoseExtractor::extract(motion, method, options).empty());
    QCOMPARE(calls, 2);  // nothing more is reported once cancelled
}

void TestKeyPoseExtractor::simplifyNotWorseThanEven_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<double>("ratio");
    for (const char* clip : test::kAllClips)
        QTest::newRow(clip) << QString(clip) << 0.05;
    // The short run, where evenly spaced frames are nearly optimal already and
    // the search alone ends worse in max or mean: the guard's repair and merge.
    for (double ratio : {0.08, 0.2, 0.3})
        QTest::newRow(qPrintable(QString("run at %1").arg(ratio))) << QString("run_cmu_02_03_iclone.bvh") << ratio;
}

void TestKeyPoseExtractor::simplifyNotWorseThanEven()
{
    // The project's guarantee: never worse than evenly spaced frames of the
    // same count, neither in mean nor in max error.
    QFETCH(QString, clip);
    QFETCH(double, ratio);
    const Motion motion = test::loadClip(clip.toUtf8().constData());
    const int count = KeyPoseExtractor::countForRatio(motion.frameCount(), ratio);
    const Reconstruction reconstruction(motion);
    const std::vector<int> keys = KeyPoseExtractor::simplify(motion, withTarget(KeyPoseTarget::count(count)));
    QCOMPARE(int(keys.size()), count);
    const ReconstructionError simplified = reconstruction.error(keys);
    const ReconstructionError even = reconstruction.error(KeyPoseExtractor::evenlySpaced(motion.frameCount(), count));
    qInfo("%s: simplify %.3f / %.3f, even %.3f / %.3f", qPrintable(clip), simplified.mean, simplified.max, even.mean,
          even.max);
    QVERIFY(simplified.mean <= even.mean);
    QVERIFY(simplified.max <= even.max);
    // And clearly better in mean on every shipped clip at 5%.
    if (ratio == 0.05)
        QVERIFY(simplified.mean < 0.95 * even.mean);
}

void TestKeyPoseExtractor::simplifyNearOptimum_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("count");
    // Short ranges: the optimum's cost table is frames x window^2 rebuilt frames.
    QTest::newRow("walk, T-pose start") << QString("walk_cmu_05_01.bvh") << 0 << 160;
    QTest::newRow("dance") << QString("dance_cmu_05_02.bvh") << 400 << 160;
    QTest::newRow("iclone run") << QString("run_cmu_02_03_iclone.bvh") << 0 << 86;
}

void TestKeyPoseExtractor::simplifyNearOptimum()
{
    // Within 10% of the exact dynamic-programming optimum of the same count.
    QFETCH(QString, clip);
    QFETCH(int, first);
    QFETCH(int, count);
    const Motion motion = loadSlice(clip.toUtf8().constData(), first, count);
    const int keys = KeyPoseExtractor::countForRatio(motion.frameCount(), 0.05);
    const Reconstruction reconstruction(motion);
    const KeyPoseExtractor::Optimum optimum = KeyPoseExtractor::optimal(motion, keys);
    QVERIFY(wellFormed(optimum.frames, motion.frameCount()));
    QCOMPARE(int(optimum.frames.size()), keys);
    QVERIFY(2 * optimum.largestGap <= optimum.window || optimum.window == motion.frameCount() - 1);
    const ReconstructionError best = reconstruction.error(optimum.frames);
    const double expectedMean = optimum.totalCost * reconstruction.percentPerUnit() /
                                (double(motion.frameCount()) * reconstruction.pointCount());
    QVERIFY(std::abs(best.mean - expectedMean) <= 1e-9 * best.mean);
    const ReconstructionError simplified =
        reconstruction.error(KeyPoseExtractor::simplify(motion, withTarget(KeyPoseTarget::count(keys))));
    const ReconstructionError even = reconstruction.error(KeyPoseExtractor::evenlySpaced(motion.frameCount(), keys));
    qInfo("%s: simplify %.4f, optimum %.4f (%.3f x), even %.4f", qPrintable(clip), simplified.mean, best.mean,
          simplified.mean / best.mean, even.mean);
    QVERIFY(best.mean <= simplified.mean * (1.0 + 1e-12));
    QVERIFY(best.mean <= even.mean * (1.0 + 1e-12));
    QVERIFY(simplified.mean <= 1.10 * best.mean);
}

void TestKeyPoseExtractor::optimalMatchesBruteForce()
{
    const Motion motion = loadSlice("armgesture_cmu_02_10_iclone.bvh", 300, 16);
    const Reconstruction reconstruction(motion);
    const int n = motion.frameCount();
    double bestMean = INFINITY;
    for (int a = 1; a < n - 1; ++a)
        for (int b = a + 1; b < n - 1; ++b)
            bestMean = std::min(bestMean, reconstruction.error(std::vector<int>{0, a, b, n - 1}).mean);
    const auto optimum = KeyPoseExtractor::optimal(motion, 4, n);
    QCOMPARE(int(optimum.frames.size()), 4);
    QVERIFY(std::abs(reconstruction.error(optimum.frames).mean - bestMean) <= 1e-12 * bestMean);
    // Everything is a key: nothing to choose.
    QCOMPARE(KeyPoseExtractor::optimal(motion, 99).frames.size(), size_t(n));
}

void TestKeyPoseExtractor::optimalWidensABindingWindow()
{
    // Few keys, a window far below the even gap: the bound would bind, so it widens.
    const Motion motion = loadSlice("walk_cmu_05_01.bvh", 10, 60);
    const auto optimum = KeyPoseExtractor::optimal(motion, 3, 4);
    QVERIFY(optimum.window > 4);
    QVERIFY(2 * optimum.largestGap <= optimum.window || optimum.window == motion.frameCount() - 1);
    const auto wide = KeyPoseExtractor::optimal(motion, 3, motion.frameCount());
    QCOMPARE(optimum.frames, wide.frames);
}

void TestKeyPoseExtractor::featuresFollowFeatureExtrema()
{
    // Key poses where the features change distinctly, their turning points:
    // each stride's widest foot spread (a crest of the foot-foot distance, the
    // contact pose) is a key, and the 17 feature curves drawn through the keys
    // follow the real ones better than through evenly spaced frames.
    const Motion motion = loadSlice("walk_cmu_05_01.bvh", 1, 598);
    const auto features = PoseFeatures::compute(motion);
    const std::vector<int> keys = KeyPoseExtractor::features(motion, withTarget(KeyPoseTarget::ratio(0.05)));
    int crests = 0;
    for (int f = 20; f + 20 < motion.frameCount(); ++f) {
        bool crest = true;
        for (int d = -20; d <= 20 && crest; ++d)
            crest = features[f][1] >= features[f + d][1];
        if (!crest)
            continue;
        ++crests;
        const int nearest = *std::min_element(keys.begin(), keys.end(),
                                              [f](int a, int b) { return std::abs(a - f) < std::abs(b - f); });
        QVERIFY2(std::abs(nearest - f) <= 2, qPrintable(QString("crest %1, nearest key %2").arg(f).arg(nearest)));
    }
    QVERIFY(crests >= 6);  // 5 s of walking
    const std::vector<int> even = KeyPoseExtractor::evenlySpaced(motion.frameCount(), int(keys.size()));
    auto polylineError = [&](const std::vector<int>& k) {
        double sum = 0.0;
        for (size_t s = 0; s + 1 < k.size(); ++s)
            for (int f = k[s] + 1; f < k[s + 1]; ++f) {
                const double t = double(f - k[s]) / (k[s + 1] - k[s]);
                for (int i = 0; i < kPoseFeatureCount; ++i)
                    sum += std::pow((1 - t) * features[k[s]][i] + t * features[k[s + 1]][i] - features[f][i], 2);
            }
        return sum;
    };
    QVERIFY2(polylineError(keys) < 0.8 * polylineError(even),
             qPrintable(QString("%1 vs %2").arg(polylineError(keys)).arg(polylineError(even))));
}

void TestKeyPoseExtractor::clusterFindsRepeatedPoses()
{
    // Three holds: pose A, pose B, pose A again. With first, last and two
    // clusters, the two medoids are one A frame and one B frame.
    Motion source = test::loadClip("dance_cmu_05_02.bvh");
    Motion motion(source.skeleton(), 150, source.frameTime());
    for (int f = 0; f < 150; ++f)
        motion.setPose(f, source.pose(f >= 50 && f < 100 ? 700 : 300));
    // A little variation within each hold so the medoid is well defined.
    for (int f = 0; f < 150; ++f)
        motion.rotation(f, 0) = motion.rotation(f, 0) *
                                Eigen::Quaterniond(Eigen::AngleAxisd(0.002 * std::sin(f), Eigen::Vector3d::UnitY()));
    const std::vector<int> keys = KeyPoseExtractor::cluster(motion, withTarget(KeyPoseTarget::count(4)));
    QCOMPARE(int(keys.size()), 4);
    QVERIFY(wellFormed(keys, 150));
    const bool middleIsB = keys[1] >= 50 && keys[1] < 100;
    const bool secondIsB = keys[2] >= 50 && keys[2] < 100;
    QVERIFY2(middleIsB != secondIsB, qPrintable(QString("%1 %2").arg(keys[1]).arg(keys[2])));
}

QTEST_APPLESS_MAIN(TestKeyPoseExtractor)
#include "test_keyposeextractor.moc"
