// The read floor of the batch sweep: see read_floor.h.
#include "read_floor.h"

#include <limits>

namespace tltl::bench {
namespace {

constexpr std::size_t kDim = 8;  // q[3], dq[3], ee[2]
constexpr std::size_t kLanes = 8;

// Out of line, like the generated detail::NAME_lanes, so that the lane arrays stay in
// registers.
__attribute__((noinline)) void Lanes(const double* states, std::size_t n, std::size_t stride,
                                     double* out) {
  double best[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) best[l] = -std::numeric_limits<double>::infinity();
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double* const s = states + l * stride + i * kDim;
      const double v = s[6] + s[7];
      best[l] = v > best[l] ? v : best[l];
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) out[l] = best[l];
}

}  // namespace

void ReadFloorBatch(const double* states, std::size_t n, std::size_t count, double* out) noexcept {
  const std::size_t stride = n * kDim;
  std::size_t j = 0;
  for (; n > 0 && j + kLanes <= count; j += kLanes) Lanes(states + j * stride, n, stride, out + j);
  for (; j < count; ++j) {
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = n; i-- > 0;) {
      const double v = states[j * stride + i * kDim + 6] + states[j * stride + i * kDim + 7];
      best = v > best ? v : best;
    }
    out[j] = best;
  }
}

}  // namespace tltl::bench
