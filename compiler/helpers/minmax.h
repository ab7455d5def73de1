// The min and max of the generated kernels, copied into `namespace detail` of every header
// (between the embed markers; the rest of this file makes it compile on its own, for the
// helper test). The NaN-propagating pair implements the semantics' min/max; the plain pair is
// for NaN-covered nodes (docs/codegen.md, "The NaN policy").
#pragma once

namespace tltl_helpers {
// tltl-embed-begin
// min and max that propagate NaN (std::fmin and std::fmax drop it).
inline double min(double a, double b) noexcept { return (b < a || b != b) ? b : a; }
inline double max(double a, double b) noexcept { return (b > a || b != b) ? b : a; }
// Plain min and max (one instruction each), for operands that cannot be NaN unless
// the kernel's NaN flag is set, in which case the kernel returns NaN anyway.
inline double min_fast(double a, double b) noexcept { return b < a ? b : a; }
inline double max_fast(double a, double b) noexcept { return b > a ? b : a; }
// tltl-embed-end
namespace detail = ::tltl_helpers;  // the helpers say detail::min, as in the header
}  // namespace tltl_helpers
