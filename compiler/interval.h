// Interval arithmetic over the scalar operations of the language, used to enclose an atom's
// margin over the declared state bounds (normalization). Results are enclosures computed in
// round-to-nearest arithmetic, not rigorously outward-rounded.
#pragma once

#include <limits>

namespace tltl {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  static Interval Point(double v) { return {v, v}; }
  static Interval Whole() { return {}; }
  bool IsFinite() const;
  double Width() const { return hi - lo; }
};

Interval operator+(Interval a, Interval b);
Interval operator-(Interval a, Interval b);
Interval operator-(Interval a);
Interval operator*(Interval a, Interval b);
Interval operator/(Interval a, Interval b);
Interval Square(Interval a);
Interval Abs(Interval a);
Interval Sqrt(Interval a);
Interval Exp(Interval a);
Interval Log(Interval a);
Interval Sin(Interval a);
Interval Cos(Interval a);
Interval Tan(Interval a);
Interval Atan2(Interval y, Interval x);
Interval Min(Interval a, Interval b);
Interval Max(Interval a, Interval b);
Interval Pow(Interval base, Interval exponent);

}  // namespace tltl
