// The generated arm-task kernels built a second time, in a file compiled with -fno-math-errno
// (kernels_no_errno.cc): the "what if the includer turned math errno off" variant of the
// code generator benchmarks. The headers are the same `tltlc emit` output in namespace
// no_errno::task1 / no_errno::task2 (tltl_add_specs NAMESPACE), so no inline function is
// defined twice with different flags.
#pragma once

#include <cstddef>

namespace tltl::bench {

double NoErrnoPhi1(const double* states, std::size_t n) noexcept;
void NoErrnoPhi1Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept;
double NoErrnoPhi2(const double* states, std::size_t n) noexcept;
void NoErrnoPhi2Batch(const double* states, std::size_t n, std::size_t count, double* out) noexcept;

}  // namespace tltl::bench
