// The values and contexts of the generic evaluation behind the gradient, smooth and
// smooth-gradient kernels (docs/gradients.md), copied into `namespace detail` of every
// header (between the embed markers; the rest of this file makes it compile on its own, for
// the helper test). A context supplies the min, max and negation the recurrences use:
// hard_ctx exact, keeping the code of the selected atom value; soft_ctx the log-sum-exp
// soft-min/max; tape_ctx the same, recorded for one reverse sweep.
#pragma once

#include <cmath>
#include <cstddef>

#include "minmax.h"

namespace tltl_helpers {
// tltl-embed-begin
/// A value of the generic evaluation and its derivative code c: 0 for a constant,
/// +-(1 + step * atoms + j) for (minus) the value of atom j at a step, and for tape_ctx
/// the tape slot of the operation that made it.
struct gv {
  double v;
  double c;
};
/// An array of gv as two arrays of doubles (values, codes).
struct gbuf {
  double* v;
  double* c;
  gv get(std::size_t k) const noexcept { return {v[k], c[k]}; }
  void set(std::size_t k, gv x) const noexcept {
    v[k] = x.v;
    c[k] = x.c;
  }
};
/// Exact min/max (as detail::min/max, NaN-propagating) that keep the selected operand's
/// code: ties go to the first operand.
struct hard_ctx {
  static gv cst(double x) noexcept { return {x, 0.0}; }
  static gv leaf(double x, double code) noexcept { return {x, code}; }
  static gv neg(gv x) noexcept { return {-x.v, -x.c}; }
  static gv min(gv x, gv y) noexcept {
    const bool t = y.v < x.v || y.v != y.v;
    return {t ? y.v : x.v, t ? y.c : x.c};
  }
  static gv max(gv x, gv y) noexcept {
    const bool t = y.v > x.v || y.v != y.v;
    return {t ? y.v : x.v, t ? y.c : x.c};
  }
  // For NaN-covered nodes (the kernel's NaN flag decides): plain comparisons. Two selects of
  // doubles, as above (a select of the whole struct becomes a branch under GCC).
  static gv min_fast(gv x, gv y) noexcept {
    const bool t = y.v < x.v;
    return {t ? y.v : x.v, t ? y.c : x.c};
  }
  static gv max_fast(gv x, gv y) noexcept {
    const bool t = y.v > x.v;
    return {t ? y.v : x.v, t ? y.c : x.c};
  }
};
/// Soft-max of temperature beta: log(exp(beta a) + exp(beta b)) / beta, computed as
/// max(a, b) + log1p(exp(-beta |a - b|)) / beta (exact for an infinite operand).
inline double soft_max(double a, double b, double beta) noexcept {
  const double d = a == b ? 0.0 : a - b;
  return detail::max(a, b) + std::log1p(std::exp(-beta * std::fabs(d))) / beta;
}
/// Soft-min: -soft_max(-a, -b).
inline double soft_min(double a, double b, double beta) noexcept {
  const double d = a == b ? 0.0 : a - b;
  return detail::min(a, b) - std::log1p(std::exp(-beta * std::fabs(d))) / beta;
}
/// Soft min/max, values only.
struct soft_ctx {
  double beta;
  static gv cst(double x) noexcept { return {x, 0.0}; }
  static gv leaf(double x, double) noexcept { return {x, 0.0}; }
  static gv neg(gv x) noexcept { return {-x.v, 0.0}; }
  gv min(gv x, gv y) const noexcept { return {soft_min(x.v, y.v, beta), 0.0}; }
  gv max(gv x, gv y) const noexcept { return {soft_max(x.v, y.v, beta), 0.0}; }
  gv min_fast(gv x, gv y) const noexcept { return min(x, y); }  // NaN propagates anyway
  gv max_fast(gv x, gv y) const noexcept { return max(x, y); }
};
/// Soft min/max that record each operation on the tape: the operands' codes (absolute)
/// and their partial derivatives (signed), 4 doubles per operation.
struct tape_ctx {
  double beta;
  double* tape;
  double base;       // code of the first operation
  std::size_t next;  // operations recorded
  static gv cst(double x) noexcept { return {x, 0.0}; }
  static gv leaf(double x, double code) noexcept { return {x, code}; }
  static gv neg(gv x) noexcept { return {-x.v, -x.c}; }
  gv record(double v, gv x, double wx, gv y, double wy) noexcept {
    double* const e = tape + 4 * next;
    e[0] = std::fabs(x.c);
    e[1] = x.c < 0.0 ? -wx : wx;
    e[2] = std::fabs(y.c);
    e[3] = y.c < 0.0 ? -wy : wy;
    return {v, base + static_cast<double>(next++)};
  }
  // The weights of soft_max: 1 / (1 + e) for the larger operand, e / (1 + e) for the
  // other, e = exp(-beta |a - b|); soft_min the same with the smaller operand.
  gv max(gv x, gv y) noexcept {
    const double d = x.v == y.v ? 0.0 : x.v - y.v;
    const double e = std::exp(-beta * std::fabs(d));
    const double big = 1.0 / (1.0 + e), small = e * big;
    const double v = detail::max(x.v, y.v) + std::log1p(e) / beta;
    return record(v, x, d >= 0.0 ? big : small, y, d >= 0.0 ? small : big);
  }
  gv min(gv x, gv y) noexcept {
    const double d = x.v == y.v ? 0.0 : x.v - y.v;
    const double e = std::exp(-beta * std::fabs(d));
    const double big = 1.0 / (1.0 + e), small = e * big;
    const double v = detail::min(x.v, y.v) - std::log1p(e) / beta;
    return record(v, x, d <= 0.0 ? big : small, y, d <= 0.0 ? small : big);
  }
  gv min_fast(gv x, gv y) noexcept { return min(x, y); }  // NaN propagates anyway
  gv max_fast(gv x, gv y) noexcept { return max(x, y); }
};
// tltl-embed-end
}  // namespace tltl_helpers
