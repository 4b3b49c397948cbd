#pragma once

// Private to the synthesis module: splits independent items over the
// hardware threads. Each item's result must not depend on which thread ran
// it, so the output is the same on one core or eight.

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace kinema::detail {

// A job under this many flops stays on the calling thread: handing it to a
// worker costs a few microseconds.
constexpr double kMinimumParallelFlops = 2e5;

inline int hardwareThreads()
{
    return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
}

// Threads worth using for a job of `flops`, at most `limit`.
inline int threadsFor(double flops, int limit)
{
    return flops >= kMinimumParallelFlops ? std::clamp(std::min(hardwareThreads(), limit), 1, 8) : 1;
}

// Workers that live as long as the process. A swarm or a solve asks for
// threads hundreds of times a second; starting them afresh each time cost
// more than the work on the machines we measure on (a new thread's stack
// and heap arena fault their pages in again, and freeing them flushes TLBs
// on every core).
class WorkerPool {
public:
    explicit WorkerPool(int workers)
    {
        for (int w = 0; w < workers; ++w)
            m_threads.emplace_back([this, w] { serve(w); });
    }
    ~WorkerPool()
    {
        {
            std::lock_guard lock(m_mutex);
            m_stopping = true;
        }
        m_wake.notify_all();
        for (auto& thread : m_threads)
            thread.join();
    }
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int workers() const { return static_cast<int>(m_threads.size()); }

    // Runs work(t) for t in [0, threads): t = 0 on the caller, the rest on
    // workers. Returns false, having run nothing, when the pool is busy (a
    // caller on another thread, or work nested inside a job).
    bool run(int threads, const std::function<void(int)>& work)
    {
        std::unique_lock busy(m_busy, std::try_to_lock);
        if (!busy.owns_lock())
            return false;
        {
            std::lock_guard lock(m_mutex);
            m_work = &work;
            m_wanted = std::min(threads - 1, workers());
            m_pending = m_wanted;
            ++m_generation;
        }
        m_wake.notify_all();
        work(0);
        for (int t = m_wanted + 1; t < threads; ++t)
            work(t);  // more asked for than there are workers
        std::unique_lock lock(m_mutex);
        m_done.wait(lock, [this] { return m_pending == 0; });
        m_work = nullptr;
        return true;
    }

private:
    void serve(int index)
    {
        unsigned long seen = 0;
        std::unique_lock lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [&] { return m_stopping || m_generation != seen; });
            if (m_stopping)
                return;
            seen = m_generation;
            if (index >= m_wanted)
                continue;
            const std::function<void(int)>* work = m_work;
            lock.unlock();
            (*work)(index + 1);
            lock.lock();
            if (--m_pending == 0)
                m_done.notify_one();
        }
    }

    std::vector<std::thread> m_threads;
    std::mutex m_busy;  // one job at a time
    std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    const std::function<void(int)>* m_work = nullptr;
    int m_wanted = 0, m_pending = 0;
    unsigned long m_generation = 0;
    bool m_stopping = false;
};

// Runs work(t) for t in [0, threads), work(0) on the calling thread (so a
// progress report from it reaches the caller's thread), and returns when all
// are done. On the module's pool; when that is busy, all on the caller.
inline WorkerPool& workerPool()
{
    static WorkerPool pool(hardwareThreads() - 1);
    return pool;
}

template <typename Work> void onThreads(int threads, Work&& work)
{
    if (threads > 1) {
        const std::function<void(int)> job = [&work](int t) { work(t); };
        if (workerPool().run(threads, job))
            return;
    }
    for (int t = 0; t < threads; ++t)
        work(t);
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
