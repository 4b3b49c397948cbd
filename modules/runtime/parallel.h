#pragma once

#include <runtime/runtimeexport.h>

// The process's one parallel runtime. Every parallel loop of the modules
// runs its pieces here, on one set of worker threads that lives as long as
// the process, and no other code starts threads: fresh threads per loop cost
// more than the work on the machines we measure on (a new thread's stack and
// heap arena fault their pages in again), and loops that each size
// themselves to the machine oversubscribe it as soon as two run at once.
//
// Determinism: a loop's pieces depend on its problem size only, never on how
// many threads run them. A body that reduces inside its piece, in a fixed
// order, therefore gives the same bits on one core or eight; only the
// assignment of pieces to threads varies. ThreadLimit lets a test run a loop
// both ways and compare.
//
// The header holds no backend type: the pieces cross into the runtime as a
// function pointer and a context, so code built against it (plugins, tools
// outside this tree) needs nothing but this header.

#include <functional>
#include <memory>
#include <type_traits>

namespace kinema::runtime {

// Threads a loop started on this thread may run on now: the cores the
// process may use, or fewer under a ThreadLimit. For sizing per-thread
// buffers or for printing; never for deciding how work is split.
KINEMA_RUNTIME_EXPORT int concurrency();

// The pieces of an index range [0, count) with `grain` items each, the last
// one shorter: piece p is [p * grain, min((p + 1) * grain, count)).
KINEMA_RUNTIME_EXPORT long pieceCount(long count, long grain);

// A grain for `count` items of about `costPerItem` operations each (flops,
// roughly): pieces of at least kMinimumPieceCost, so that handing one to a
// thread pays, and at most kMaximumPieces of them, so that scheduling stays
// negligible while every core still gets several. A function of the problem
// alone.
inline constexpr double kMinimumPieceCost = 1e5;
inline constexpr long kMaximumPieces = 64;
KINEMA_RUNTIME_EXPORT long grainFor(long count, double costPerItem);

namespace intern {
using PieceFunction = void (*)(void* context, long begin, long end);
KINEMA_RUNTIME_EXPORT void parallelFor(long count, long grain, PieceFunction run, void* context);
}  // namespace intern

// Runs body(begin, end) once for each piece of [0, count) (see pieceCount),
// on the calling thread and the runtime's workers, and returns when all have
// run. A loop started inside a piece runs its pieces too (on the workers
// that are free, or on this one). An exception thrown by a piece is rethrown
// here; pieces that had not started by then may be skipped.
template <typename Body> void parallelFor(long count, long grain, Body&& body)
{
    using Callable = std::remove_reference_t<Body>;
    intern::parallelFor(
        count, grain, [](void* context, long begin, long end) { (*static_cast<Callable*>(context))(begin, end); },
        const_cast<void*>(static_cast<const void*>(std::addressof(body))));
}

// Runs task(i) for every i in [0, count), each once, as independent tasks.
template <typename Task> void runTasks(long count, Task&& task)
{
    parallelFor(count, 1, [&task](long begin, long end) {
        for (long i = begin; i < end; ++i)
            task(i);
    });
}

// While it lives, loops started on this thread (and the loops nested in
// their pieces, and background jobs it starts) use at most `threads`
// threads; 1 runs them on this thread alone. Nested limits only lower it.
// Results do not change, which is what tests use it to check.
class KINEMA_RUNTIME_EXPORT ThreadLimit {
public:
    explicit ThreadLimit(int threads);
    ~ThreadLimit();
    ThreadLimit(const ThreadLimit&) = delete;
    ThreadLimit& operator=(const ThreadLimit&) = delete;

private:
    int m_previous;
};

// Work that runs beside the caller, such as a long read behind a progress
// dialog while the GUI thread keeps painting. It gets a thread of its own,
// so it may block (on a file, a pipe, a lock) without holding up any loop's
// pieces; the loops it starts run on the shared workers.
class KINEMA_RUNTIME_EXPORT BackgroundJob {
public:
    // Starts `work` at once.
    explicit BackgroundJob(std::function<void()> work);
    // Waits for the work: it may use what the caller's stack holds. An
    // exception it threw that nobody asked wait() for is dropped.
    ~BackgroundJob();
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    // True once the work has returned or thrown.
    bool finished() const;
    // Blocks until the work is over and rethrows what it threw, once.
    void wait();

private:
    struct State;
    std::unique_ptr<State> m_state;
};

}  // namespace kinema::runtime
