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
    QTest::addColumn<double>("before");  // override; -1 auto
    QTest::addColumn<double>("after");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("end");
    // Key frames 0, 20, 50, 100 of a 120-frame clip.
    QTest::newRow("auto, halfway both sides") << 20 << -1.0 << -1.0 << 10.0 << 35.0;
    QTest::newRow("first key: from the clip's start") << 0 << -1.0 << -1.0 << 0.0 << 10.0;
    QTest::newRow("last key: to the clip's end") << 100 << -1.0 << -1.0 << 75.0 << 119.0;
    QTest::newRow("before moved") << 50 << 5.0 << -1.0 << 45.0 << 75.0;
    QTest::newRow("after moved") << 50 << -1.0 << 2.5 << 35.0 << 52.5;
    QTest::newRow("both moved, clipped") << 50 << 100.0 << 100.0 << 0.0 << 119.0;
    QTest::newRow("zero-width bar") << 50 << 0.0 << 0.0 << 50.0 << 50.0;
    QTest::newRow("not a key frame") << 30 << -1.0 << -1.0 << 25.0 << 40.0;
}

void TestClip::resolvedBar()
{
    QFETCH(int, frame);
    QFETCH(double, before);
    QFETCH(double, after);
    QFETCH(double, start);
    QFETCH(double, end);
    KeyPoseSet set;
    set.frames = {0, 20, 50, 100};
    if (before >= 0.0 || after >= 0.0)
        set.bars[frame] = {before, after};
    const DisplacementKey key = set.resolvedBar(frame, 120);
    QCOMPARE(key.key, double(frame));
    QCOMPARE(key.start, start);
    QCOMPARE(key.end, end);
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
    QCOMPARE(clip.keyPoses.resolvedBar(0, 0).end, 0.0);
}

QTEST_GUILESS_MAIN(TestClip)
#include "test_clip.moc"
