#include "documenttestutil.h"
#include "testdata.h"

#include <document/motiondelta.h>

#include <QTest>

using namespace kinema;
using kinema::test::sameBits;
using kinema::test::sameMotionBits;

Q_DECLARE_METATYPE(std::vector<kinema::FrameSpan>)

namespace {

JointMask maskOf(int jointCount, std::initializer_list<int> joints)
{
    JointMask mask(jointCount);
    for (int j : joints)
        mask.set(j);
    return mask;
}

}  // namespace

class TestMotionDelta : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void captureApplyUndo_data();
    void captureApplyUndo();
    void spanNormalization_data();
    void spanNormalization();
    void slotNumbering();
    void translationsOnlyForTranslatedJoints();
    void mergeSameSpansAndMask();
    void mergeRefused_data();
    void mergeRefused();
    void identity();
    void byteSizeFollowsFramesTimesJoints_data();
    void byteSizeFollowsFramesTimesJoints();
    void mismatchedMotionUntouched();

private:
    Motion m_walk;
};

void TestMotionDelta::initTestCase()
{
    m_walk = test::loadClip("walk_cmu_05_01.bvh");
    QVERIFY(m_walk.frameCount() > 500);
}

void TestMotionDelta::captureApplyUndo_data()
{
    QTest::addColumn<std::vector<FrameSpan>>("spans");
    QTest::addColumn<QList<int>>("joints");
    QTest::newRow("one span, one joint") << std::vector<FrameSpan>{{100, 40}} << QList<int>{12};
    QTest::newRow("root and arm") << std::vector<FrameSpan>{{0, 10}, {300, 50}} << QList<int>{0, 17, 18, 19};
    QTest::newRow("whole clip, all joints") << std::vector<FrameSpan>{{0, 100000}} << QList<int>{};
    QTest::newRow("last frame") << std::vector<FrameSpan>{{598, 1}} << QList<int>{0, 30};
}

void TestMotionDelta::captureApplyUndo()
{
    QFETCH(std::vector<FrameSpan>, spans);
    QFETCH(QList<int>, joints);
    JointMask mask = joints.isEmpty() ? JointMask::all(m_walk.jointCount()) : JointMask(m_walk.jointCount());
    for (int j : joints)
        mask.set(j);

    Motion motion = m_walk;
    MotionDelta delta = MotionDelta::capture(motion, spans, mask);
    QVERIFY(!delta.empty());
    QVERIFY(delta.isIdentity());
    test::editAfter(delta, 42);
    QVERIFY(!delta.isIdentity());

    delta.applyAfter(motion);
    for (int f = 0; f < motion.frameCount(); ++f) {
        const int fs = delta.frameSlot(f);
        for (int j = 0; j < motion.jointCount(); ++j) {
            const int js = delta.jointSlot(j);
            if (fs < 0 || js < 0)
                QVERIFY2(sameBits(motion.rotation(f, j), m_walk.rotation(f, j)), "untouched slot changed");
            else
                QVERIFY(sameBits(motion.rotation(f, j), delta.after(fs, js)));
        }
        const int ts = delta.translationSlot(0);
        if (fs >= 0 && ts >= 0)
            QVERIFY(sameBits(motion.frameTranslations(f)[0], delta.afterTranslation(fs, ts)));
        else
            QVERIFY(sameBits(motion.frameTranslations(f)[0], m_walk.frameTranslations(f)[0]));
    }
    delta.applyBefore(motion);
    QVERIFY(sameMotionBits(motion, m_walk));
    delta.applyAfter(motion);
    delta.applyBefore(motion);
    QVERIFY(sameMotionBits(motion, m_walk));
}

void TestMotionDelta::spanNormalization_data()
{
    QTest::addColumn<std::vector<FrameSpan>>("input");
    QTest::addColumn<std::vector<FrameSpan>>("expected");
    using S = std::vector<FrameSpan>;
    QTest::newRow("sorted") << S{{50, 5}, {10, 5}} << S{{10, 5}, {50, 5}};
    QTest::newRow("overlapping merge") << S{{10, 20}, {20, 20}} << S{{10, 30}};
    QTest::newRow("touching merge") << S{{10, 10}, {20, 5}} << S{{10, 15}};
    QTest::newRow("contained") << S{{10, 50}, {20, 5}} << S{{10, 50}};
    QTest::newRow("clipped at start") << S{{-10, 15}} << S{{0, 5}};
    QTest::newRow("clipped at end") << S{{590, 100}} << S{{590, 9}};
    QTest::newRow("outside dropped") << S{{-20, 10}, {700, 5}, {5, 0}, {6, -3}} << S{};
    QTest::newRow("huge count, no overflow") << S{{10, 2147483647}} << S{{10, 589}};
    QTest::newRow("three into two") << S{{0, 3}, {100, 3}, {2, 4}} << S{{0, 6}, {100, 3}};
}

void TestMotionDelta::spanNormalization()
{
    QFETCH(std::vector<FrameSpan>, input);
    QFETCH(std::vector<FrameSpan>, expected);
    const MotionDelta delta = MotionDelta::capture(m_walk, input, maskOf(m_walk.jointCount(), {3}));
    QCOMPARE(delta.spans().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        QCOMPARE(delta.spans()[i].first, expected[i].first);
        QCOMPARE(delta.spans()[i].count, expected[i].count);
    }
    int covered = 0;
    for (const FrameSpan& s : expected)
        covered += s.count;
    QCOMPARE(delta.coveredFrames(), covered);
    QCOMPARE(delta.empty(), covered == 0);
}

void TestMotionDelta::slotNumbering()
{
    const MotionDelta delta =
        MotionDelta::capture(m_walk, {{400, 10}, {5, 3}, {100, 1}}, maskOf(m_walk.jointCount(), {2, 7, 20}));
    QCOMPARE(delta.coveredFrames(), 14);
    int slot = 0;
    for (int f = 0; f < m_walk.frameCount(); ++f) {
        const int fs = delta.frameSlot(f);
        const bool covered = (f >= 5 && f < 8) || f == 100 || (f >= 400 && f < 410);
        QCOMPARE(fs >= 0, covered);
        if (covered) {
            QCOMPARE(fs, slot++);
            QCOMPARE(delta.frameOfSlot(fs), f);
        }
    }
    QCOMPARE(delta.frameSlot(-1), -1);
    QCOMPARE(delta.frameOfSlot(14), -1);
    QCOMPARE(delta.frameOfSlot(-1), -1);
    QCOMPARE(delta.maskedJointCount(), 3);
    QCOMPARE(delta.jointSlot(7), 1);
    QCOMPARE(delta.jointOfSlot(2), 20);
    QCOMPARE(delta.jointSlot(8), -1);
    QCOMPARE(delta.jointSlot(-3), -1);
    QCOMPARE(delta.jointSlot(10000), -1);
}

void TestMotionDelta::translationsOnlyForTranslatedJoints()
{
    // The CMU walk translates its root only.
    QCOMPARE(m_walk.skeleton().translatedJointCount(), 1);
    const MotionDelta noRoot = MotionDelta::capture(m_walk, {{0, 10}}, maskOf(m_walk.jointCount(), {1, 2}));
    QCOMPARE(noRoot.translatedSlotCount(), 0);
    QCOMPARE(noRoot.translationSlot(0), -1);
    const MotionDelta withRoot = MotionDelta::capture(m_walk, {{0, 10}}, maskOf(m_walk.jointCount(), {0, 2}));
    QCOMPARE(withRoot.translatedSlotCount(), 1);
    QCOMPARE(withRoot.translationSlot(0), 0);
    QCOMPARE(withRoot.translationSlot(2), -1);
    QVERIFY(sameBits(withRoot.beforeTranslation(3, 0), m_walk.frameTranslations(3)[0]));
}

void TestMotionDelta::mergeSameSpansAndMask()
{
    const JointMask mask = maskOf(m_walk.jointCount(), {0, 5});
    MotionDelta first = MotionDelta::capture(m_walk, {{20, 30}}, mask);
    test::editAfter(first, 1);
    Motion moved = m_walk;
    first.applyAfter(moved);
    // The second step of a drag, captured from the moved state.
    MotionDelta second = MotionDelta::capture(moved, {{20, 30}}, mask);
    test::editAfter(second, 2);

    MotionDelta merged = first;
    QVERIFY(merged.mergeWith(second));
    for (int f = 0; f < merged.coveredFrames(); ++f)
        for (int j = 0; j < merged.maskedJointCount(); ++j) {
            QVERIFY(sameBits(merged.before(f, j), first.before(f, j)));
            QVERIFY(sameBits(merged.after(f, j), second.after(f, j)));
        }
    Motion motion = m_walk;
    merged.applyAfter(motion);
    Motion expected = moved;
    second.applyAfter(expected);
    QVERIFY(sameMotionBits(motion, expected));
    merged.applyBefore(motion);
    QVERIFY(sameMotionBits(motion, m_walk));
}

void TestMotionDelta::mergeRefused_data()
{
    QTest::addColumn<std::vector<FrameSpan>>("spans");
    QTest::addColumn<QList<int>>("joints");
    QTest::newRow("other spans") << std::vector<FrameSpan>{{21, 30}} << QList<int>{0, 5};
    QTest::newRow("more spans") << std::vector<FrameSpan>{{20, 30}, {100, 2}} << QList<int>{0, 5};
    QTest::newRow("other mask") << std::vector<FrameSpan>{{20, 30}} << QList<int>{0, 6};
    QTest::newRow("smaller mask") << std::vector<FrameSpan>{{20, 30}} << QList<int>{0};
}

void TestMotionDelta::mergeRefused()
{
    QFETCH(std::vector<FrameSpan>, spans);
    QFETCH(QList<int>, joints);
    MotionDelta first = MotionDelta::capture(m_walk, {{20, 30}}, maskOf(m_walk.jointCount(), {0, 5}));
    test::editAfter(first, 1);
    JointMask mask(m_walk.jointCount());
    for (int j : joints)
        mask.set(j);
    MotionDelta other = MotionDelta::capture(m_walk, spans, mask);
    test::editAfter(other, 2);
    const MotionDelta kept = first;
    QVERIFY(!first.mergeWith(other));
    for (int f = 0; f < first.coveredFrames(); ++f)
        for (int j = 0; j < first.maskedJointCount(); ++j)
            QVERIFY(sameBits(first.after(f, j), kept.after(f, j)));
}

void TestMotionDelta::identity()
{
    MotionDelta delta = MotionDelta::capture(m_walk, {{0, 5}}, maskOf(m_walk.jointCount(), {0}));
    QVERIFY(delta.isIdentity());
    // One bit of one coefficient is a change.
    Eigen::Quaterniond& q = delta.after(0, 0);
    q.coeffs()[0] = std::nextafter(q.coeffs()[0], 2.0);
    QVERIFY(!delta.isIdentity());
    // So is the sign of a zero: -0.0 == 0.0, but undo restores bits.
    Motion rest = m_walk;
    rest.rotation(0, 1) = Eigen::Quaterniond(1.0, 0.0, 0.0, 0.0);
    MotionDelta zero = MotionDelta::capture(rest, {{0, 1}}, maskOf(m_walk.jointCount(), {1}));
    zero.after(0, 0) = Eigen::Quaterniond(1.0, -0.0, 0.0, 0.0);
    QVERIFY(zero.after(0, 0).coeffs() == zero.before(0, 0).coeffs());
    QVERIFY(!zero.isIdentity());
    MotionDelta moved = MotionDelta::capture(m_walk, {{0, 5}}, maskOf(m_walk.jointCount(), {0}));
    moved.afterTranslation(2, 0).x() += 1.0;
    QVERIFY(!moved.isIdentity());
    QVERIFY(MotionDelta().isIdentity());
    QVERIFY(MotionDelta().empty());
}

void TestMotionDelta::byteSizeFollowsFramesTimesJoints_data()
{
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("joints");
    QTest::newRow("10 x 1") << 10 << 1;
    QTest::newRow("100 x 1") << 100 << 1;
    QTest::newRow("100 x 10") << 100 << 10;
    QTest::newRow("500 x 30") << 500 << 30;
}

void TestMotionDelta::byteSizeFollowsFramesTimesJoints()
{
    QFETCH(int, frames);
    QFETCH(int, joints);
    JointMask mask(m_walk.jointCount());
    for (int j = 1; j <= joints; ++j)  // no root: rotations only
        mask.set(j % m_walk.jointCount());
    const MotionDelta delta = MotionDelta::capture(m_walk, {{0, frames}}, mask);
    const std::size_t payload = std::size_t(frames) * joints * 2 * sizeof(Eigen::Quaterniond);
    // Besides the before and after values only per-joint tables (a few ints
    // per skeleton joint) and the spans: nothing that grows with the clip.
    const std::size_t overhead = std::size_t(m_walk.jointCount()) * 4 * sizeof(int) + 256;
    QVERIFY2(delta.byteSize() >= payload, qPrintable(QString::number(delta.byteSize())));
    QVERIFY2(delta.byteSize() <= payload + overhead, qPrintable(QString::number(delta.byteSize())));

    // A root translation adds its two vectors per frame.
    mask.set(0);
    const MotionDelta withRoot = MotionDelta::capture(m_walk, {{0, frames}}, mask);
    const int masked = withRoot.maskedJointCount();
    const std::size_t rootPayload =
        std::size_t(frames) * (masked * 2 * sizeof(Eigen::Quaterniond) + 2 * sizeof(Eigen::Vector3d));
    QVERIFY(withRoot.byteSize() >= rootPayload);
    QVERIFY(withRoot.byteSize() <= rootPayload + overhead);
}

void TestMotionDelta::mismatchedMotionUntouched()
{
    MotionDelta delta = MotionDelta::capture(m_walk, {{500, 99}}, JointMask::all(m_walk.jointCount()));
    test::editAfter(delta, 3);
    // A shorter clip: the delta's frames are not all there, so nothing is written.
    Motion shorter = m_walk.slice(0, 550);
    const Motion before = shorter;
    delta.applyAfter(shorter);
    QVERIFY(sameMotionBits(shorter, before));
    // Another skeleton.
    Motion other = test::loadClip("run_cmu_02_03_iclone.bvh");
    const Motion otherBefore = other;
    MotionDelta small = MotionDelta::capture(m_walk, {{0, 10}}, JointMask::all(m_walk.jointCount()));
    test::editAfter(small, 4);
    small.applyAfter(other);
    QVERIFY(sameMotionBits(other, otherBefore));
}

QTEST_GUILESS_MAIN(TestMotionDelta)
#include "test_motiondelta.moc"
