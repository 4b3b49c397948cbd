// The scheduler behind parallel.h is oneTBB's work-stealing one: workers
// that live as long as the process, shared by loops started from several
// threads at once and by loops nested in other loops' pieces. On the
// benches' loops it measured as fast as a pool of our own, and unlike such a
// pool it does not run a second caller's loop on one thread while the first
// holds the workers.

#include "parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace kinema::runtime {

namespace {

// 0: no limit. Set by ThreadLimit, and by a BackgroundJob from its starter's.
thread_local int t_threadLimit = 0;

// An arena per thread limit, made once: making one per loop would cost more
// than a small loop.
tbb::task_arena& arenaOf(int threads)
{
    static std::mutex mutex;
    static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
    const std::lock_guard lock(mutex);
    std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
    if (!arena)
        arena = std::make_unique<tbb::task_arena>(threads);
    return *arena;
}

// Runs `work` where this thread's limit says: in an arena of that many
// threads when it is below what the current arena has.
template <typename Work> void withinLimit(Work&& work)
{
    if (t_threadLimit > 0 && t_threadLimit < tbb::this_task_arena::max_concurrency())
        arenaOf(t_threadLimit).execute(work);
    else
        work();
}

}  // namespace

int concurrency()
{
    const int threads = std::max(1, tbb::this_task_arena::max_concurrency());
    return t_threadLimit > 0 ? std::min(threads, t_threadLimit) : threads;
}

long pieceCount(long count, long grain)
{
    if (count <= 0)
        return 0;
    grain = std::max(grain, 1L);
    return count / grain + (count % grain != 0);
}

long grainFor(long count, double costPerItem)
{
    if (count <= 1)
        return 1;
    const double perItem = std::isfinite(costPerItem) && costPerItem > 0.0 ? costPerItem : 1.0;
    const double byCost = std::ceil(kMinimumPieceCost / perItem);
    const long byCount = count / kMaximumPieces + (count % kMaximumPieces != 0);
    return std::clamp(std::max(static_cast<long>(std::min(byCost, double(LONG_MAX / 2))), byCount), 1L, count);
}

void intern::parallelFor(long count, long grain, PieceFunction run, void* context)
{
    grain = std::max(grain, 1L);
    const long pieces = pieceCount(count, grain);
    if (pieces == 0)
        return;
    if (pieces == 1 || concurrency() == 1) {
        for (long begin = 0; begin < count; begin += grain)
            run(context, begin, std::min(count, begin + grain));
        return;
    }
    withinLimit([&] {
        tbb::parallel_for(tbb::blocked_range<long>(0, pieces), [&](const tbb::blocked_range<long>& range) {
            for (long p = range.begin(); p != range.end(); ++p)
                run(context, p * grain, std::min(count, (p + 1) * grain));
        });
    });
}

ThreadLimit::ThreadLimit(int threads) : m_previous(t_threadLimit)
{
    threads = std::max(threads, 1);
    t_threadLimit = m_previous > 0 ? std::min(m_previous, threads) : threads;
}

ThreadLimit::~ThreadLimit()
{
    t_threadLimit = m_previous;
}

struct BackgroundJob::State {
    std::function<void()> work;
    int threadLimit = 0;
    std::thread thread;
    std::atomic<bool> finished{false};
    std::exception_ptr error;

    void run()
    {
        t_threadLimit = threadLimit;
        try {
            work();
        } catch (...) {
            error = std::current_exception();
        }
        finished.store(true, std::memory_order_release);
    }
};

BackgroundJob::BackgroundJob(std::function<void()> work) : m_state(std::make_unique<State>())
{
    m_state->work = std::move(work);
    m_state->threadLimit = t_threadLimit;
    try {
        m_state->thread = std::thread([state = m_state.get()] { state->run(); });
    } catch (const std::system_error&) {
        // No thread to be had: the work still runs, on the caller.
        m_state->run();
    }
}

BackgroundJob::~BackgroundJob()
{
    if (m_state->thread.joinable())
        m_state->thread.join();
}

bool BackgroundJob::finished() const
{
    return m_state->finished.load(std::memory_order_acquire);
}

void BackgroundJob::wait()
{
    if (m_state->thread.joinable())
        m_state->thread.join();
    if (std::exception_ptr error = std::exchange(m_state->error, nullptr))
        std::rethrow_exception(error);
}

}  // namespace kinema::runtime
