// The square roots of the generated kernels, copied into `namespace detail` of every header
// whose atoms take a square root (between the embed markers; the rest of this file makes it
// compile on its own, for the helper test). detail::lane_sqrt is the batch kernels' root:
// std::sqrt may set errno, and then neither GCC nor clang vectorizes it unless the includer
// passes -fno-math-errno. With FMA hardware (whatever -fno-math-errno says, so that every
// translation unit of a program sees the same definition) it computes the correctly rounded
// square root (the same bits as std::sqrt, docs/codegen.md) from operations that always
// vectorize: an initial reciprocal square root from the exponent bits, three Newton steps, one
// FMA-based correction, and Tuckerman's rounding test, which picks among y - ulp, y and
// y + ulp. detail::scalar_sqrt is the single kernels' root, without std::sqrt's errno branch.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace tltl_helpers {
inline constexpr double inf = std::numeric_limits<double>::infinity();
// tltl-embed-begin
// The square root of the batch kernels: bit-identical to std::sqrt, and vectorizable
// whatever the math flags (std::sqrt may set errno, which stops vectorization). Without
// FMA hardware it is std::sqrt.
#if !(defined(__FMA__) || defined(__FP_FAST_FMA))
inline double lane_sqrt(double x) noexcept { return std::sqrt(x); }
#else
inline double bits_to_double(std::uint64_t b) noexcept {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}
inline std::uint64_t double_to_bits(double d) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}
inline double lane_sqrt(double x) noexcept {
  const bool tiny = x < 0x1p-900;  // scaled by 2^600 so no step underflows
  const double xs = tiny ? x * 0x1p600 : x;
  double r = bits_to_double(0x5FE6EB50C7B537A9u - (double_to_bits(xs) >> 1));
  const double h = 0.5 * xs;
  r = r * (1.5 - h * r * r);  // 1/sqrt(xs) to about 2e-3, 5e-6, 4e-11 relative
  r = r * (1.5 - h * r * r);
  r = r * (1.5 - h * r * r);
  double y = xs * r;
  y = std::fma(std::fma(-y, y, xs), 0.5 * r, y);  // within one ulp of sqrt(xs)
  const double e = std::fma(-y, y, xs);           // xs - y*y, exact
  const double binade = bits_to_double(double_to_bits(y) & 0x7FF0000000000000u);
  const double up = binade * 0x1p-52;                           // the spacing above y
  const double down = y == binade ? 0.5 * up : up;              // and below it
  y = e > y * up ? y + up : (e <= -(y * down) ? y - down : y);  // round to nearest
  y = tiny ? y * 0x1p-300 : y;
  y = x == 0 || x == inf ? x : y;                               // sqrt(+-0) = +-0, sqrt(inf) = inf
  return x < 0 ? std::numeric_limits<double>::quiet_NaN() : y;  // NaN stays NaN
}
#endif
// The square roots of 8 lanes, in place: the vector sqrt instruction where the
// compiler has it as a builtin (the same correctly rounded result), else lane_sqrt.
inline void sqrt_lanes_portable(double* v) noexcept {
  for (std::size_t k = 0; k < 8; ++k) v[k] = lane_sqrt(v[k]);
}
#if defined(__has_builtin) && (defined(__x86_64__) || defined(__i386__))
#if defined(__AVX512F__) && __has_builtin(__builtin_ia32_sqrtpd512)
inline void sqrt_lanes(double* v) noexcept {
  typedef double v8 __attribute__((vector_size(64)));
  v8 x;
  std::memcpy(&x, v, sizeof x);
#if defined(__clang__)
  x = __builtin_ia32_sqrtpd512(x, 4);  // 4: in the current rounding mode
#else
  x = __builtin_ia32_sqrtpd512(x);
#endif
  std::memcpy(v, &x, sizeof x);
}
#elif defined(__AVX__) && __has_builtin(__builtin_ia32_sqrtpd256)
inline void sqrt_lanes(double* v) noexcept {
  typedef double v4 __attribute__((vector_size(32)));
  for (std::size_t k = 0; k < 8; k += 4) {
    v4 x;
    std::memcpy(&x, v + k, sizeof x);
    x = __builtin_ia32_sqrtpd256(x);
    std::memcpy(v + k, &x, sizeof x);
  }
}
#elif defined(__SSE2__) && __has_builtin(__builtin_ia32_sqrtpd)
inline void sqrt_lanes(double* v) noexcept {
  typedef double v2 __attribute__((vector_size(16)));
  for (std::size_t k = 0; k < 8; k += 2) {
    v2 x;
    std::memcpy(&x, v + k, sizeof x);
    x = __builtin_ia32_sqrtpd(x);
    std::memcpy(v + k, &x, sizeof x);
  }
}
#else
inline void sqrt_lanes(double* v) noexcept { sqrt_lanes_portable(v); }
#endif
#else
inline void sqrt_lanes(double* v) noexcept { sqrt_lanes_portable(v); }
#endif
// The square root of the single kernels: the scalar sqrt instruction through the
// compiler's builtin where it has one (the same correctly rounded result as std::sqrt,
// without std::sqrt's errno branch), else std::sqrt.
#if defined(__has_builtin) && (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
#if __has_builtin(__builtin_ia32_sqrtsd)
inline double scalar_sqrt(double x) noexcept {
  typedef double v2 __attribute__((vector_size(16)));
  const v2 v = {x, 0.0};
  return __builtin_ia32_sqrtsd(v)[0];
}
#else
inline double scalar_sqrt(double x) noexcept { return std::sqrt(x); }
#endif
#else
inline double scalar_sqrt(double x) noexcept { return std::sqrt(x); }
#endif
// tltl-embed-end
}  // namespace tltl_helpers
