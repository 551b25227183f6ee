// Runs independent jobs on a few worker threads. Each worker has an index
// (0..threads-1) so that it can use an object of its own (a Simbody System is
// not shareable across threads, docs/simbody-notes.md); jobs are handed out one at
// a time, since simulations differ in cost.
#pragma once
#include <cstddef>
#include <functional>

namespace stride::stability {

// Calls job(worker, index) once for every index in [0, count). Returns when all
// have run; if any threw, rethrows the exception of the lowest index, so the
// error reported does not depend on timing. threads <= 0: one per hardware
// thread; never more threads than jobs.
void parallelFor(std::size_t count, int threads,
                 const std::function<void(int worker, std::size_t index)>& job);

// The number of threads parallelFor uses for `threads` (<= 0: hardware threads).
int resolvedThreads(int threads);

}  // namespace stride::stability
