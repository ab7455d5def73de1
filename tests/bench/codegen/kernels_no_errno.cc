// Out-of-line entry points to the generated arm-task kernels compiled with -fno-math-errno
// (see kernels_no_errno.h and CMakeLists.txt).
#include "kernels_no_errno.h"

#include "task1.hpp"  // namespace no_errno::task1
#include "task2.hpp"  // namespace no_errno::task2

namespace tltl::bench {

double NoErrnoPhi1(const double* states, std::size_t n) noexcept {
  return ::no_errno::task1::phi1(states, n);
}

void NoErrnoPhi1Batch(const double* states, std::size_t n, std::size_t count,
                      double* out) noexcept {
  ::no_errno::task1::phi1_batch(states, n, count, out);
}

double NoErrnoPhi2(const double* states, std::size_t n) noexcept {
  return ::no_errno::task2::phi2(states, n);
}

void NoErrnoPhi2Batch(const double* states, std::size_t n, std::size_t count,
                      double* out) noexcept {
  ::no_errno::task2::phi2_batch(states, n, count, out);
}

}  // namespace tltl::bench
