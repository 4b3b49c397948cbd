// The parallel runtime (runtime/parallel.h): pieces that follow the problem
// and not the threads, every piece run once whoever asks and however loops
// nest, limits that hold, exceptions and background jobs that reach their
// caller.

#include <runtime/parallel.h>

#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

using namespace kinema;
using namespace kinema::runtime;

namespace {

using Piece = std::pair<long, long>;

// The pieces a loop of `count` items in `grain`s ran, in order.
std::vector<Piece> piecesOf(long count, long grain)
{
    std::mutex mutex;
    std::vector<Piece> pieces;
    parallelFor(count, grain, [&](long begin, long end) {
        const std::lock_guard lock(mutex);
        pieces.emplace_back(begin, end);
    });
    std::sort(pieces.begin(), pieces.end());
    return pieces;
}

// The threads a loop's pieces ran on, each piece long enough for every
// worker to take some.
std::set<std::thread::id> threadsOf(long pieces)
{
    std::mutex mutex;
    std::set<std::thread::id> threads;
    runTasks(pieces, [&](long) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        const std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
    });
    return threads;
}

}  // namespace

class TestParallel : public QObject {
    Q_OBJECT

private slots:
    void piecesFollowTheProblem_data();
    void piecesFollowTheProblem();
    void grainsFollowTheCost();
    void everyPieceRunsOnce();
    void limitsHold();
    void loopsUseTheCores();
    void nestedAndConcurrentLoops();
    void exceptionsReachTheCaller();
    void backgroundJobs();
};

void TestParallel::piecesFollowTheProblem_data()
{
    QTest::addColumn<long>("count");
    QTest::addColumn<long>("grain");
    QTest::newRow("empty") << 0L << 7L;
    QTest::newRow("one item") << 1L << 7L;
    QTest::newRow("one piece") << 7L << 7L;
    QTest::newRow("short last piece") << 1000L << 64L;
    QTest::newRow("grain 1") << 300L << 1L;
    QTest::newRow("grain 0 is 1") << 5L << 0L;
    QTest::newRow("grain beyond count") << 10L << 100L;
}

void TestParallel::piecesFollowTheProblem()
{
    QFETCH(long, count);
    QFETCH(long, grain);
    const long g = std::max(grain, 1L);
    std::vector<Piece> expected;
    for (long begin = 0; begin < count; begin += g)
        expected.emplace_back(begin, std::min(count, begin + g));
    QCOMPARE(pieceCount(count, grain), static_cast<long>(expected.size()));
    QVERIFY(piecesOf(count, grain) == expected);
    for (int threads : {1, 2, 3}) {
        const ThreadLimit limit(threads);
        QVERIFY(piecesOf(count, grain) == expected);
    }
}

void TestParallel::grainsFollowTheCost()
{
    // Small work is one piece; large work is cut into pieces of at least
    // kMinimumPieceCost, never more than kMaximumPieces of them.
    QCOMPARE(grainFor(1000, 1.0), 1000L);
    QCOMPARE(grainFor(100, kMinimumPieceCost), 2L);
    QCOMPARE(grainFor(6400, kMinimumPieceCost), 100L);
    QCOMPARE(pieceCount(6400, 100), kMaximumPieces);
    for (long count : {2L, 17L, 1000L, 49060L, 10000000L})
        for (double cost : {0.0, 1.0, 40.0 * 38, 1e5, 1e9}) {
            const long grain = grainFor(count, cost);
            QVERIFY(grain >= 1 && grain <= count);
            QVERIFY(pieceCount(count, grain) <= kMaximumPieces);
            if (pieceCount(count, grain) > 1 && cost > 0.0)
                QVERIFY(grain * cost >= kMinimumPieceCost || grain * kMaximumPieces >= count);
            // A function of the problem alone.
            const ThreadLimit limit(1);
            QCOMPARE(grainFor(count, cost), grain);
        }
    QCOMPARE(grainFor(0, 1.0), 1L);
    QCOMPARE(grainFor(10, std::numeric_limits<double>::quiet_NaN()), 10L);
}

void TestParallel::everyPieceRunsOnce()
{
    for (long pieces : {1L, 2L, 3L, 7L, 64L, 1000L})
        for (int repeat = 0; repeat < 100; ++repeat) {
            std::vector<std::atomic<int>> runs(static_cast<size_t>(pieces));
            runTasks(pieces, [&](long i) { ++runs[static_cast<size_t>(i)]; });
            for (const auto& r : runs)
                QCOMPARE(r.load(), 1);
        }
}

void TestParallel::limitsHold()
{
    const int all = concurrency();
    QVERIFY(all >= 1);
    {
        const ThreadLimit one(1);
        QCOMPARE(concurrency(), 1);
        // One thread: the caller's, in the pieces' order.
        std::vector<long> order;
        const std::thread::id caller = std::this_thread::get_id();
        bool elsewhere = false;
        runTasks(50, [&](long i) {
            order.push_back(i);
            elsewhere |= std::this_thread::get_id() != caller;
        });
        QVERIFY(!elsewhere);
        for (long i = 0; i < 50; ++i)
            QCOMPARE(order[static_cast<size_t>(i)], i);
        {
            // A nested limit cannot raise it.
            const ThreadLimit more(8);
            QCOMPARE(concurrency(), 1);
        }
        QCOMPARE(concurrency(), 1);
    }
    QCOMPARE(concurrency(), all);
    if (all >= 2) {
        const ThreadLimit two(2);
        QCOMPARE(concurrency(), 2);
        QVERIFY(threadsOf(32).size() <= 2);
    }
    const ThreadLimit none(0);  // taken as 1
    QCOMPARE(concurrency(), 1);
}

void TestParallel::loopsUseTheCores()
{
    if (concurrency() < 2)
        QSKIP("one core");
    QVERIFY(threadsOf(64).size() >= 2);
}

void TestParallel::nestedAndConcurrentLoops()
{
    // Two callers at once, each loop nesting another: every item is counted
    // once, whichever threads run them.
    constexpr long kItems = 1000;
    auto sumOfSquares = [] {
        std::vector<long> parts(8, 0);
        parallelFor(8, 1, [&](long lo, long hi) {
            for (long part = lo; part < hi; ++part) {
                std::atomic<long> inner{0};
                parallelFor(kItems, 10, [&](long a, long b) {
                    long s = 0;
                    for (long i = a; i < b; ++i)
                        s += i * i;
                    inner += s;
                });
                parts[static_cast<size_t>(part)] = inner;
            }
        });
        long total = 0;
        for (long p : parts)
            total += p;
        return total;
    };
    long expected = 0;
    for (long i = 0; i < kItems; ++i)
        expected += 8 * i * i;
    for (int repeat = 0; repeat < 20; ++repeat) {
        long other = 0;
        BackgroundJob second([&] { other = sumOfSquares(); });
        const long mine = sumOfSquares();
        second.wait();
        QCOMPARE(mine, expected);
        QCOMPARE(other, expected);
    }
}

void TestParallel::exceptionsReachTheCaller()
{
    for (int threads : {1, 2}) {
        const ThreadLimit limit(threads);
        std::atomic<int> ran{0};
        bool caught = false;
        try {
            runTasks(64, [&](long i) {
                ++ran;
                if (i == 5)
                    throw std::runtime_error("piece 5");
            });
        } catch (const std::runtime_error& e) {
            caught = QByteArray(e.what()) == "piece 5";
        }
        QVERIFY(caught);
        QVERIFY(ran >= 1 && ran <= 64);
        // The runtime still works afterwards.
        std::atomic<int> after{0};
        runTasks(64, [&](long) { ++after; });
        QCOMPARE(after.load(), 64);
    }
}

void TestParallel::backgroundJobs()
{
    // The job runs beside the caller, which can poll it.
    std::atomic<bool> release{false};
    std::thread::id ranOn;
    BackgroundJob job([&] {
        ranOn = std::this_thread::get_id();
        while (!release)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    QVERIFY(!job.finished());
    release = true;
    QTRY_VERIFY(job.finished());
    job.wait();
    QVERIFY(ranOn != std::this_thread::get_id());

    // What it throws comes out of wait(), once.
    BackgroundJob failing([] { throw std::runtime_error("disk on fire"); });
    bool caught = false;
    try {
        failing.wait();
    } catch (const std::runtime_error& e) {
        caught = QByteArray(e.what()) == "disk on fire";
    }
    QVERIFY(caught);
    failing.wait();

    // It inherits its starter's limit, and its loops run.
    const ThreadLimit one(1);
    int inside = 0;
    long sum = 0;
    BackgroundJob limited([&] {
        inside = concurrency();
        parallelFor(100, 7, [&](long a, long b) {
            for (long i = a; i < b; ++i)
                sum += i;
        });
    });
    limited.wait();
    QCOMPARE(inside, 1);
    QCOMPARE(sum, 4950L);

    // The destructor waits for work nobody waited for.
    std::atomic<bool> done{false};
    {
        BackgroundJob unattended([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            done = true;
        });
    }
    QVERIFY(done);
}

QTEST_GUILESS_MAIN(TestParallel)
#include "test_parallel.moc"
