// The scheduler behind parallel.h: one pool of workers of our own, as many
// as the process has cores less the caller. One loop at a time uses it; a
// loop started while it is busy (nested in a piece, or from another thread)
// runs its pieces on its own caller.

#include "backend.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace kinema::runtime::intern {

namespace {

int processCores()
{
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        return std::max(1, CPU_COUNT(&set));
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

inline void relax()
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// A worker keeps looking for the next loop this long before it sleeps:
// loops come in bursts (a swarm asks hundreds of times a second), and a
// sleeping worker takes tens of microseconds to wake on a virtual machine.
constexpr auto kSpin = std::chrono::microseconds(50);

struct Job {
    Job(long count, PieceIndexFunction function, void* data) : pieces(count), piece(function), context(data) {}

    long pieces;
    PieceIndexFunction piece;
    void* context;
    std::atomic<long> next{0};
    std::atomic<int> seats{0};  // workers that may still join
    std::atomic<bool> failed{false};
    std::mutex errorMutex;
    std::exception_ptr error;

    void work()
    {
        for (long p; (p = next.fetch_add(1, std::memory_order_relaxed)) < pieces;) {
            if (failed.load(std::memory_order_relaxed))
                continue;
            try {
                piece(context, p);
            } catch (...) {
                const std::lock_guard lock(errorMutex);
                if (!error)
                    error = std::current_exception();
                failed.store(true, std::memory_order_relaxed);
            }
        }
    }
};

class Pool {
public:
    Pool()
    {
        const int workers = processCores() - 1;
        for (int w = 0; w < workers; ++w)
            m_workers.emplace_back([this] { serve(); });
    }
    ~Pool()
    {
        m_stopping.store(true);
        m_generation.fetch_add(1, std::memory_order_release);
        m_generation.notify_all();
        for (std::thread& worker : m_workers)
            worker.join();
    }

    int threads() const { return static_cast<int>(m_workers.size()) + 1; }

    void run(long pieces, int limit, PieceIndexFunction piece, void* context)
    {
        Job job(pieces, piece, context);
        std::unique_lock busy(m_busy, std::try_to_lock);
        if (!busy.owns_lock() || m_workers.empty()) {
            job.work();
            rethrow(job);
            return;
        }
        const int helpers = std::min<long>({limit > 0 ? limit - 1 : threads(), threads() - 1, pieces - 1});
        job.seats.store(helpers, std::memory_order_relaxed);
        {
            const std::lock_guard lock(m_mutex);
            m_job = &job;
        }
        m_generation.fetch_add(1, std::memory_order_release);
        m_generation.notify_all();
        job.work();
        {
            // No worker joins after this; the ones inside finish their pieces.
            const std::lock_guard lock(m_mutex);
            m_job = nullptr;
        }
        waitForWorkersToLeave();
        rethrow(job);
    }

private:
    static void rethrow(Job& job)
    {
        if (job.error)
            std::rethrow_exception(job.error);
    }

    void waitForWorkersToLeave()
    {
        for (int spins = 0; m_inside.load(std::memory_order_acquire) != 0; ++spins) {
            if (spins < 4096) {
                relax();
                continue;
            }
            const int inside = m_inside.load(std::memory_order_acquire);
            if (inside != 0)
                m_inside.wait(inside, std::memory_order_acquire);
        }
    }

    void serve()
    {
        unsigned seen = m_generation.load(std::memory_order_acquire);
        for (;;) {
            const auto until = std::chrono::steady_clock::now() + kSpin;
            for (int spins = 0; m_generation.load(std::memory_order_acquire) == seen; ++spins) {
                if ((spins & 63) == 63 && std::chrono::steady_clock::now() > until) {
                    m_generation.wait(seen, std::memory_order_acquire);
                    continue;
                }
                relax();
            }
            seen = m_generation.load(std::memory_order_acquire);
            if (m_stopping.load())
                return;
            Job* job = nullptr;
            {
                const std::lock_guard lock(m_mutex);
                if (m_job && m_job->seats.load(std::memory_order_relaxed) > 0) {
                    job = m_job;
                    job->seats.fetch_sub(1, std::memory_order_relaxed);
                    m_inside.fetch_add(1, std::memory_order_relaxed);
                }
            }
            if (!job)
                continue;
            job->work();
            // The job lives on its caller's stack: past this line it may be gone.
            if (m_inside.fetch_sub(1, std::memory_order_acq_rel) == 1)
                m_inside.notify_all();
        }
    }

    std::vector<std::thread> m_workers;
    std::mutex m_busy;   // one loop at a time
    std::mutex m_mutex;  // guards m_job against a worker joining as it retires
    Job* m_job = nullptr;
    std::atomic<unsigned> m_generation{0};
    std::atomic<int> m_inside{0};
    std::atomic<bool> m_stopping{false};
};

Pool& pool()
{
    static Pool instance;
    return instance;
}

// Which thread is running a piece for the pool, so that concurrency() there
// reports the pool as taken.
thread_local bool t_inPiece = false;

}  // namespace

int schedulerConcurrency()
{
    return t_inPiece ? 1 : pool().threads();
}

void runPieces(long pieces, int threads, PieceIndexFunction piece, void* context)
{
    struct Marked {
        PieceIndexFunction piece;
        void* context;
    } marked{piece, context};
    pool().run(
        pieces, threads,
        [](void* c, long p) {
            const Marked& m = *static_cast<const Marked*>(c);
            const bool outer = t_inPiece;
            t_inPiece = true;
            try {
                m.piece(m.context, p);
            } catch (...) {
                t_inPiece = outer;
                throw;
            }
            t_inPiece = outer;
        },
        &marked);
}

}  // namespace kinema::runtime::intern
