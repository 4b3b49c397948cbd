#include <analysis/periodicity.h>

#include "testdata.h"

#include <QTest>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace kinema;

namespace {

constexpr double kPi = std::numbers::pi;

// Gait cycle of walk_cmu_05_01 (120 fps), read off the data: the left foot
// lifts highest (root-relative) at frames 66, 210, 354 and 498, so a cycle of
// two steps is 144 frames (1.2 s, a slow walk: 4.4 m in 5 s). The last ~60
// frames are the walker stopping.
constexpr double kWalkCycle = 144.0;

// The "wash self" section of armgesture_cmu_02_10_iclone (60 fps): in frames
// 20..600 both hands scrub in a loop; the right hand is highest at frames 165,
// 320, 490 and lowest at 65, 220, 385, 550, so one stroke is 155..170 frames
// (about 2.7 s). After frame 640 the gestures change (hands raised, one at a
// time) and do not repeat.
constexpr int kWashFirst = 20;
constexpr int kWashLast = 600;

const Motion& clip(const char* name)
{
    static std::map<std::string, Motion> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, test::loadClip(name)).first;
    return it->second;
}

JointMask legs(const Skeleton& skeleton)
{
    JointMask mask = skeleton.bodyPartMask(BodyPart::LeftLeg);
    mask |= skeleton.bodyPartMask(BodyPart::RightLeg);
    return mask;
}

// frameCount x channels samples of sum_c a_c sin(2 pi t / period + phase_c),
// plus a second harmonic of relative amplitude `harmonic`.
std::vector<double> sinusoids(int frames, int channels, double period, double harmonic = 0.0)
{
    std::vector<double> out(static_cast<size_t>(frames) * channels);
    for (int t = 0; t < frames; ++t)
        for (int c = 0; c < channels; ++c) {
            const double phase = 2.0 * kPi * t / period + 0.9 * c;
            out[static_cast<size_t>(t) * channels + c] =
                (1.0 + 0.3 * c) * (std::sin(phase) + harmonic * std::sin(2.0 * phase + 0.4 * c));
        }
    return out;
}

}  // namespace

class TestPeriodicity : public QObject {
    Q_OBJECT

private slots:
    void syntheticPeriod_data();
    void syntheticPeriod();
    void walkLegs_data();
    void walkLegs();
    void armGesture_data();
    void armGesture();
    void noPeriodOnClips_data();
    void noPeriodOnClips();
    void noPeriodOnSignals_data();
    void noPeriodOnSignals();
    void badInput();
};

void TestPeriodicity::syntheticPeriod_data()
{
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("channels");
    QTest::addColumn<double>("period");
    QTest::addColumn<double>("harmonic");

    QTest::newRow("integer period") << 400 << 3 << 50.0 << 0.0;
    QTest::newRow("fractional period") << 400 << 3 << 37.3 << 0.0;
    QTest::newRow("long period, 1.6 cycles") << 400 << 2 << 250.0 << 0.0;
    // A strong second harmonic makes r(T/2) a high sub-peak; the period is still T.
    QTest::newRow("strong second harmonic") << 500 << 4 << 71.6 << 0.9;
    QTest::newRow("one channel") << 300 << 1 << 23.5 << 0.2;
    // More channels than the direct search takes: goes through the PCA projection.
    QTest::newRow("many channels") << 600 << 60 << 88.8 << 0.3;
}

void TestPeriodicity::syntheticPeriod()
{
    QFETCH(int, frames);
    QFETCH(int, channels);
    QFETCH(double, period);
    QFETCH(double, harmonic);
    // A linear drift on top must not matter: the signal is detrended.
    std::vector<double> samples = sinusoids(frames, channels, period, harmonic);
    for (int t = 0; t < frames; ++t)
        samples[static_cast<size_t>(t) * channels] += 0.01 * t;

    const PeriodEstimate e = Periodicity::estimateSignal(samples, frames, channels);
    QVERIFY2(e.found, qPrintable(QString("confidence %1").arg(e.confidence)));
    // Parabolic refinement: well within a frame of the true period.
    QVERIFY2(std::abs(e.period - period) < 0.35, qPrintable(QString("period %1").arg(e.period)));
    QVERIFY(e.confidence > 0.9 && e.confidence <= 1.0);
}

void TestPeriodicity::walkLegs_data()
{
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");
    QTest::addColumn<int>("signal");

    // Frame 0 is the synthetic T-pose of the cgspeed files: start at 1.
    QTest::newRow("whole walk, rotations") << 1 << 598 << int(PeriodicitySignal::Rotations);
    QTest::newRow("whole walk, positions") << 1 << 598 << int(PeriodicitySignal::Positions);
    QTest::newRow("steady part") << 100 << 500 << int(PeriodicitySignal::Rotations);
    QTest::newRow("first half") << 1 << 300 << int(PeriodicitySignal::Rotations);
    QTest::newRow("first half, positions") << 1 << 300 << int(PeriodicitySignal::Positions);
    QTest::newRow("reversed range") << 500 << 100 << int(PeriodicitySignal::Rotations);
}

void TestPeriodicity::walkLegs()
{
    QFETCH(int, first);
    QFETCH(int, last);
    QFETCH(int, signal);
    const Motion& walk = clip("walk_cmu_05_01.bvh");
    PeriodicityOptions options;
    options.signal = PeriodicitySignal(signal);

    const PeriodEstimate e = Periodicity::estimate(walk, first, last, legs(walk.skeleton()), options);
    QVERIFY2(e.found, qPrintable(QString("confidence %1").arg(e.confidence)));
    QVERIFY2(std::abs(e.period - kWalkCycle) <= 8.0, qPrintable(QString("period %1").arg(e.period)));
    QVERIFY(e.confidence >= options.minConfidence && e.confidence <= 1.0);

    // One leg alone repeats with the same cycle (not the step: a leg's pose
    // half a cycle later is the other leg's).
    const PeriodEstimate left = Periodicity::estimate(walk, first, last, BodyPart::LeftLeg, options);
    QVERIFY(left.found);
    QVERIFY2(std::abs(left.period - kWalkCycle) <= 8.0, qPrintable(QString("left period %1").arg(left.period)));
}

void TestPeriodicity::armGesture_data()
{
    QTest::addColumn<int>("part");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");

    QTest::newRow("right arm, washing") << int(BodyPart::RightArm) << kWashFirst << kWashLast;
    QTest::newRow("left arm, washing") << int(BodyPart::LeftArm) << kWashFirst << kWashLast;
    QTest::newRow("upper body, washing") << int(BodyPart::UpperBody) << kWashFirst << kWashLast;
    QTest::newRow("right arm, inner part") << int(BodyPart::RightArm) << 40 << 560;
}

void TestPeriodicity::armGesture()
{
    QFETCH(int, part);
    QFETCH(int, first);
    QFETCH(int, last);
    const Motion& gesture = clip("armgesture_cmu_02_10_iclone.bvh");
    QVERIFY(!gesture.skeleton().bodyPartMask(BodyPart(part)).empty());

    const PeriodEstimate e = Periodicity::estimate(gesture, first, last, BodyPart(part));
    QVERIFY2(e.found, qPrintable(QString("confidence %1").arg(e.confidence)));
    QVERIFY2(e.period >= 150.0 && e.period <= 172.0, qPrintable(QString("period %1").arg(e.period)));
}

void TestPeriodicity::noPeriodOnClips_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("part");  // -1: every joint
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");

    // jump_cmu_01_01 turns around between hop sequences: the root yaw goes
    // from 0 to 180 degrees over frames ~1030..1200 and back over ~1970..2100.
    QTest::newRow("jump, first turn, legs") << "jump_cmu_01_01.bvh" << int(BodyPart::LowerBody) << 1020 << 1220;
    QTest::newRow("jump, first turn, all joints") << "jump_cmu_01_01.bvh" << -1 << 1020 << 1220;
    QTest::newRow("jump, second turn, legs") << "jump_cmu_01_01.bvh" << int(BodyPart::LowerBody) << 1960 << 2110;
    QTest::newRow("jump, second turn, all joints") << "jump_cmu_01_01.bvh" << -1 << 1960 << 2110;
    // The whole gesture clip: washing, then unrelated raised-hand gestures.
    QTest::newRow("gesture, whole clip, right arm")
        << "armgesture_cmu_02_10_iclone.bvh" << int(BodyPart::RightArm) << 0 << 1322;
    // Too short for 1.5 walk cycles.
    QTest::newRow("walk, one cycle only") << "walk_cmu_05_01.bvh" << int(BodyPart::LowerBody) << 100 << 250;
}

void TestPeriodicity::noPeriodOnClips()
{
    QFETCH(QString, clip);
    QFETCH(int, part);
    QFETCH(int, first);
    QFETCH(int, last);
    const Motion& motion = ::clip(qPrintable(clip));
    const PeriodEstimate e = part < 0 ? Periodicity::estimate(motion, first, last, JointMask())
                                      : Periodicity::estimate(motion, first, last, BodyPart(part));
    QVERIFY2(!e.found, qPrintable(QString("period %1 confidence %2").arg(e.period).arg(e.confidence)));
    QCOMPARE(e.period, 0.0);
    QVERIFY(e.confidence >= 0.0 && e.confidence < PeriodicityOptions().minConfidence);
}

void TestPeriodicity::noPeriodOnSignals_data()
{
    QTest::addColumn<int>("kind");
    QTest::newRow("linear ramp") << 0;
    QTest::newRow("constant") << 1;
    QTest::newRow("single ease-in-out swing") << 2;
    QTest::newRow("quadratic") << 3;
    QTest::newRow("sinusoid, 1.2 cycles") << 4;
    QTest::newRow("chirp, frequency tripling") << 5;
}

void TestPeriodicity::noPeriodOnSignals()
{
    QFETCH(int, kind);
    const int frames = 360;
    const int channels = 3;
    std::vector<double> samples(static_cast<size_t>(frames) * channels);
    for (int t = 0; t < frames; ++t)
        for (int c = 0; c < channels; ++c) {
            const double u = double(t) / (frames - 1);
            double v = 0.0;
            switch (kind) {
            case 0: v = (c + 1) * u; break;
            case 1: v = 0.5 * c; break;
            case 2: v = (c + 1) * u * u * (3.0 - 2.0 * u); break;  // smoothstep: one motion, no return
            case 3: v = (u - 0.3 * c) * (u - 0.3 * c); break;
            case 4: v = std::sin(2.0 * kPi * t / 300.0 + c); break;
            case 5: v = std::sin(2.0 * kPi * (2.0 * u + 2.0 * u * u) + c); break;  // 2 to 6 cycles per interval
            }
            samples[static_cast<size_t>(t) * channels + c] = v;
        }
    const PeriodEstimate e = Periodicity::estimateSignal(samples, frames, channels);
    QVERIFY2(!e.found, qPrintable(QString("period %1 confidence %2").arg(e.period).arg(e.confidence)));
    QVERIFY(std::isfinite(e.confidence));
}

void TestPeriodicity::badInput()
{
    const Motion& walk = clip("walk_cmu_05_01.bvh");
    // Empty motion, empty mask, ranges outside the clip, too few frames.
    QVERIFY(!Periodicity::estimate(Motion(), 0, 100, JointMask()).found);
    QVERIFY(!Periodicity::estimate(walk, 0, 400, JointMask(walk.jointCount())).found);
    QVERIFY(!Periodicity::estimate(walk, 5, 5, JointMask()).found);
    QVERIFY(!Periodicity::estimate(walk, -50, 3, JointMask()).found);
    const PeriodEstimate clamped = Periodicity::estimate(walk, -100, 100000, legs(walk.skeleton()));
    QVERIFY(clamped.found);
    QVERIFY(std::abs(clamped.period - kWalkCycle) <= 8.0);

    // Wrong sizes and non-finite samples: no crash, no NaN.
    std::vector<double> samples = sinusoids(200, 2, 30.0);
    QVERIFY(!Periodicity::estimateSignal(samples, 300, 2).found);
    QVERIFY(!Periodicity::estimateSignal({}, 0, 0).found);
    QVERIFY(!Periodicity::estimateSignal(samples, 200, -1).found);
    samples[10] = std::nan("");
    samples[21] = INFINITY;
    const PeriodEstimate withNan = Periodicity::estimateSignal(samples, 200, 2);
    QVERIFY(std::isfinite(withNan.period) && std::isfinite(withNan.confidence));
    QVERIFY(withNan.found);
    QVERIFY(std::abs(withNan.period - 30.0) < 0.5);

    // Options out of range are tamed rather than trusted.
    PeriodicityOptions odd;
    odd.minCycles = std::nan("");
    odd.minPeriod = -5;
    const PeriodEstimate e = Periodicity::estimateSignal(sinusoids(200, 2, 30.0), 200, 2, odd);
    QVERIFY(e.found);
    QVERIFY(std::abs(e.period - 30.0) < 0.35);
}

QTEST_APPLESS_MAIN(TestPeriodicity)
#include "test_periodicity.moc"
