#include "testdata.h"

#include <document/clip.h>

#include <QTest>

using namespace kinema;

class TestClip : public QObject {
    Q_OBJECT

private slots:
    void indexOf();
    void resolvedBar_data();
    void resolvedBar();
    void editBarsHoldBetweenNeighbours();
    void equality();
    void prepare();
    void prepareReportsProgress();
    void prepareCancelled();
    void prepareEmptyMotion();
};

void TestClip::indexOf()
{
    KeyPoseSet set;
    set.frames = {0, 20, 50, 100};
    QCOMPARE(set.indexOf(0), 0);
    QCOMPARE(set.indexOf(50), 2);
    QCOMPARE(set.indexOf(100), 3);
    QCOMPARE(set.indexOf(21), -1);
    QCOMPARE(set.indexOf(-1), -1);
    QCOMPARE(set.indexOf(1000), -1);
    QCOMPARE(KeyPoseSet().indexOf(0), -1);
}

void TestClip::resolvedBar_data()
{
    QTest::addColumn<int>("frame");
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("before");  // override; -1 auto
    QTest::addColumn<double>("after");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("end");
    // The arm swings with extremes at 48, 144, 240, 336, ... (600 frames);
    // key frames 48, 144, 192, 240, 300.
    QTest::newRow("auto at an extreme: to the opposite extremes") << 144 << 1 << -1.0 << -1.0 << 48.0 << 240.0;
    QTest::newRow("auto mid-swing: to the extremes either side") << 192 << 1 << -1.0 << -1.0 << 144.0 << 240.0;
    QTest::newRow("auto, the whole pose") << 192 << -1 << -1.0 << -1.0 << 144.0 << 240.0;
    QTest::newRow("auto, a still joint: a second either way") << 192 << 0 << -1.0 << -1.0 << 72.0 << 312.0;
    QTest::newRow("first frames: from the clip's start") << 48 << 1 << -1.0 << -1.0 << 0.0 << 144.0;
    QTest::newRow("before moved") << 240 << 1 << 5.0 << -1.0 << 235.0 << 336.0;
    QTest::newRow("after moved") << 240 << 1 << -1.0 << 2.5 << 144.0 << 242.5;
    QTest::newRow("both moved, clipped") << 300 << 1 << 400.0 << 400.0 << 0.0 << 599.0;
    QTest::newRow("zero-width bar") << 300 << 1 << 0.0 << 0.0 << 300.0 << 300.0;
    QTest::newRow("not a key frame") << 200 << 1 << -1.0 << -1.0 << 144.0 << 240.0;
}

void TestClip::resolvedBar()
{
    QFETCH(int, frame);
    QFETCH(int, joint);
    QFETCH(double, before);
    QFETCH(double, after);
    QFETCH(double, start);
    QFETCH(double, end);
    const Motion motion = test::swingMotion(600, 1.6, 30.0);
    KeyPoseSet set;
    set.frames = {48, 144, 192, 240, 300};
    if (before >= 0.0 || after >= 0.0)
        set.bars[frame] = {before, after};
    const DisplacementKey key = set.resolvedBar(frame, motion, joint);
    QCOMPARE(key.key, double(frame));
    QCOMPARE(key.start, start);
    QCOMPARE(key.end, end);
}

void TestClip::editBarsHoldBetweenNeighbours()
{
    const Motion motion = test::swingMotion(600, 1.6, 30.0);
    KeyPoseSet set;
    set.frames = {48, 144, 192, 240, 450};
    // 144 (48..240) and 192 (144..240), neighbours, hold between them; 450
    // stands alone.
    std::vector<DisplacementKey> bars = set.editBars({144, 192, 450}, motion, 1);
    QCOMPARE(int(bars.size()), 3);
    QCOMPARE(bars[0].start, 48.0);
    QCOMPARE(bars[0].end, 192.0);
    QCOMPARE(bars[1].start, 144.0);
    QCOMPARE(bars[1].end, 240.0);
    QCOMPARE(bars[2].start, 420.0);  // 432 is 18 frames back: the quarter-second floor
    QCOMPARE(bars[2].end, 528.0);
    // 48 (0..144) and 192 (144..240), another key pose between them, and
    // 0.8 s apart, would both weigh at 144: they meet there instead. 144 and
    // 240 (48..240, 144..336) overlap from 144 to 240 and meet at 192.
    bars = set.editBars({48, 192}, motion, 1);
    QCOMPARE(bars[0].end, 144.0);
    QCOMPARE(bars[1].start, 144.0);
    bars = set.editBars({144, 240}, motion, 1);
    QCOMPARE(bars[0].end, 192.0);
    QCOMPARE(bars[1].start, 192.0);
    QCOMPARE(bars[0].start, 48.0);
    QCOMPARE(bars[1].end, 336.0);
    // Not neighbours but closer than half a second: they hold.
    set.frames = {48, 144, 150, 170, 240};
    bars = set.editBars({144, 170}, motion, 1);
    QCOMPARE(bars[0].end, 170.0);
    QCOMPARE(bars[1].start, 144.0);
    set.frames = {48, 144, 192, 240, 450};
    // A bar the user dragged is not moved to hold.
    set.bars[192] = {10.0, -1.0};
    bars = set.editBars({144, 192}, motion, 1);
    QCOMPARE(bars[0].end, 240.0);
    QCOMPARE(bars[1].start, 182.0);
    // Every key's bar, the selected ones held.
    set.bars.clear();
    const std::vector<DisplacementKey> all = set.allBars({144, 192}, motion, 1);
    QCOMPARE(int(all.size()), 5);
    QCOMPARE(all[1].end, 192.0);
    QCOMPARE(all[2].start, 144.0);
    QCOMPARE(all[3].start, 144.0);  // 240, unselected, keeps its own ends
    QCOMPARE(all[3].end, 336.0);
}

void TestClip::equality()
{
    KeyPoseSet a;
    a.frames = {0, 5};
    KeyPoseSet b = a;
    QVERIFY(a == b);
    b.target = KeyPoseTarget::count(5);
    QVERIFY(!(a == b));
    b = a;
    b.bars[5] = {1.0, 2.0};
    QVERIFY(!(a == b));
    b = a;
    b.method = KeyPoseMethod::Cluster;
    QVERIFY(!(a == b));
    QVERIFY(IntervalBar().isAuto());
    QVERIFY(!(IntervalBar{1.0, -1.0}.isAuto()));
}

void TestClip::prepare()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    bool cancelled = true;
    const Clip clip = prepareClip(motion, QStringLiteral("walk"), QStringLiteral("/data/walk.bvh"), {}, &cancelled);
    QVERIFY(!cancelled);
    QCOMPARE(clip.name, QStringLiteral("walk"));
    QCOMPARE(clip.sourcePath, QStringLiteral("/data/walk.bvh"));
    QCOMPARE(clip.motion.frameCount(), motion.frameCount());
    QCOMPARE(clip.keyPoses.method, KeyPoseMethod::Features);
    QCOMPARE(clip.keyPoses.target.kind, KeyPoseTarget::Kind::Ratio);
    QCOMPARE(clip.keyPoses.target.value, 0.05);
    KeyPoseOptions options;
    options.target = KeyPoseTarget::ratio(0.05);
    QCOMPARE(clip.keyPoses.frames, KeyPoseExtractor::features(motion, options));
    QCOMPARE(int(clip.keyPoses.frames.size()), KeyPoseExtractor::countForRatio(motion.frameCount(), 0.05));
    QVERIFY(clip.keyPoses.bars.empty());
    QVERIFY(clip.limits == JointLimits::fromMotion(motion));
    const Ground ground = estimateGround(motion);
    QCOMPARE(clip.ground.upAxis, ground.upAxis);
    QCOMPARE(clip.ground.upSign, ground.upSign);
    QCOMPARE(clip.ground.floorHeight, ground.floorHeight);
}

void TestClip::prepareReportsProgress()
{
    std::vector<double> reported;
    const Clip clip = prepareClip(test::loadClip("walk_cmu_05_01.bvh"), {}, {}, [&](double f) {
        reported.push_back(f);
        return true;
    });
    QVERIFY(reported.size() >= 2);
    QVERIFY(std::is_sorted(reported.begin(), reported.end()));
    QCOMPARE(reported.back(), 1.0);
    QVERIFY(reported.front() >= 0.0);
    QVERIFY(!clip.keyPoses.frames.empty());
}

void TestClip::prepareCancelled()
{
    const Motion motion = test::loadClip("walk_cmu_05_01.bvh");
    // Cancelled at the first report (before key poses) and at the second,
    // the first the key pose extraction makes.
    for (int cancelAt : {0, 1}) {
        int calls = 0;
        bool cancelled = false;
        const Clip clip = prepareClip(
            motion, QStringLiteral("walk"), {}, [&](double) { return calls++ < cancelAt; }, &cancelled);
        QVERIFY(cancelled);
        QVERIFY(clip.keyPoses.frames.empty());
        QCOMPARE(clip.motion.frameCount(), motion.frameCount());  // the clip itself is whole
        QCOMPARE(clip.limits.jointCount(), motion.jointCount());
    }
}

void TestClip::prepareEmptyMotion()
{
    bool cancelled = true;
    const Clip clip = prepareClip(Motion(), QStringLiteral("empty"), {}, {}, &cancelled);
    QVERIFY(!cancelled);
    QVERIFY(clip.keyPoses.frames.empty());
    QCOMPARE(clip.keyPoses.resolvedBar(0, clip.motion, -1).end, 0.0);
}

QTEST_GUILESS_MAIN(TestClip)
#include "test_clip.moc"
