#include "testdata.h"

#include <analysis/movementspan.h>
#include <motion/skeleton.h>

#include <QTest>

#include <cmath>

using namespace kinema;

using test::swingMotion;

class TestMovementSpan : public QObject {
    Q_OBJECT

private slots:
    void spansToTheNeighbouringTurningPoints_data();
    void spansToTheNeighbouringTurningPoints();
    void captureJitterIsNoTurn();
    void floorAndCeilingAreTimes();
    void stillJointSpansTheCeiling();
    void clipEndsBound();
    void wholePoseFollowsTheMovingJoint();
    void realArmsSpanTheirSwing();
    void degenerateInput();
};

void TestMovementSpan::spansToTheNeighbouringTurningPoints_data()
{
    QTest::addColumn<int>("key");
    QTest::addColumn<int>("before");
    QTest::addColumn<int>("after");
    // Period 1.6 s: extremes every 0.8 s (96 frames) at 48, 144, 240, ...,
    // zero crossings halfway between.
    QTest::newRow("key at an extreme: to the opposite extremes") << 144 << 96 << 96;
    QTest::newRow("key mid-swing: to the extremes either side") << 192 << 48 << 48;
    QTest::newRow("key off-centre") << 210 << 66 << 30;
}

void TestMovementSpan::spansToTheNeighbouringTurningPoints()
{
    QFETCH(int, key);
    QFETCH(int, before);
    QFETCH(int, after);
    const Motion motion = swingMotion(600, 1.6, 30.0);
    const MovementSpan span = MovementSpanFinder::find(motion, 1, key);
    QCOMPARE(span.before, before);
    QCOMPARE(span.after, after);
}

void TestMovementSpan::captureJitterIsNoTurn()
{
    // Half a degree of noise on a 30 degree swing must not stop the span at
    // a false maximum a few frames out.
    const Motion motion = swingMotion(600, 1.6, 30.0, 0.5);
    const MovementSpan span = MovementSpanFinder::find(motion, 1, 192);
    QVERIFY2(std::abs(span.before - 48) <= 4, qPrintable(QString::number(span.before)));
    QVERIFY2(std::abs(span.after - 48) <= 4, qPrintable(QString::number(span.after)));
}

void TestMovementSpan::floorAndCeilingAreTimes()
{
    // A fast shake (period 0.2 s) turns every 12 frames: the floor holds the
    // span to a quarter second whatever the frame rate.
    Motion motion = swingMotion(600, 0.2, 20.0);
    MovementSpan span = MovementSpanFinder::find(motion, 1, 300);
    QCOMPARE(span.before, 30);
    QCOMPARE(span.after, 30);
    motion.setFrameTime(1.0 / 60.0);
    span = MovementSpanFinder::find(motion, 1, 300);
    QCOMPARE(span.before, 15);
    QCOMPARE(span.after, 15);
    MovementSpanOptions options;
    options.floorSeconds = 0.5;
    options.ceilingSeconds = 0.75;
    motion.setFrameTime(1.0 / 120.0);
    span = MovementSpanFinder::find(motion, 1, 300, options);
    QCOMPARE(span.before, 60);
    // A slow swing (period 8 s) turns 4 s away: the ceiling stops it.
    span = MovementSpanFinder::find(swingMotion(2000, 8.0, 40.0), 1, 1000, options);
    QCOMPARE(span.before, 90);
    QCOMPARE(span.after, 90);
}

void TestMovementSpan::stillJointSpansTheCeiling()
{
    const Motion motion = swingMotion(600, 1.6, 0.0);
    const MovementSpan span = MovementSpanFinder::find(motion, 1, 300);
    QCOMPARE(span.before, 120);
    QCOMPARE(span.after, 120);
    // The root never moves either.
    QCOMPARE(MovementSpanFinder::find(motion, 0, 300).after, 120);
}

void TestMovementSpan::clipEndsBound()
{
    const Motion motion = swingMotion(200, 1.6, 30.0);
    MovementSpan span = MovementSpanFinder::find(motion, 1, 10);
    QCOMPARE(span.before, 10);
    span = MovementSpanFinder::find(motion, 1, 199);
    QCOMPARE(span.after, 0);
    span = MovementSpanFinder::find(motion, 1, 0);
    QCOMPARE(span.before, 0);
    // Frames out of the clip are clamped to it.
    span = MovementSpanFinder::find(motion, 1, 5000);
    QCOMPARE(span.after, 0);
}

void TestMovementSpan::wholePoseFollowsTheMovingJoint()
{
    const Motion motion = swingMotion(600, 1.6, 30.0);
    const MovementSpan pose = MovementSpanFinder::find(motion, -1, 192);
    QCOMPARE(pose.before, 48);
    QCOMPARE(pose.after, 48);
    // An index past the skeleton is the whole pose too, not a crash.
    QCOMPARE(MovementSpanFinder::find(motion, 99, 192).after, 48);
}

void TestMovementSpan::realArmsSpanTheirSwing()
{
    // On a real walk, each arm's span at every frame lies within the floor
    // and ceiling, and around a swing's extreme it reaches further than
    // around mid-swing, where the arm moves fastest.
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    const int arm = motion.skeleton().roleJoint(JointRole::RightShoulder);
    QVERIFY(arm >= 0);
    const double fps = 1.0 / motion.frameTime();
    const int floorFrames = int(std::ceil(0.25 * fps)), ceilingFrames = int(std::ceil(1.0 * fps));
    int longest = 0, shortest = motion.frameCount();
    for (int f = ceilingFrames; f < motion.frameCount() - ceilingFrames; f += 7) {
        const MovementSpan span = MovementSpanFinder::find(motion, arm, f);
        QVERIFY(span.before >= floorFrames && span.before <= ceilingFrames);
        QVERIFY(span.after >= floorFrames && span.after <= ceilingFrames);
        longest = std::max(longest, span.before + span.after);
        shortest = std::min(shortest, span.before + span.after);
    }
    QVERIFY2(longest > shortest * 3 / 2, qPrintable(QStringLiteral("%1 vs %2").arg(longest).arg(shortest)));
}

void TestMovementSpan::degenerateInput()
{
    const MovementSpan none = MovementSpanFinder::find(Motion(), 0, 0);
    QCOMPARE(none.before, 0);
    QCOMPARE(none.after, 0);
    Motion motion = swingMotion(50, 1.6, 30.0);
    motion.setFrameTime(std::nan(""));
    const MovementSpan span = MovementSpanFinder::find(motion, 1, 25);  // taken as 30 fps
    QVERIFY(span.before <= 25 && span.after <= 24);
    MovementSpanOptions bad;
    bad.floorSeconds = std::nan("");
    bad.ceilingSeconds = -1.0;
    const MovementSpan clamped = MovementSpanFinder::find(swingMotion(600, 1.6, 30.0), 1, 300, bad);
    QCOMPARE(clamped.before, 0);
    QCOMPARE(clamped.after, 0);
}

QTEST_GUILESS_MAIN(TestMovementSpan)
#include "test_movementspan.moc"
