#pragma once

// Private to the runtime: what a scheduler behind parallel.h provides.

namespace kinema::runtime::intern {

// Threads the scheduler runs loops started on this thread on (the cores the
// process may use; inside a limited loop, that loop's limit).
int schedulerConcurrency();

using PieceIndexFunction = void (*)(void* context, long piece);

// Runs piece(context, p) for every p in [0, pieces), each once, on at most
// `threads` threads (0: no limit), the calling thread among them. Rethrows
// the first exception a piece threw, after the pieces that had started.
void runPieces(long pieces, int threads, PieceIndexFunction piece, void* context);

// The ThreadLimit in force on this thread, 0 when there is none.
int threadLimit();

}  // namespace kinema::runtime::intern
