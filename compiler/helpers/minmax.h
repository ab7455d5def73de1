// The min and max of the generated kernels, copied into `namespace detail` of every header
// (between the embed markers; the rest of this file makes it compile on its own, for the
// helper test). The NaN-propagating pair implements the semantics' min/max; the plain pair is
// for NaN-covered nodes (docs/codegen.md, "The NaN policy").
#pragma once

namespace tltl_helpers {
// tltl-embed-begin
// min and max that propagate NaN (std::fmin and std::fmax drop it): b when b is NaN or
// below (above) a, else a. Spelled as two selects, not `(b < a || b != b) ? b : a`, whose `||`
// g++ 12 compiled into branches on the data (the windows of G[0,100] 2.4x slower).
inline double min(double a, double b) noexcept { return b != b ? b : (b < a ? b : a); }
inline double max(double a, double b) noexcept { return b != b ? b : (b > a ? b : a); }
// Plain min and max (one instruction each), for operands that cannot be NaN unless
// the kernel's NaN flag is set, in which case the kernel returns NaN anyway.
inline double min_fast(double a, double b) noexcept { return b < a ? b : a; }
inline double max_fast(double a, double b) noexcept { return b > a ? b : a; }
// The NaN flag after a step whose atoms' test is `nan`: 1 once a test was true, else 0.
// clang 14 spells the select `nan ? 1.0 : flag` as one masked move per test, in a chain
// through the flag at every step; the max of the flag and 0 or 1 is one instruction. g++ 12
// branches on the select (predicted: NaN is rare), and the max made it 5 to 13 % slower.
inline double nan_flag(double flag, bool nan) noexcept {
#if defined(__clang__)
  return max_fast(flag, nan ? 1.0 : 0.0);
#else
  return nan ? 1.0 : flag;
#endif
}
// tltl-embed-end
namespace detail = ::tltl_helpers;  // the helpers say detail::min, as in the header
}  // namespace tltl_helpers
