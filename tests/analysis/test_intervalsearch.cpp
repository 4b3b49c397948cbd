#include <analysis/intervalsearch.h>
#include <analysis/posefeatures.h>

#include "testdata.h"

#include <QTest>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace kinema;

using Spans = std::vector<std::pair<int, int>>;
Q_DECLARE_METATYPE(Spans)

namespace {

// Gait cycle of walk_cmu_05_01 (see test_periodicity): 144 frames, the left
// foot highest at frames 66, 210, 354, 498.
constexpr int kWalkCycle = 144;

// One feature profile per letter: 17 pseudo-random values (raw mt19937
// output, the same on every platform). Distinct uppercase letters correlate
// below 0.65 (below 0.51 among "ABCDX"); a lowercase letter is its uppercase
// profile plus a perturbation, correlating 0.78..0.96 with it.
PoseFeatureVector letter(char c)
{
    const bool lower = c >= 'a' && c <= 'z';
    const char upper = lower ? char(c - 'a' + 'A') : c;
    std::mt19937 base(static_cast<unsigned>(upper) * 7919u);
    std::mt19937 perturbation(static_cast<unsigned>(c) * 104729u);
    PoseFeatureVector v;
    for (int i = 0; i < kPoseFeatureCount; ++i) {
        v[i] = double(base()) / 4294967296.0 - 0.5;
        const double p = double(perturbation()) / 4294967296.0 - 0.5;
        if (lower)
            v[i] += 0.5 * p;
    }
    return v;
}

// A clip of one frame per letter, every frame a key pose.
struct Sequence {
    PoseSimilarity similarity;
    std::vector<int> keys;
};

Sequence sequence(const std::string& letters)
{
    std::vector<PoseFeatureVector> features;
    std::vector<int> keys;
    for (char c : letters) {
        keys.push_back(int(features.size()));
        features.push_back(letter(c));
    }
    return {PoseSimilarity(features, PoseSimilarity::Normalization::None), keys};
}

Spans spans(const IntervalSearch::Result& result)
{
    Spans out;
    for (const KeyInterval& i : result.intervals)
        out.emplace_back(i.firstFrame, i.lastFrame);
    return out;
}

QString describe(const Spans& s)
{
    QStringList parts;
    for (auto [a, b] : s)
        parts << QString("%1-%2").arg(a).arg(b);
    return parts.join(' ');
}

// The shared contract of every result: intervals in time order, each at
// least as long as the selection in key poses, not overlapping each other
// (touching is allowed) nor the selection's interior.
void checkContract(const IntervalSearch::Result& result, const std::vector<int>& keys)
{
    const KeyInterval& sel = result.selection;
    QVERIFY(sel.firstKey >= 0 && sel.firstKey < sel.lastKey);
    QCOMPARE(keys[sel.firstKey], sel.firstFrame);
    QCOMPARE(keys[sel.lastKey], sel.lastFrame);
    int previousEnd = -1;
    for (const KeyInterval& i : result.intervals) {
        QVERIFY(i.firstKey < i.lastKey);
        QCOMPARE(keys[i.firstKey], i.firstFrame);
        QCOMPARE(keys[i.lastKey], i.lastFrame);
        QVERIFY(i.lastKey - i.firstKey >= sel.lastKey - sel.firstKey);
        QVERIFY(i.firstFrame >= previousEnd);
        QVERIFY(i.lastFrame <= sel.firstFrame || i.firstFrame >= sel.lastFrame);
        previousEnd = i.lastFrame;
    }
}

}  // namespace

class TestIntervalSearch : public QObject {
    Q_OBJECT

private slots:
    void snapping_data();
    void snapping();
    void synthetic_data();
    void synthetic();
    void walkFindsOtherCycles_data();
    void walkFindsOtherCycles();
    void largeInputStaysFast();
    void badInput();
};

void TestIntervalSearch::snapping_data()
{
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::addColumn<int>("s1");
    QTest::addColumn<int>("s2");
    // Key frames 0, 10, 20, 30, 40.
    QTest::newRow("exact") << 0 << 40 << 0 << 4;
    QTest::newRow("nearest") << 4 << 26 << 0 << 3;
    QTest::newRow("ties go to the earlier key") << 5 << 25 << 0 << 2;
    QTest::newRow("same key, widened forward") << 12 << 14 << 1 << 2;
    QTest::newRow("same key at the end, widened back") << 39 << 45 << 3 << 4;
    QTest::newRow("reversed") << 26 << 4 << 0 << 3;
    QTest::newRow("outside the keys") << -100 << 1000 << 0 << 4;
}

void TestIntervalSearch::snapping()
{
    QFETCH(int, from);
    QFETCH(int, to);
    QFETCH(int, s1);
    QFETCH(int, s2);
    const std::vector<int> keys = {0, 10, 20, 30, 40};
    QCOMPARE(IntervalSearch::snapSelection(keys, from, to), std::make_pair(s1, s2));
}

void TestIntervalSearch::synthetic_data()
{
    QTest::addColumn<QString>("letters");
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::addColumn<double>("threshold");
    QTest::addColumn<double>("maxDurationRatio");
    QTest::addColumn<Spans>("expected");

    // Frame f is letter f of the string.
    QTest::newRow("cycles on both sides, touching the selection")
        << "ABCDABCDABCDA" << 4 << 8 << 0.7 << 0.0 << Spans{{0, 4}, {8, 12}};
    QTest::newRow("extra poses inside a candidate are fine")
        << "ABXCDAABCDA" << 6 << 10 << 0.7 << 0.0 << Spans{{0, 5}};
    // The inner poses must come in the selection's order; here the only
    // order-preserving match spans from frame 4 to frame 12.
    QTest::newRow("order matters") << "ABCDACBDABCDA" << 0 << 4 << 0.7 << 0.0 << Spans{{4, 12}};
    QTest::newRow("order matters, duration limited")
        << "ABCDACBDABCDA" << 0 << 4 << 0.7 << 1.5 << Spans{{8, 12}};
    // p_i similar to p_s1 again and again with no match after it: the printed
    // pseudo-code never advances i there.
    QTest::newRow("no match after many starts") << "ABCDAAAAAAAAA" << 0 << 4 << 0.7 << 0.0 << Spans{};
    // A candidate before the selection must end by p_s1: [0, 5] would overlap.
    QTest::newRow("candidate may not run into the selection") << "ABABCA" << 2 << 5 << 0.7 << 0.0 << Spans{};
    QTest::newRow("two-pose selection") << "ABABXAB" << 2 << 3 << 0.7 << 0.0 << Spans{{0, 1}, {5, 6}};
    // After a match the search goes on from its last pose.
    // A candidate may start on p_s2 itself; "AABA" holds A, B, A in order.
    QTest::newRow("consecutive matches share a pose")
        << "ABAABABA" << 0 << 2 << 0.7 << 0.0 << Spans{{2, 5}, {5, 7}};
    // Perturbed poses (lowercase, r ~ 0.8 with their uppercase) pass 0.7 but not 0.95.
    QTest::newRow("near poses pass the default threshold")
        << "ABCAbCAB" << 0 << 3 << 0.7 << 0.0 << Spans{{3, 6}};
    QTest::newRow("near poses fail a strict threshold") << "ABCAbCAB" << 0 << 3 << 0.95 << 0.0 << Spans{};
}

void TestIntervalSearch::synthetic()
{
    QFETCH(QString, letters);
    QFETCH(int, from);
    QFETCH(int, to);
    QFETCH(double, threshold);
    QFETCH(double, maxDurationRatio);
    QFETCH(Spans, expected);
    const Sequence seq = sequence(letters.toStdString());
    // The letter profiles are what the cases assume.
    for (char a : std::string("ABCDX"))
        for (char b : std::string("ABCDXb"))
            if (a != b && !(a == 'B' && b == 'b'))
                QVERIFY(PoseSimilarity::correlation(letter(a), letter(b)) < 0.6);
    QVERIFY(PoseSimilarity::correlation(letter('B'), letter('b')) > 0.7);
    QVERIFY(PoseSimilarity::correlation(letter('B'), letter('b')) < 0.95);

    IntervalSearchOptions options;
    options.threshold = threshold;
    options.maxDurationRatio = maxDurationRatio;
    const IntervalSearch::Result result =
        IntervalSearch::searchSimilarIntervals(seq.similarity, seq.keys, from, to, options);
    QCOMPARE(result.selection.firstFrame, from);
    QCOMPARE(result.selection.lastFrame, to);
    checkContract(result, seq.keys);
    QVERIFY2(spans(result) == expected, qPrintable(describe(spans(result))));
}

void TestIntervalSearch::walkFindsOtherCycles_data()
{
    QTest::addColumn<int>("keyStep");
    QTest::addColumn<double>("threshold");
    QTest::addColumn<int>("minimumFound");
    // On this clip the same phase of consecutive cycles correlates 0.84 on
    // average, but the first cycle is the walker speeding up (larger arm
    // swing, lower pelvis), and right after its heel strike the poses reach
    // only ~0.5..0.6 against any pose of the next cycle. Algorithm 1 wants
    // every key pose of the selection found, so at the seed's 0.7 (and still
    // at 0.5 with most key spacings) only the steady cycle after the selection
    // is found; at 0.45 the cycles on both sides are, and nothing else: poses
    // half a cycle apart correlate -0.26 on average.
    QTest::newRow("keys every 2, threshold 0.45") << 2 << 0.45 << 2;
    QTest::newRow("keys every 4, threshold 0.45") << 4 << 0.45 << 2;
    QTest::newRow("keys every 8, threshold 0.45") << 8 << 0.45 << 2;
    QTest::newRow("keys every 4, default threshold") << 4 << 0.7 << 1;
    QTest::newRow("keys every 8, default threshold") << 8 << 0.7 << 1;
}

void TestIntervalSearch::walkFindsOtherCycles()
{
    QFETCH(int, keyStep);
    QFETCH(double, threshold);
    QFETCH(int, minimumFound);
    static const Motion walk = test::loadClip("walk_cmu_05_01.bvh");
    static const std::vector<PoseFeatureVector> features = PoseFeatures::compute(walk);
    const PoseSimilarity similarity(features);
    std::vector<int> keys;
    for (int f = 1; f < walk.frameCount(); f += keyStep)  // frame 0 is the synthetic T-pose
        keys.push_back(f);

    // One gait cycle, left foot highest to left foot highest.
    IntervalSearchOptions options;
    options.threshold = threshold;
    const IntervalSearch::Result result = IntervalSearch::searchSimilarIntervals(similarity, keys, 210, 354, options);
    checkContract(result, keys);
    const KeyInterval& sel = result.selection;
    QVERIFY(std::abs(sel.firstFrame - 210) <= keyStep && std::abs(sel.lastFrame - 354) <= keyStep);
    QVERIFY2(int(result.intervals.size()) >= minimumFound, qPrintable(describe(spans(result))));
    QVERIFY2(result.intervals.size() <= 2, qPrintable(describe(spans(result))));  // only ~3.5 cycles in the clip

    for (const KeyInterval& i : result.intervals) {
        // Each is one cycle long ...
        const int length = i.lastFrame - i.firstFrame;
        QVERIFY2(std::abs(length - kWalkCycle) <= kWalkCycle / 10, qPrintable(describe(spans(result))));
        // ... and starts a whole number of cycles away from the selection.
        const double cycles = double(i.firstFrame - sel.firstFrame) / kWalkCycle;
        QVERIFY(std::abs(cycles) >= 0.9);
        QVERIFY2(std::abs(cycles - std::round(cycles)) <= 0.1, qPrintable(describe(spans(result))));
    }
    // The cycle right after the selection is found at any of these thresholds.
    bool next = false;
    for (const KeyInterval& i : result.intervals)
        next = next || std::abs(i.firstFrame - sel.lastFrame) <= 2 * keyStep;
    QVERIFY2(next, qPrintable(describe(spans(result))));
}

void TestIntervalSearch::largeInputStaysFast()
{
    // 3,000 key poses, a 201-pose selection: O(Np * Ns) similarities and
    // O(Np^2) comparisons, well under a second even under the sanitizers.
    std::string letters;
    const std::string cycle = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxy";  // 51 poses
    while (letters.size() < 3000)
        letters += cycle;
    letters.resize(3000);
    const Sequence seq = sequence(letters);
    IntervalSearchOptions options;
    options.threshold = 0.99;  // uppercase and lowercase letters are distinct here
    const IntervalSearch::Result result = IntervalSearch::searchSimilarIntervals(seq.similarity, seq.keys, 1020,
                                                                                 1020 + 4 * 51, options);
    checkContract(result, seq.keys);
    // Every other run of four cycles starting at a multiple of 51, before and after.
    QVERIFY(result.intervals.size() >= 8);
    for (const KeyInterval& i : result.intervals) {
        QCOMPARE(i.firstFrame % 51, 0);
        QCOMPARE(i.lastFrame - i.firstFrame, 4 * 51);
    }
}

void TestIntervalSearch::badInput()
{
    const Sequence seq = sequence("ABCABC");
    // Too few key poses: nothing, and the selection says so.
    const std::vector<int> one = {2};
    auto r = IntervalSearch::searchSimilarIntervals(seq.similarity, one, 0, 5);
    QVERIFY(r.intervals.empty());
    QCOMPARE(r.selection.firstKey, -1);
    QVERIFY(IntervalSearch::searchSimilarIntervals(seq.similarity, {}, 0, 5).intervals.empty());
    QCOMPARE(IntervalSearch::snapSelection({}, 0, 5), std::make_pair(-1, -1));

    // Unsorted, duplicated and out-of-range key frames are cleaned up.
    const std::vector<int> messy = {5, 3, 3, -7, 0, 4, 1, 2, 99};
    r = IntervalSearch::searchSimilarIntervals(seq.similarity, messy, 0, 3);
    QCOMPARE(r.selection.firstFrame, 0);
    QCOMPARE(r.selection.lastFrame, 3);
    // "ABCABC" with "ABCA" selected: fewer than four key poses remain after it.
    QVERIFY2(spans(r).empty(), qPrintable(describe(spans(r))));

    // Non-finite options do not break the search.
    IntervalSearchOptions options;
    options.threshold = std::nan("");
    options.maxDurationRatio = INFINITY;
    r = IntervalSearch::searchSimilarIntervals(seq.similarity, seq.keys, 0, 3, options);
    QVERIFY(r.intervals.empty());  // nothing is >= NaN

    // An empty similarity (no frames): every key is out of range.
    QVERIFY(IntervalSearch::searchSimilarIntervals(PoseSimilarity(), seq.keys, 0, 3).intervals.empty());
}

QTEST_APPLESS_MAIN(TestIntervalSearch)
#include "test_intervalsearch.moc"
