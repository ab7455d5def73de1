// The read floor of the batch sweep: see read_floor.h.
#include "read_floor.h"

#include <limits>

namespace tltl::bench {
namespace {

constexpr std::size_t kDim = 8;  // q[3], dq[3], ee[2]

// kLanes trajectories `stride` doubles apart. Out of line, like the generated
// detail::NAME_lanes, so that the lane arrays stay in registers.
template <std::size_t kLanes>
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
  for (; n > 0 && j + 8 <= count; j += 8) Lanes<8>(states + j * stride, n, stride, out + j);
  for (; j < count; ++j) Lanes<1>(states + j * stride, n, 0, out + j);
}

}  // namespace tltl::bench
