// The synthesis module's worker pool (intern/projparallel.h): every piece
// runs exactly once, whoever asks and however the jobs nest.

#include <synthesis/intern/projparallel.h>

#include <QTest>

#include <atomic>
#include <numeric>
#include <thread>
#include <vector>

using namespace kinema::detail;

class TestWorkerPool : public QObject {
    Q_OBJECT

private slots:
    void everyPieceRunsOnce();
    void moreThreadsThanWorkers();
    void nestedAndConcurrentJobsFallBackToTheCaller();
};

void TestWorkerPool::everyPieceRunsOnce()
{
    for (int threads = 1; threads <= hardwareThreads(); ++threads)
        for (int repeat = 0; repeat < 200; ++repeat) {
            std::vector<std::atomic<int>> runs(static_cast<size_t>(threads));
            onThreads(threads, [&](int t) { ++runs[static_cast<size_t>(t)]; });
            for (const auto& r : runs)
                QCOMPARE(r.load(), 1);
        }
}

void TestWorkerPool::moreThreadsThanWorkers()
{
    const int threads = hardwareThreads() + 3;
    std::vector<std::atomic<int>> runs(static_cast<size_t>(threads));
    onThreads(threads, [&](int t) { ++runs[static_cast<size_t>(t)]; });
    for (const auto& r : runs)
        QCOMPARE(r.load(), 1);
}

void TestWorkerPool::nestedAndConcurrentJobsFallBackToTheCaller()
{
    // Two callers at once, each job nesting another: the pool serves one,
    // the rest run on their callers, and every item is counted once.
    constexpr int kItems = 1000;
    auto sumOfSquares = [] {
        std::vector<long> parts(8, 0);
        parallelRanges(8, 1e6, [&](int lo, int hi) {
            for (int part = lo; part < hi; ++part) {
                std::atomic<long> inner{0};
                parallelRanges(kItems, 1e6, [&](int a, int b) {
                    long s = 0;
                    for (int i = a; i < b; ++i)
                        s += static_cast<long>(i) * i;
                    inner += s;
                });
                parts[static_cast<size_t>(part)] = inner;
            }
        });
        return std::accumulate(parts.begin(), parts.end(), 0L);
    };
    long expected = 0;
    for (int i = 0; i < kItems; ++i)
        expected += 8L * i * i;
    long other = 0;
    std::thread second([&] { other = sumOfSquares(); });
    const long mine = sumOfSquares();
    second.join();
    QCOMPARE(mine, expected);
    QCOMPARE(other, expected);
}

QTEST_GUILESS_MAIN(TestWorkerPool)
#include "test_workerpool.moc"
