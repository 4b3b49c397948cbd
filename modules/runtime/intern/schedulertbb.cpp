// The scheduler behind parallel.h: oneTBB's work-stealing task scheduler,
// what animation and VFX tools build on. Nested loops and loops from several
// threads at once share its workers instead of falling back to one thread.

#include "backend.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>

namespace kinema::runtime::intern {

namespace {

// An arena per thread limit, made once: creating one per loop would cost
// more than a small loop.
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

}  // namespace

int schedulerConcurrency()
{
    return tbb::this_task_arena::max_concurrency();
}

void runPieces(long pieces, int threads, PieceIndexFunction piece, void* context)
{
    const auto loop = [&] {
        tbb::parallel_for(tbb::blocked_range<long>(0, pieces), [&](const tbb::blocked_range<long>& range) {
            for (long p = range.begin(); p != range.end(); ++p)
                piece(context, p);
        });
    };
    if (threads > 0 && threads < tbb::this_task_arena::max_concurrency())
        arenaOf(threads).execute(loop);
    else
        loop();
}

}  // namespace kinema::runtime::intern
