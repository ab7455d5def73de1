// ParallelFor: runs independent indexed tasks on std::threads with a deterministic result.
#ifndef TLTL_RUNTIME_PARALLEL_FOR_H_
#define TLTL_RUNTIME_PARALLEL_FOR_H_

#include <cstddef>
#include <functional>

#include "runtime/status.h"

namespace tltl::rt {

/// Returns the thread count to use for `requested` threads: `requested`, or the hardware
/// concurrency (at least 1) when `requested` is 0.
unsigned ResolveThreadCount(unsigned requested);

/// Calls task(i) for every i in [0, count), on up to `num_threads` threads (the calling
/// thread included; 0 means the hardware concurrency). Tasks are handed out dynamically, so
/// each task must only write its own outputs. Returns the error of the lowest failing index
/// (an exception thrown by a task is caught and reported as an error), so the result does
/// not depend on the number of threads or the scheduling.
Status ParallelFor(std::size_t count, unsigned num_threads,
                   const std::function<Status(std::size_t)>& task);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_PARALLEL_FOR_H_
