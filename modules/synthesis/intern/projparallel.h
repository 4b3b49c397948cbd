#pragma once

// Private to the synthesis module: splits independent items over the
// hardware threads. Each item's result must not depend on which thread ran
// it, so the output is the same on one core or eight.

#include <algorithm>
#include <thread>
#include <vector>

namespace kinema::detail {

// A thread costs tens of microseconds to start: jobs under this many flops
// stay on the calling thread.
constexpr double kMinimumParallelFlops = 2e5;

inline int hardwareThreads()
{
    return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
}

// Threads worth starting for a job of `flops`, at most `limit`.
inline int threadsFor(double flops, int limit)
{
    return flops >= kMinimumParallelFlops ? std::clamp(std::min(hardwareThreads(), limit), 1, 8) : 1;
}

// Runs work(t) for t in [0, threads), work(0) on the calling thread (so a
// progress report from it reaches the caller's thread), and returns when all
// are done.
template <typename Work> void onThreads(int threads, Work&& work)
{
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back([&, t] { work(t); });
    work(0);
    for (auto& thread : pool)
        thread.join();
}

// `work(lo, hi)` runs items [lo, hi). `costPerItem` is a rough flop count.
template <typename Work> void parallelRanges(int count, double costPerItem, Work&& work)
{
    if (count <= 0)
        return;
    const int threads = std::min(threadsFor(static_cast<double>(count) * costPerItem, count), count);
    onThreads(threads, [&](int t) {
        work(static_cast<int>(static_cast<long>(count) * t / threads),
             static_cast<int>(static_cast<long>(count) * (t + 1) / threads));
    });
}

}  // namespace kinema::detail
