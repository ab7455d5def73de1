// Interval arithmetic. Where an operation's range cannot be bounded (a pole, a domain edge)
// the result is the whole line, which the normalizer then reports.
#include "interval.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tltl {

namespace {

// NaN-free product for interval corners: 0 * inf counts as 0.
double Mul0(double a, double b) {
  if (a == 0 || b == 0) return 0;
  return a * b;
}

Interval Hull4(double a, double b, double c, double d) {
  return {std::min({a, b, c, d}), std::max({a, b, c, d})};
}

// True when [lo, hi] contains a point offset + k * period for some integer k.
bool ContainsPeriodic(Interval a, double offset, double period) {
  double k = std::ceil((a.lo - offset) / period);
  return offset + k * period <= a.hi;
}

}  // namespace

bool Interval::IsFinite() const { return std::isfinite(lo) && std::isfinite(hi); }

Interval operator+(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval operator-(Interval a, Interval b) { return {a.lo - b.hi, a.hi - b.lo}; }
Interval operator-(Interval a) { return {-a.hi, -a.lo}; }

Interval operator*(Interval a, Interval b) {
  return Hull4(Mul0(a.lo, b.lo), Mul0(a.lo, b.hi), Mul0(a.hi, b.lo), Mul0(a.hi, b.hi));
}

Interval operator/(Interval a, Interval b) {
  if (b.lo <= 0 && b.hi >= 0) return Interval::Whole();
  Interval inv{1 / b.hi, 1 / b.lo};
  return a * inv;
}

Interval Square(Interval a) {
  double l = Mul0(a.lo, a.lo), h = Mul0(a.hi, a.hi);
  if (a.lo <= 0 && a.hi >= 0) return {0, std::max(l, h)};
  return {std::min(l, h), std::max(l, h)};
}

Interval Abs(Interval a) {
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return -a;
  return {0, std::max(-a.lo, a.hi)};
}

Interval Sqrt(Interval a) {
  if (a.hi < 0) return Interval::Whole();  // NaN everywhere: cannot be bounded
  return {std::sqrt(std::max(a.lo, 0.0)), std::sqrt(a.hi)};
}

Interval Exp(Interval a) { return {std::exp(a.lo), std::exp(a.hi)}; }

Interval Log(Interval a) {
  if (a.lo <= 0) return Interval::Whole();
  return {std::log(a.lo), std::log(a.hi)};
}

Interval Sin(Interval a) {
  if (!a.IsFinite() || a.hi - a.lo >= 2 * std::numbers::pi) return {-1, 1};
  double s1 = std::sin(a.lo), s2 = std::sin(a.hi);
  Interval r{std::min(s1, s2), std::max(s1, s2)};
  if (ContainsPeriodic(a, std::numbers::pi / 2, 2 * std::numbers::pi)) r.hi = 1;
  if (ContainsPeriodic(a, -std::numbers::pi / 2, 2 * std::numbers::pi)) r.lo = -1;
  return r;
}

Interval Cos(Interval a) {
  if (!a.IsFinite() || a.hi - a.lo >= 2 * std::numbers::pi) return {-1, 1};
  double c1 = std::cos(a.lo), c2 = std::cos(a.hi);
  Interval r{std::min(c1, c2), std::max(c1, c2)};
  if (ContainsPeriodic(a, 0, 2 * std::numbers::pi)) r.hi = 1;
  if (ContainsPeriodic(a, std::numbers::pi, 2 * std::numbers::pi)) r.lo = -1;
  return r;
}

Interval Tan(Interval a) {
  if (!a.IsFinite() || a.hi - a.lo >= std::numbers::pi ||
      ContainsPeriodic(a, std::numbers::pi / 2, std::numbers::pi)) {
    return Interval::Whole();
  }
  return {std::tan(a.lo), std::tan(a.hi)};
}

Interval Atan2(Interval y, Interval x) {
  if (x.lo > 0) {
    Interval q = y / x;
    return {std::atan(q.lo), std::atan(q.hi)};
  }
  return {-std::numbers::pi, std::numbers::pi};
}

Interval Min(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval Max(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval Pow(Interval base, Interval exponent) {
  if (exponent.lo == exponent.hi) {
    double p = exponent.lo;
    if (p == 0) return Interval::Point(1);
    if (p == std::floor(p) && std::abs(p) <= 1024) {
      // Integer power: even powers are V-shaped, odd ones monotone; negative ones pole at 0.
      bool even = std::fmod(std::abs(p), 2.0) == 0;
      if (p < 0 && base.lo <= 0 && base.hi >= 0) return Interval::Whole();
      double l = std::pow(base.lo, p), h = std::pow(base.hi, p);
      if (even && base.lo < 0 && base.hi > 0) return {p > 0 ? 0 : std::min(l, h), std::max(l, h)};
      return {std::min(l, h), std::max(l, h)};
    }
  }
  if (base.lo > 0) return Exp(exponent * Log(base));
  return Interval::Whole();
}

}  // namespace tltl
