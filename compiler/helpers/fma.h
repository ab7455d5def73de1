// x * y + c for the generated kernels, copied into `namespace detail` of a header whose
// atoms add a product (between the embed markers; the rest of this file makes it compile on
// its own, for the helper test). Spelled out so that the compiler's contraction
// (-ffp-contract) cannot round one kernel kind differently from another (docs/codegen.md,
// "Products and sums").
#pragma once

#include <cmath>

namespace tltl_helpers {
// tltl-embed-begin
// x * y + c: rounded once (std::fma, one instruction) where the target has FMA
// instructions; elsewhere rounded twice, in two statements that nothing can contract.
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__ARM_FEATURE_FMA)
inline double mul_add(double x, double y, double c) noexcept { return std::fma(x, y, c); }
#else
inline double mul_add(double x, double y, double c) noexcept {
  const double p = x * y;
  return p + c;
}
#endif
// tltl-embed-end
namespace detail = ::tltl_helpers;
}  // namespace tltl_helpers
