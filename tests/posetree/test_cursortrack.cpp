#include <posetree/cursortrack.h>

#include <QTest>

#include <cmath>
#include <cstdint>
#include <limits>

using namespace kinema;

namespace {

// splitmix64: the same numbers on every standard library.
struct Random {
    uint64_t state;
    double uniform()
    {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }
};

CursorTrack wigglyTrack(int keys, double secondsPerFrame, uint64_t seed)
{
    Random random{seed};
    std::vector<double> times;
    std::vector<Eigen::Vector3d> positions;
    for (int f = 0; f < keys; ++f) {
        times.push_back(CursorTrack::frameTime(f, secondsPerFrame));
        positions.emplace_back(random.uniform() * 10 - 5, std::sin(0.1 * f) * 1e3, random.uniform() * 1e-3);
    }
    return CursorTrack(times, positions);
}

}  // namespace

class TestCursorTrack : public QObject {
    Q_OBJECT

private slots:
    void exactAtKeyTimes_data()
    {
        QTest::addColumn<double>("secondsPerFrame");
        QTest::newRow("30 fps") << 1.0 / 30.0;
        QTest::newRow("120 fps") << 1.0 / 120.0;
        QTest::newRow("0.0083333") << 0.0083333;
    }
    void exactAtKeyTimes()
    {
        QFETCH(double, secondsPerFrame);
        const CursorTrack track = wigglyTrack(500, secondsPerFrame, 7);
        QCOMPARE(track.keyCount(), 500);
        for (int f = 0; f < track.keyCount(); ++f) {
            const Eigen::Vector3d p = track.at(CursorTrack::frameTime(f, secondsPerFrame));
            QVERIFY2(p == track.positions()[static_cast<size_t>(f)], qPrintable(QString("key %1").arg(f)));
        }
        // Between keys the path is the C2 spline, continuous across keys.
        const double t = CursorTrack::frameTime(100, secondsPerFrame);
        const double h = secondsPerFrame * 1e-7;
        QVERIFY((track.at(t - h) - track.at(t + h)).norm() < 1e-3);
    }

    void dropsBadKeys()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        CursorTrack track({0.0, 1.0, 1.0, 0.5, nan, 2.0, 3.0},
                          {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(9, 9, 9),
                           Eigen::Vector3d(9, 9, 9), Eigen::Vector3d(9, 9, 9), Eigen::Vector3d(nan, 0, 0),
                           Eigen::Vector3d(3, 0, 0)});
        QCOMPARE(track.keyCount(), 3);
        QCOMPARE(track.times(), (std::vector<double>{0.0, 1.0, 3.0}));
        QCOMPARE(track.at(3.0), Eigen::Vector3d(3, 0, 0));
        QVERIFY(track.at(nan).allFinite());
        QCOMPARE(CursorTrack().at(1.0), Eigen::Vector3d::Zero());
    }

    void setKeyPositionKeepsTime()
    {
        CursorTrack track({0.0, 1.0, 2.0},
                          {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0)});
        track.setKeyPosition(1, Eigen::Vector3d(1, 5, 0));
        QCOMPARE(track.at(1.0), Eigen::Vector3d(1, 5, 0));
        QVERIFY(track.at(0.5).y() > 0.0);
        track.setKeyPosition(7, Eigen::Vector3d(0, 0, 0));  // ignored
        track.setKeyPosition(0, Eigen::Vector3d(std::nan(""), 0, 0));
        QCOMPARE(track.at(0.0), Eigen::Vector3d(0, 0, 0));
    }

    void identityTimingWhenEmpty()
    {
        const CursorTrack track = wigglyTrack(10, 0.1, 3);
        QVERIFY(track.timingPlayTimes().empty());
        for (double t : {-1.0, 0.0, 0.25, 0.9, 5.0})
            QCOMPARE(track.pathTime(t), t);
        QCOMPARE(track.startTime(), 0.0);
        QCOMPARE(track.endTime(), track.times().back());
    }

    void timingRefusesBadCurves_data()
    {
        QTest::addColumn<std::vector<double>>("play");
        QTest::addColumn<std::vector<double>>("path");
        QTest::newRow("sizes") << std::vector<double>{0, 1} << std::vector<double>{0};
        QTest::newRow("play not increasing") << std::vector<double>{0, 1, 1} << std::vector<double>{0, 1, 2};
        QTest::newRow("path decreasing") << std::vector<double>{0, 1, 2} << std::vector<double>{0, 2, 1};
        QTest::newRow("nan") << std::vector<double>{0, std::nan("")} << std::vector<double>{0, 1};
        QTest::newRow("inf") << std::vector<double>{0, 1} << std::vector<double>{0, HUGE_VAL};
    }
    void timingRefusesBadCurves()
    {
        QFETCH(std::vector<double>, play);
        QFETCH(std::vector<double>, path);
        CursorTrack track = wigglyTrack(10, 0.1, 3);
        QVERIFY(track.setTiming({0.0, 2.0}, {0.0, 1.0}));
        QVERIFY(!track.setTiming(play, path));
        QCOMPARE(track.timingPlayTimes(), (std::vector<double>{0.0, 2.0}));  // left as it was
        QVERIFY(track.setTiming({}, {}));
        QCOMPARE(track.pathTime(0.37), 0.37);
    }

    // Retiming never runs backwards, even with wildly uneven steps where a
    // plain cubic spline through the same points overshoots.
    void timingIsMonotone_data()
    {
        QTest::addColumn<quint64>("seed");
        for (quint64 seed = 1; seed <= 5; ++seed)
            QTest::newRow(qPrintable(QString("seed %1").arg(seed))) << seed;
    }
    void timingIsMonotone()
    {
        QFETCH(quint64, seed);
        Random random{seed};
        std::vector<double> play{0.0}, path{0.0};
        for (int i = 0; i < 12; ++i) {
            play.push_back(play.back() + 0.01 + random.uniform());
            // Alternating nearly flat and steep steps.
            path.push_back(path.back() + (i % 2 ? 1e-4 : 3.0) * (0.1 + random.uniform()));
        }
        CursorTrack track = wigglyTrack(40, 0.25, seed);
        QVERIFY(track.setTiming(play, path));
        for (size_t i = 0; i < play.size(); ++i)
            QCOMPARE(track.pathTime(play[i]), path[i]);  // exact at the timing points
        double previous = -std::numeric_limits<double>::infinity();
        for (double t = -1.0; t <= play.back() + 1.0; t += 1e-3) {
            const double s = track.pathTime(t);
            QVERIFY2(s >= previous, qPrintable(QString("runs backwards at %1").arg(t)));
            previous = s;
        }
        // startTime/endTime invert the timing: the first and last keys' path
        // times are reached there, wherever the keys sit on the curve.
        for (double last : {path[1] * 0.5 + 1e-3, path[5] + 0.3, path[6] + 1e-5, path.back(), path.back() + 2.0}) {
            CursorTrack keyed({path[1] * 0.5, last}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()});
            QVERIFY(keyed.setTiming(play, path));
            QVERIFY(std::abs(keyed.pathTime(keyed.startTime()) - path[1] * 0.5) < 1e-9);
            QVERIFY2(std::abs(keyed.pathTime(keyed.endTime()) - last) < 1e-9,
                     qPrintable(QString("%1 -> %2").arg(last).arg(keyed.pathTime(keyed.endTime()))));
            QVERIFY(keyed.startTime() < keyed.endTime());
        }
    }

    void startAndEndThroughInverseTiming()
    {
        CursorTrack track = wigglyTrack(11, 0.1, 9);  // path times 0 .. 1
        QVERIFY(track.setTiming({0.0, 2.0, 4.0}, {0.0, 0.2, 1.0}));
        QCOMPARE(track.startTime(), 0.0);
        QCOMPARE(track.endTime(), 4.0);  // the last key, reached at play time 4 exactly
        QVERIFY(track.setTiming({1.0, 3.0}, {CursorTrack::frameTime(1, 0.1), CursorTrack::frameTime(5, 0.1)}));
        QVERIFY(std::abs(track.pathTime(track.startTime()) - 0.0) < 1e-12);
        QVERIFY(std::abs(track.pathTime(track.endTime()) - 1.0) < 1e-12);
        QVERIFY(track.startTime() < 1.0 && track.endTime() > 3.0);
        // Keys are reached bit-exactly at the play times that map to their path times.
        QCOMPARE(track.at(1.0), track.positions()[1]);
        QCOMPARE(track.at(3.0), track.positions()[5]);
        QCOMPARE(track.atPathTime(CursorTrack::frameTime(7, 0.1)), track.positions()[7]);
    }
};

QTEST_GUILESS_MAIN(TestCursorTrack)
#include "test_cursortrack.moc"
