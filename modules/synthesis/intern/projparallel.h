#pragma once

// Private to the synthesis module: splits independent items over the
// hardware threads. Each item's result must not depend on which thread ran
// it, so the output is the same on one core or eight.

#include <algorithm>
#include <thread>
#include <vector>

namespace kinema::detail {

// `work(lo, hi)` runs items [lo, hi). `costPerItem` is a rough flop count:
// a thread costs tens of microseconds to start, so small jobs stay on one.
template <typename Work> void parallelRanges(int count, double costPerItem, Work&& work)
{
    if (count <= 0)
        return;
    int threads = 1;
    if (static_cast<double>(count) * costPerItem >= 2e5)
        threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
    threads = std::min(threads, count);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back([&, t] {
            work(static_cast<int>(static_cast<long>(count) * t / threads),
                 static_cast<int>(static_cast<long>(count) * (t + 1) / threads));
        });
    work(0, static_cast<int>(static_cast<long>(count) / threads));
    for (auto& thread : pool)
        thread.join();
}

}  // namespace kinema::detail
