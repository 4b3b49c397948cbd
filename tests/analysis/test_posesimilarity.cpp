#include <analysis/posefeatures.h>
#include <analysis/posesimilarity.h>

#include "testdata.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>

using namespace kinema;

Q_DECLARE_METATYPE(kinema::PoseFeatureVector)

namespace {

// Gait cycle of walk_cmu_05_01 in frames (see test_periodicity: the left foot
// lifts highest at frames 66, 210, 354, 498).
constexpr int kWalkCycle = 144;

struct ClipData {
    Motion motion;
    std::vector<PoseFeatureVector> features;
};

const ClipData& clip(const std::string& name)
{
    static std::map<std::string, ClipData> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        ClipData data{test::loadClip(name.c_str()), {}};
        data.features = PoseFeatures::compute(data.motion);
        it = cache.emplace(name, std::move(data)).first;
    }
    return it->second;
}

PoseFeatureVector vectorOf(std::initializer_list<double> head, double fill = 0.0)
{
    PoseFeatureVector v;
    v.fill(fill);
    std::copy(head.begin(), head.end(), v.begin());
    return v;
}

PoseFeatureVector ramp(double scale, double offset)
{
    PoseFeatureVector v;
    for (int i = 0; i < kPoseFeatureCount; ++i)
        v[i] = offset + scale * std::sin(1.3 * i + 0.2);
    return v;
}

// Distance from `frame` to the nearest frame `reference + k * period`.
int phaseDistance(int frame, int reference, int period)
{
    const int d = ((frame - reference) % period + period) % period;
    return std::min(d, period - d);
}

std::vector<int> everyNth(int first, int last, int step)
{
    std::vector<int> out;
    for (int f = first; f <= last; f += step)
        out.push_back(f);
    return out;
}

}  // namespace

class TestPoseSimilarity : public QObject {
    Q_OBJECT

private slots:
    void knownCorrelations_data();
    void knownCorrelations();
    void identicalPosesGiveOne_data();
    void identicalPosesGiveOne();
    void symmetricAndBounded_data();
    void symmetricAndBounded();
    void standardizationDiscriminates();
    void similarKeyPosesRecurWithGaitPeriod_data();
    void similarKeyPosesRecurWithGaitPeriod();
    void selfAndBadInput();
};

void TestPoseSimilarity::knownCorrelations_data()
{
    QTest::addColumn<PoseFeatureVector>("a");
    QTest::addColumn<PoseFeatureVector>("b");
    QTest::addColumn<double>("expected");

    const PoseFeatureVector base = ramp(1.0, 0.5);
    QTest::newRow("same") << base << base << 1.0;
    QTest::newRow("positive affine copy") << base << ramp(2.5, -3.0) << 1.0;
    QTest::newRow("negated") << base << ramp(-1.0, 7.0) << -1.0;
    // Two indicator vectors on disjoint features: r = -1/16 for 17 features.
    QTest::newRow("disjoint indicators") << vectorOf({1.0}) << vectorOf({0.0, 1.0}) << -1.0 / 16.0;
    // Degenerate vectors: defined results, never NaN.
    QTest::newRow("both zero") << vectorOf({}) << vectorOf({}) << 1.0;
    QTest::newRow("equal constants") << vectorOf({}, 0.3) << vectorOf({}, 0.3) << 1.0;
    QTest::newRow("different constants") << vectorOf({}, 0.3) << vectorOf({}, 0.4) << 0.0;
    QTest::newRow("constant vs profile") << vectorOf({}, 0.3) << base << 0.0;
    QTest::newRow("profile vs zero") << base << vectorOf({}) << 0.0;
    QTest::newRow("NaN feature") << vectorOf({std::nan(""), 1.0}) << base << 0.0;
    QTest::newRow("infinite feature") << base << vectorOf({INFINITY, 1.0}) << 0.0;
    // Values so large that the squared deviations overflow.
    QTest::newRow("huge values") << ramp(1e200, 0.0) << ramp(3e200, 1e200) << 1.0;
    QTest::newRow("tiny values") << ramp(1e-200, 0.0) << ramp(-1e-300, 0.0) << -1.0;
}

void TestPoseSimilarity::knownCorrelations()
{
    QFETCH(PoseFeatureVector, a);
    QFETCH(PoseFeatureVector, b);
    QFETCH(double, expected);
    const double s = PoseSimilarity::correlation(a, b);
    QVERIFY(std::isfinite(s));
    QVERIFY2(std::abs(s - expected) < 1e-12, qPrintable(QString("s = %1").arg(s, 0, 'g', 17)));
    QCOMPARE(PoseSimilarity::correlation(b, a), s);
}

void TestPoseSimilarity::identicalPosesGiveOne_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("frame");
    QTest::newRow("walk, CMU rig") << "walk_cmu_05_01.bvh" << 100;
    QTest::newRow("walk, 3ds Max rig") << "walk_cmu_131_01_3dsmax.bvh" << 500;
    QTest::newRow("gesture, iClone rig") << "armgesture_cmu_02_10_iclone.bvh" << 300;
    QTest::newRow("run, iClone Z-up rig") << "run_cmu_02_03_iclone.bvh" << 40;
    QTest::newRow("run-leap, MakeHuman rig") << "runleap_cmu_49_04_makehuman.bvh" << 120;
}

void TestPoseSimilarity::identicalPosesGiveOne()
{
    QFETCH(QString, clip);
    QFETCH(int, frame);
    const ClipData& data = ::clip(clip.toStdString());
    QCOMPARE(int(data.features.size()), data.motion.frameCount());
    for (auto normalization : {PoseSimilarity::Normalization::None, PoseSimilarity::Normalization::Standardize}) {
        const PoseSimilarity similarity(data.features, normalization);
        QCOMPARE(similarity.frameCount(), data.motion.frameCount());
        QVERIFY(std::abs(similarity.similarity(frame, frame) - 1.0) < 1e-12);
        // A bit-identical copy of the pose elsewhere is just as similar.
        QVERIFY(std::abs(PoseSimilarity::correlation(similarity.features(frame), similarity.features(frame)) - 1.0) <
                1e-12);
    }
}

void TestPoseSimilarity::symmetricAndBounded_data()
{
    QTest::addColumn<QString>("clip");
    for (const char* name : test::kAllClips)
        QTest::newRow(name) << name;
}

void TestPoseSimilarity::symmetricAndBounded()
{
    QFETCH(QString, clip);
    const ClipData& data = ::clip(clip.toStdString());
    const int frames = data.motion.frameCount();
    QVERIFY(frames > 1);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> pick(0, frames - 1);
    for (auto normalization : {PoseSimilarity::Normalization::None, PoseSimilarity::Normalization::Standardize}) {
        const PoseSimilarity similarity(data.features, normalization);
        for (int k = 0; k < 300; ++k) {
            const int a = pick(random), b = pick(random);
            const double ab = similarity.similarity(a, b);
            QVERIFY(std::isfinite(ab));
            QVERIFY(ab >= -1.0 && ab <= 1.0);
            QCOMPARE(similarity.similarity(b, a), ab);
        }
        // Standardised features are finite, with zero mean per feature.
        if (normalization == PoseSimilarity::Normalization::Standardize) {
            for (int f = 0; f < kPoseFeatureCount; ++f) {
                double sum = 0.0;
                for (int t = 0; t < frames; ++t) {
                    QVERIFY(std::isfinite(similarity.features(t)[f]));
                    sum += similarity.features(t)[f];
                }
                QVERIFY(std::abs(sum / frames) < 1e-9);
            }
        }
    }
}

void TestPoseSimilarity::standardizationDiscriminates()
{
    // Eq. 1 on the raw features calls nearly every pair of walking poses
    // similar (the profile "feet low, pelvis high" dominates); standardised
    // features compare deviations from the clip's average pose and separate
    // poses half a cycle apart.
    const ClipData& walk = clip("walk_cmu_05_01.bvh");
    const PoseSimilarity raw(walk.features, PoseSimilarity::Normalization::None);
    const PoseSimilarity standardized(walk.features);
    int pairs = 0, rawSimilar = 0, standardizedSimilar = 0;
    double samePhase = 0.0, halfCycle = 0.0;
    int phaseSamples = 0;
    for (int a = 20; a <= 520; a += 5) {
        for (int b = 20; b <= 520; b += 5) {
            ++pairs;
            rawSimilar += raw.similarity(a, b) >= 0.7;
            standardizedSimilar += standardized.similarity(a, b) >= 0.7;
        }
        if (a + kWalkCycle <= 540) {
            samePhase += standardized.similarity(a, a + kWalkCycle);
            halfCycle += standardized.similarity(a, a + kWalkCycle / 2);
            ++phaseSamples;
        }
    }
    QVERIFY2(rawSimilar > 0.95 * pairs, qPrintable(QString("%1 of %2").arg(rawSimilar).arg(pairs)));
    QVERIFY2(standardizedSimilar < 0.25 * pairs, qPrintable(QString("%1 of %2").arg(standardizedSimilar).arg(pairs)));
    samePhase /= phaseSamples;
    halfCycle /= phaseSamples;
    QVERIFY2(samePhase > 0.7, qPrintable(QString("same phase %1").arg(samePhase)));
    QVERIFY2(halfCycle < 0.0, qPrintable(QString("half a cycle %1").arg(halfCycle)));
}

void TestPoseSimilarity::similarKeyPosesRecurWithGaitPeriod_data()
{
    QTest::addColumn<int>("chosenFrame");
    QTest::addColumn<int>("keyStep");
    // Key poses every few frames (frame 0 is the synthetic T-pose).
    QTest::newRow("left swing, keys every 4") << 66 << 4;
    QTest::newRow("left swing, keys every 6") << 66 << 6;
    QTest::newRow("right swing, keys every 4") << 138 << 4;
    QTest::newRow("left swing, third cycle") << 354 << 4;
}

void TestPoseSimilarity::similarKeyPosesRecurWithGaitPeriod()
{
    QFETCH(int, chosenFrame);
    QFETCH(int, keyStep);
    const ClipData& walk = clip("walk_cmu_05_01.bvh");
    const PoseSimilarity similarity(walk.features);
    const std::vector<int> keys = everyNth(1, walk.motion.frameCount() - 1, keyStep);
    const int chosen = int(std::min_element(keys.begin(), keys.end(),
                                            [&](int a, int b) {
                                                return std::abs(a - chosenFrame) < std::abs(b - chosenFrame);
                                            }) -
                           keys.begin());

    const std::vector<int> similar = similarity.similarKeyPoses(keys, chosen);
    QVERIFY(std::is_sorted(similar.begin(), similar.end()));
    QVERIFY(std::find(similar.begin(), similar.end(), chosen) == similar.end());
    std::set<int> cycles;
    for (int k : similar) {
        const int frame = keys[k];
        QVERIFY(similarity.similarity(keys[chosen], frame) >= PoseSimilarity::kDefaultThreshold);
        // Every similar key pose lies near the same phase of some gait cycle ...
        QVERIFY2(phaseDistance(frame, keys[chosen], kWalkCycle) <= kWalkCycle / 8,
                 qPrintable(QString("frame %1 is off phase").arg(frame)));
        const int cycle = int(std::lround(double(frame - keys[chosen]) / kWalkCycle));
        cycles.insert(cycle);
    }
    // ... and the pose recurs in other cycles, not only next to itself.
    cycles.erase(0);
    QVERIFY2(cycles.size() >= 2, qPrintable(QString("found in %1 other cycles").arg(cycles.size())));

    // The frame version agrees with the index version.
    std::vector<int> frames;
    for (int k : similar)
        frames.push_back(keys[k]);
    QCOMPARE(similarity.similarKeyFrames(keys, keys[chosen]), frames);
}

void TestPoseSimilarity::selfAndBadInput()
{
    const ClipData& walk = clip("walk_cmu_05_01.bvh");
    const PoseSimilarity similarity(walk.features);
    const std::vector<int> keys = everyNth(1, 597, 4);
    const std::vector<int> without = similarity.similarKeyPoses(keys, 16);
    const std::vector<int> with = similarity.similarKeyPoses(keys, 16, PoseSimilarity::kDefaultThreshold, true);
    QCOMPARE(with.size(), without.size() + 1);
    QVERIFY(std::find(with.begin(), with.end(), 16) != with.end());
    QVERIFY(std::is_sorted(with.begin(), with.end()));

    // A stricter threshold selects a subset; a threshold <= 0 still wants s > 0.
    const std::vector<int> strict = similarity.similarKeyPoses(keys, 16, 0.9);
    QVERIFY(strict.size() <= without.size());
    QVERIFY(std::includes(without.begin(), without.end(), strict.begin(), strict.end()));
    for (int k : similarity.similarKeyPoses(keys, 16, -1.0))
        QVERIFY(similarity.similarity(keys[16], keys[k]) > 0.0);

    // Out of range: empty, no crash.
    QVERIFY(similarity.similarKeyPoses(keys, -1).empty());
    QVERIFY(similarity.similarKeyPoses(keys, int(keys.size())).empty());
    QVERIFY(similarity.similarKeyPoses({}, 0).empty());
    const std::vector<int> badKeys = {-5, 3, 100000};
    QVERIFY(similarity.similarKeyPoses(badKeys, 0).empty());
    QCOMPARE(similarity.similarity(-1, 3), 0.0);
    QCOMPARE(similarity.similarity(3, walk.motion.frameCount()), 0.0);
    QVERIFY(similarity.similarKeyFrames(keys, -3).empty());
    // Keys outside the clip are never reported similar.
    for (int f : similarity.similarKeyFrames(badKeys, 3, -1.0))
        QVERIFY(f >= 0 && f < walk.motion.frameCount());

    // An empty similarity: every query is answered, with nothing.
    const PoseSimilarity empty;
    QCOMPARE(empty.frameCount(), 0);
    QCOMPARE(empty.similarity(0, 0), 0.0);
    QVERIFY(empty.similarKeyPoses(keys, 0).empty());
    // Constant features (a missing role gives a zero column) standardise to 0.
    std::vector<PoseFeatureVector> flat(10, ramp(1.0, 0.0));
    const PoseSimilarity flatSimilarity(flat);
    QCOMPARE(flatSimilarity.similarity(2, 7), 1.0);  // all-zero profiles, equal
    for (double v : flatSimilarity.features(4))
        QCOMPARE(v, 0.0);
}

QTEST_APPLESS_MAIN(TestPoseSimilarity)
#include "test_posesimilarity.moc"
