#pragma once
/// \file worker_pool.h
/// \brief Parallel execution of independent tasks (sweep trials, the runs of `reproduce`).

#include <cstddef>
#include <functional>

namespace episervo {
namespace app {

/// \p requested threads, or one per core when it is 0 (at least 1).
unsigned workerCount(unsigned requested);

/// Runs task(i) for i = 0 .. count - 1, taken in increasing order by min(jobs, count) threads
/// (the calling thread is one of them). After the first exception no new task starts; it is
/// rethrown once every thread has finished its task. Tasks synchronise their own shared state.
void runParallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task);

}  // namespace app
}  // namespace episervo
