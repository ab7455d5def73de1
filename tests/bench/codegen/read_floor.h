// The memory floor of the batch kernels' sweep (docs/benchmarks.md): a loop that reads what
// an 8-lane batch sweep of the arm specs reads, in the same order, and does next to nothing
// else. No batch kernel on this layout reads its rows faster, so at large N its time bounds
// what batching can buy.
#pragma once

#include <cstddef>

namespace tltl::bench {

/// `count` trajectories of n rows of 8 doubles, back to back, swept 8 at a time backward in
/// time like the generated `_batch` kernels; reads ee (columns 6 and 7) of every row and
/// writes out[j] = max over the rows of trajectory j of ee_x + ee_y (NaN-free input).
void ReadFloorBatch(const double* states, std::size_t n, std::size_t count, double* out) noexcept;

}  // namespace tltl::bench
