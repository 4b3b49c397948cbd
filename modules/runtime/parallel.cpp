#include "parallel.h"

#include "intern/backend.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>

namespace kinema::runtime {

namespace {

// 0: no limit. Set by ThreadLimit, and by a BackgroundJob from its starter's.
thread_local int t_threadLimit = 0;

struct Pieces {
    long count, grain;
    intern::PieceFunction run;
    void* context;
};

}  // namespace

int intern::threadLimit()
{
    return t_threadLimit;
}

int concurrency()
{
    const int threads = std::max(1, intern::schedulerConcurrency());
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
    Pieces all{count, grain, run, context};
    runPieces(
        pieces, t_threadLimit,
        [](void* c, long piece) {
            const Pieces& p = *static_cast<const Pieces*>(c);
            const long begin = piece * p.grain;
            p.run(p.context, begin, std::min(p.count, begin + p.grain));
        },
        &all);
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
