#include "testdata.h"

#include <motion/forwardkinematics.h>
#include <motion/quaternionspline.h>
#include <motion/resample.h>
#include <motion/rotation.h>

#include <QTest>

#include <cmath>
#include <cstring>

using namespace kinema;

namespace {

bool sameFrame(const Motion& a, int fa, const Motion& b, int fb)
{
    const auto ra = a.frameRotations(fa), rb = b.frameRotations(fb);
    const auto ta = a.frameTranslations(fa), tb = b.frameTranslations(fb);
    return ra.size() == rb.size() && ta.size() == tb.size()
           && std::memcmp(ra.data(), rb.data(), ra.size_bytes()) == 0
           && std::memcmp(ta.data(), tb.data(), ta.size_bytes()) == 0;
}

double poseDistance(const Motion& a, int fa, const Motion& b, int fb)
{
    double d = 0.0;
    for (int j = 0; j < a.jointCount(); ++j)
        d = std::max(d, angularDistance(a.rotation(fa, j), b.rotation(fb, j)));
    for (size_t s = 0; s < a.frameTranslations(fa).size(); ++s)
        d = std::max(d, (a.frameTranslations(fa)[s] - b.frameTranslations(fb)[s]).norm());
    return d;
}

// Mean world distance of every joint and end site, in percent of the height.
double meanWorldError(const Motion& a, const Motion& b)
{
    const auto pa = forwardKinematicsAll(a), pb = forwardKinematicsAll(b);
    double sum = 0.0;
    for (size_t i = 0; i < pa.size(); ++i)
        sum += (pa[i] - pb[i]).norm();
    return 100.0 * sum / pa.size() / a.skeleton().height();
}

const ResampleOptions kLinear{Interpolation::Linear, Interpolation::Linear};
const ResampleOptions kCubic{Interpolation::Cubic, Interpolation::Cubic};

}  // namespace

class TestResample : public QObject {
    Q_OBJECT

private slots:
    void sameCountKeepsFrames_data();
    void sameCountKeepsFrames();
    void endsAreExact_data();
    void endsAreExact();
    void cubicRebuildsBetterThanLinear_data();
    void cubicRebuildsBetterThanLinear();
    void cubicRotationsAreTheQuaternionSpline();
    void replaceRange();
    void retimeRange();
    void sampleAtWarp();
    void samplePose();
    void badInput();
};

void TestResample::sameCountKeepsFrames_data()
{
    QTest::addColumn<bool>("cubic");
    QTest::newRow("linear") << false;
    QTest::newRow("cubic") << true;
}

void TestResample::sameCountKeepsFrames()
{
    QFETCH(bool, cubic);
    const Motion m = test::loadClip("dance_cmu_05_02.bvh");
    const Motion r = resampleRange(m, 200, 299, 100, cubic ? kCubic : kLinear);
    QCOMPARE(r.frameCount(), 100);
    QCOMPARE(r.frameTime(), m.frameTime());
    for (int k = 0; k < 100; ++k)
        QVERIFY2(poseDistance(r, k, m, 200 + k) < 1e-9, qPrintable(QString::number(k)));
}

void TestResample::endsAreExact_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("count");
    QTest::newRow("walk shorter") << "walk_cmu_05_01.bvh" << 37;
    QTest::newRow("walk longer") << "walk_cmu_05_01.bvh" << 333;
    QTest::newRow("iClone run") << "run_cmu_02_03_iclone.bvh" << 51;
    QTest::newRow("MakeHuman") << "runleap_cmu_49_04_makehuman.bvh" << 12;
}

void TestResample::endsAreExact()
{
    QFETCH(QString, clip);
    QFETCH(int, count);
    const Motion m = test::loadClip(clip.toUtf8().constData());
    const int first = m.frameCount() / 5, last = m.frameCount() - 7;
    for (const ResampleOptions& options : {kLinear, kCubic}) {
        const Motion r = resampleRange(m, first, last, count, options);
        QCOMPARE(r.frameCount(), count);
        QVERIFY(sameFrame(r, 0, m, first));
        QVERIFY(sameFrame(r, count - 1, m, last));
        for (int k = 0; k < count; ++k)
            for (int j = 0; j < r.jointCount(); ++j)
                QVERIFY(std::abs(r.rotation(k, j).norm() - 1.0) < 1e-12);
    }
}

void TestResample::cubicRebuildsBetterThanLinear_data()
{
    QTest::addColumn<QString>("clip");
    QTest::newRow("walk") << "walk_cmu_05_01.bvh";
    QTest::newRow("3ds Max walk") << "walk_cmu_131_01_3dsmax.bvh";
    QTest::newRow("iClone punch") << "punch_cmu_02_05_iclone.bvh";
}

// Every 8th frame upsampled back to the full rate: the cubic rebuild is
// closer to the real frames than the linear one. (Every 4th, both are near
// the capture's jitter and differ less.)
void TestResample::cubicRebuildsBetterThanLinear()
{
    QFETCH(QString, clip);
    const Motion m = test::loadClip(clip.toUtf8().constData());
    const int step = 8, first = 1, frames = ((m.frameCount() - 2) / step) * step + 1;
    std::vector<double> everyEighth;
    for (int f = first; f < first + frames; f += step)
        everyEighth.push_back(f);
    const Motion coarse = sampleAt(m, everyEighth);
    const Motion truth = m.slice(first, frames);
    const Motion linear = resampleRange(coarse, 0, coarse.frameCount() - 1, frames, kLinear);
    const Motion cubic = resampleRange(coarse, 0, coarse.frameCount() - 1, frames, kCubic);
    const double linearError = meanWorldError(linear, truth), cubicError = meanWorldError(cubic, truth);
    QVERIFY2(cubicError < 0.85 * linearError, qPrintable(QString("cubic %1%, linear %2%").arg(cubicError).arg(linearError)));
    QVERIFY(cubicError < 1.0);  // percent of the height
}

void TestResample::cubicRotationsAreTheQuaternionSpline()
{
    const Motion m = test::loadClip("jump_cmu_01_01.bvh").slice(100, 40);
    const int joint = m.skeleton().roleJoint(JointRole::RightKnee);
    std::vector<double> knots;
    std::vector<Eigen::Quaterniond> q;
    for (int f = 0; f < m.frameCount(); ++f) {
        knots.push_back(f);
        q.push_back(m.rotation(f, joint));
    }
    const QuaternionSpline spline(knots, q);
    std::vector<double> times;
    for (double t = 0.0; t <= 39.0; t += 0.37)
        times.push_back(t);
    const Motion sampled = sampleAt(m, times, kCubic);
    for (size_t k = 0; k < times.size(); ++k)
        QVERIFY2(angularDistance(sampled.rotation(int(k), joint), spline.value(times[k])) < 1e-12,
                 qPrintable(QString::number(times[k])));
}

void TestResample::replaceRange()
{
    const Motion m = test::loadClip("walk_cmu_05_01.bvh");
    const Motion insert = m.slice(10, 5);
    Motion edited = m;
    QVERIFY(kinema::replaceRange(edited, 100, 199, insert));
    QCOMPARE(edited.frameCount(), m.frameCount() - 100 + 5);
    for (int f = 0; f < 100; ++f)
        QVERIFY(sameFrame(edited, f, m, f));
    for (int k = 0; k < 5; ++k)
        QVERIFY(sameFrame(edited, 100 + k, m, 10 + k));
    for (int f = 200; f < m.frameCount(); ++f)
        QVERIFY(sameFrame(edited, f - 95, m, f));
    QCOMPARE(edited.skeleton().roleJoint(JointRole::Head), m.skeleton().roleJoint(JointRole::Head));

    // last = first - 1 inserts; an empty replacement deletes.
    Motion inserted = m;
    QVERIFY(kinema::replaceRange(inserted, 0, -1, insert));
    QCOMPARE(inserted.frameCount(), m.frameCount() + 5);
    QVERIFY(sameFrame(inserted, 5, m, 0));
    Motion deleted = m;
    QVERIFY(kinema::replaceRange(deleted, 500, 10000, Motion(m.skeleton(), 0, m.frameTime())));
    QCOMPARE(deleted.frameCount(), 500);

    // Another layout is refused and the motion stays as it was.
    const Motion other = test::loadClip("runleap_cmu_49_04_makehuman.bvh");
    Motion untouched = m;
    QVERIFY(!kinema::replaceRange(untouched, 0, 10, other.slice(0, 3)));
    QCOMPARE(untouched.frameCount(), m.frameCount());
    QVERIFY(sameFrame(untouched, 0, m, 0));
}

void TestResample::retimeRange()
{
    const Motion m = test::loadClip("walk_cmu_05_01.bvh");
    Motion slow = m;
    QCOMPARE(kinema::retimeRange(slow, 300, 399, 150), 449);
    QCOMPARE(slow.frameCount(), m.frameCount() + 50);
    QVERIFY(sameFrame(slow, 299, m, 299));
    QVERIFY(sameFrame(slow, 300, m, 300));
    QVERIFY(sameFrame(slow, 449, m, 399));
    QVERIFY(sameFrame(slow, 450, m, 400));
    // The halfway frame of the retimed range is the original's halfway point.
    QVERIFY(poseDistance(slow, 300 + 149 / 2, m, 300 + 99 / 2) < 0.05);

    Motion gone = m;
    QCOMPARE(kinema::retimeRange(gone, 10, 19, 0), 9);
    QCOMPARE(gone.frameCount(), m.frameCount() - 10);
}

void TestResample::sampleAtWarp()
{
    const Motion m = test::loadClip("walk_cmu_05_01.bvh");
    // A monotone warp: twice as fast, whole frames, so each sample is exact.
    std::vector<double> twice;
    for (int j = 0; j * 2 < m.frameCount(); ++j)
        twice.push_back(2.0 * j);
    const Motion fast = sampleAt(m, twice);
    QCOMPARE(fast.frameCount(), int(twice.size()));
    for (int j = 0; j < fast.frameCount(); ++j)
        QVERIFY(sameFrame(fast, j, m, 2 * j));
    // Fractional times lie between their frames.
    const std::vector<double> between = {10.5, 10.25, 598.9, -4.0, 1e9};
    const Motion s = sampleAt(m, between, kLinear);
    const int hips = 0;
    const double x = s.rootTranslation(0).x();
    const double a = m.rootTranslation(10).x(), b = m.rootTranslation(11).x();
    QVERIFY(std::abs(x - 0.5 * (a + b)) < 1e-12);
    QVERIFY(angularDistance(s.rotation(1, hips), kinema::slerpShortest(m.rotation(10, hips), m.rotation(11, hips), 0.25)) < 1e-12);
    // Clamped to the clip.
    QVERIFY(sameFrame(s, 3, m, 0));
    QVERIFY(sameFrame(s, 4, m, m.frameCount() - 1));
}

void TestResample::samplePose()
{
    const Motion m = test::loadClip("armgesture_cmu_02_10_iclone.bvh");
    const std::vector<double> times = {500.3};
    const Motion s = sampleAt(m, times);
    const Pose p = kinema::samplePose(m, 500.3);
    QVERIFY(std::memcmp(p.rotations.data(), s.frameRotations(0).data(), s.frameRotations(0).size_bytes()) == 0);
    const Pose exact = kinema::samplePose(m, 42.0);
    const Pose frame = m.pose(42);
    QVERIFY(std::memcmp(exact.rotations.data(), frame.rotations.data(), frame.rotations.size() * sizeof(Eigen::Quaterniond)) == 0);
    QVERIFY(std::memcmp(exact.translations.data(), frame.translations.data(), frame.translations.size() * sizeof(Eigen::Vector3d)) == 0);
    const Pose nanPose = kinema::samplePose(m, NAN);
    QVERIFY(std::memcmp(nanPose.rotations.data(), m.frameRotations(0).data(), m.frameRotations(0).size_bytes()) == 0);
}

void TestResample::badInput()
{
    const Motion m = test::loadClip("walk_cmu_05_01.bvh");
    QCOMPARE(resampleRange(m, 10, 20, 0).frameCount(), 0);
    QCOMPARE(resampleRange(m, 10, 20, -5).frameCount(), 0);
    const Motion one = resampleRange(m, 10, 20, 1);
    QCOMPARE(one.frameCount(), 1);
    QVERIFY(sameFrame(one, 0, m, 10));
    // Reversed and out-of-range bounds are clamped.
    const Motion clamped = resampleRange(m, 590, 5000, 3);
    QVERIFY(sameFrame(clamped, 0, m, 590) && sameFrame(clamped, 2, m, m.frameCount() - 1));
    const Motion reversed = resampleRange(m, 50, 10, 4);
    for (int k = 0; k < 4; ++k)
        QVERIFY(sameFrame(reversed, k, m, 50));

    const Motion empty(m.skeleton(), 0, m.frameTime());
    const std::vector<double> times = {0.0, 1.5};
    QCOMPARE(sampleAt(empty, times).frameCount(), 0);
    QCOMPARE(resampleRange(empty, 0, 10, 5).frameCount(), 0);
    QCOMPARE(int(kinema::samplePose(empty, 3.0).rotations.size()), m.jointCount());
    Motion stillEmpty = empty;
    QCOMPARE(kinema::retimeRange(stillEmpty, 0, 10, 5), -1);
    QCOMPARE(stillEmpty.frameCount(), 0);

    // Two frames: the cubic falls back to the line between them.
    const Motion two = m.slice(100, 2);
    const std::vector<double> half = {0.5};
    const Motion mid = sampleAt(two, half, kCubic);
    QVERIFY(std::abs(mid.rootTranslation(0).y() - 0.5 * (two.rootTranslation(0).y() + two.rootTranslation(1).y())) < 1e-12);
}

QTEST_APPLESS_MAIN(TestResample)
#include "test_resample.moc"
