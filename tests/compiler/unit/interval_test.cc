// Unit tests of the interval arithmetic (interval.h) used by normalization: exact results on
// hand-picked intervals, the whole line where a range cannot be bounded, and a seeded random
// check that every result encloses the operation's value at sampled points of its operands.
#include "interval.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>

namespace tltl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

bool IsWhole(Interval a) { return a.lo == -kInf && a.hi == kInf; }

#define EXPECT_INTERVAL(actual, lo_, hi_)        \
  do {                                           \
    Interval got_ = (actual);                    \
    EXPECT_DOUBLE_EQ(got_.lo, (lo_)) << #actual; \
    EXPECT_DOUBLE_EQ(got_.hi, (hi_)) << #actual; \
  } while (0)

TEST(IntervalTest, Basics) {
  EXPECT_TRUE(IsWhole(Interval::Whole()));
  EXPECT_TRUE(IsWhole(Interval{}));
  EXPECT_FALSE(Interval::Whole().IsFinite());
  EXPECT_TRUE(Interval::Point(3).IsFinite());
  EXPECT_EQ(Interval::Point(3).Width(), 0);
  EXPECT_EQ((Interval{-1, 4}).Width(), 5);
  EXPECT_FALSE((Interval{0, kInf}).IsFinite());
}

TEST(IntervalTest, AdditionSubtractionNegation) {
  EXPECT_INTERVAL((Interval{1, 2} + Interval{3, 4}), 4, 6);
  EXPECT_INTERVAL((Interval{1, 2} - Interval{3, 4}), -3, -1);
  EXPECT_INTERVAL((-Interval{1, 2}), -2, -1);
  EXPECT_INTERVAL((Interval{-1, 1} - Interval{-1, 1}), -2, 2);  // no dependency tracking
}

TEST(IntervalTest, Multiplication) {
  EXPECT_INTERVAL((Interval{-1, 2} * Interval{3, 4}), -4, 8);
  EXPECT_INTERVAL((Interval{-3, -2} * Interval{-5, 4}), -12, 15);
  EXPECT_INTERVAL((Interval{-1, 1} * Interval{-1, 1}), -1, 1);
  EXPECT_INTERVAL((Interval{2, 3} * Interval::Point(0)), 0, 0);
  // 0 * inf counts as 0 at the corners, so no NaN appears.
  EXPECT_INTERVAL((Interval::Point(0) * Interval::Whole()), 0, 0);
  Interval half = Interval{0, kInf} * Interval{1, 2};
  EXPECT_EQ(half.lo, 0);
  EXPECT_EQ(half.hi, kInf);
}

TEST(IntervalTest, Division) {
  EXPECT_INTERVAL((Interval{1, 2} / Interval{2, 4}), 0.25, 1);
  EXPECT_INTERVAL((Interval{-6, 3} / Interval{-3, -1}), -3, 6);
  EXPECT_TRUE(IsWhole(Interval{1, 2} / Interval{-1, 1}));
  EXPECT_TRUE(IsWhole(Interval{1, 2} / Interval{0, 1}));
  EXPECT_TRUE(IsWhole(Interval{1, 2} / Interval::Point(0)));
}

TEST(IntervalTest, SquareAndAbsAreTighterThanProducts) {
  EXPECT_INTERVAL(Square(Interval{-2, 1}), 0, 4);
  EXPECT_INTERVAL(Square(Interval{-3, -1}), 1, 9);
  EXPECT_INTERVAL(Square(Interval{2, 3}), 4, 9);
  EXPECT_INTERVAL(Abs(Interval{-3, 1}), 0, 3);
  EXPECT_INTERVAL(Abs(Interval{-3, -1}), 1, 3);
  EXPECT_INTERVAL(Abs(Interval{1, 3}), 1, 3);
}

TEST(IntervalTest, SqrtExpLog) {
  EXPECT_INTERVAL(Sqrt(Interval{4, 9}), 2, 3);
  EXPECT_INTERVAL(Sqrt(Interval{-4, 9}), 0, 3);
  EXPECT_TRUE(IsWhole(Sqrt(Interval{-4, -1})));
  EXPECT_INTERVAL(Exp(Interval{0, 1}), 1, std::exp(1.0));
  EXPECT_INTERVAL(Exp(Interval{-kInf, 0}), 0, 1);
  EXPECT_INTERVAL(Log(Interval{1, std::exp(1.0)}), 0, 1);
  EXPECT_TRUE(IsWhole(Log(Interval{0, 1})));
  EXPECT_TRUE(IsWhole(Log(Interval{-1, 1})));
}

TEST(IntervalTest, Trigonometry) {
  EXPECT_INTERVAL(Sin(Interval{0.1, 3}), std::sin(0.1), 1);  // contains pi/2
  EXPECT_INTERVAL(Sin(Interval{-0.5, 0.5}), std::sin(-0.5), std::sin(0.5));
  EXPECT_INTERVAL(Sin(Interval{4, 5}), -1, std::sin(4.0));  // contains 3pi/2
  EXPECT_INTERVAL(Sin(Interval{0, 7}), -1, 1);              // wider than a period
  EXPECT_INTERVAL(Sin(Interval::Whole()), -1, 1);
  EXPECT_INTERVAL(Cos(Interval{0.5, 3}), std::cos(3.0), std::cos(0.5));
  EXPECT_INTERVAL(Cos(Interval{-1, 1}), std::cos(1.0), 1);  // contains 0
  EXPECT_INTERVAL(Cos(Interval{3, 4}), -1, std::cos(4.0));  // contains pi
  EXPECT_INTERVAL(Cos(Interval{6, 7}), std::cos(7.0), 1);   // contains 2pi
  EXPECT_INTERVAL(Cos(Interval{-kInf, 0}), -1, 1);
  EXPECT_INTERVAL(Tan(Interval{-1, 1}), std::tan(-1.0), std::tan(1.0));
  EXPECT_INTERVAL(Tan(Interval{2, 4}), std::tan(2.0), std::tan(4.0));  // between poles
  EXPECT_TRUE(IsWhole(Tan(Interval{1, 2})));                           // pole at pi/2
  EXPECT_TRUE(IsWhole(Tan(Interval{-2, -1})));                         // pole at -pi/2
  EXPECT_TRUE(IsWhole(Tan(Interval{0, 4})));
}

TEST(IntervalTest, Atan2) {
  // x > 0: atan(y / x) is monotone in y / x.
  Interval r = Atan2(Interval{-1, 1}, Interval{1, 2});
  EXPECT_DOUBLE_EQ(r.lo, std::atan(-1.0));
  EXPECT_DOUBLE_EQ(r.hi, std::atan(1.0));
  // Otherwise the whole range of atan2.
  EXPECT_INTERVAL(Atan2(Interval{1, 2}, Interval{-1, 1}), -kPi, kPi);
  EXPECT_INTERVAL(Atan2(Interval{1, 2}, Interval{-2, -1}), -kPi, kPi);
}

TEST(IntervalTest, MinMax) {
  EXPECT_INTERVAL(Min(Interval{1, 5}, Interval{2, 3}), 1, 3);
  EXPECT_INTERVAL(Max(Interval{1, 5}, Interval{2, 3}), 2, 5);
  EXPECT_INTERVAL(Min(Interval{-1, 0}, Interval{4, 6}), -1, 0);
  EXPECT_INTERVAL(Max(Interval{-1, 0}, Interval{4, 6}), 4, 6);
}

TEST(IntervalTest, Pow) {
  EXPECT_INTERVAL(Pow(Interval{-2, 3}, Interval::Point(2)), 0, 9);
  EXPECT_INTERVAL(Pow(Interval{-3, -1}, Interval::Point(2)), 1, 9);
  EXPECT_INTERVAL(Pow(Interval{-2, 3}, Interval::Point(3)), -8, 27);
  EXPECT_INTERVAL(Pow(Interval{-2, 3}, Interval::Point(4)), 0, 81);
  EXPECT_INTERVAL(Pow(Interval{1, 2}, Interval::Point(-1)), 0.5, 1);
  EXPECT_INTERVAL(Pow(Interval{-2, -1}, Interval::Point(-1)), -1, -0.5);
  EXPECT_INTERVAL(Pow(Interval{1, 2}, Interval::Point(-2)), 0.25, 1);
  EXPECT_TRUE(IsWhole(Pow(Interval{-1, 1}, Interval::Point(-1))));
  EXPECT_TRUE(IsWhole(Pow(Interval{-1, 1}, Interval::Point(-2))));
  EXPECT_TRUE(IsWhole(Pow(Interval{0, 1}, Interval::Point(-1))));
  EXPECT_INTERVAL(Pow(Interval{-5, 5}, Interval::Point(0)), 1, 1);
  // Non-integer or non-point exponents of a positive base go through exp(e * log(b)).
  Interval root = Pow(Interval{4, 9}, Interval::Point(0.5));
  EXPECT_NEAR(root.lo, 2, 1e-12);
  EXPECT_NEAR(root.hi, 3, 1e-12);
  Interval grow = Pow(Interval{1, 2}, Interval{1, 2});
  EXPECT_NEAR(grow.lo, 1, 1e-12);
  EXPECT_NEAR(grow.hi, 4, 1e-12);
  Interval both = Pow(Interval{0.5, 2}, Interval{-1, 1});
  EXPECT_NEAR(both.lo, 0.5, 1e-12);
  EXPECT_NEAR(both.hi, 2, 1e-12);
}

// ---- enclosure property -------------------------------------------------------------------

struct UnaryCase {
  const char* name;
  std::function<Interval(Interval)> interval;
  std::function<double(double)> point;
};

struct BinaryCase {
  const char* name;
  std::function<Interval(Interval, Interval)> interval;
  std::function<double(double, double)> point;
};

// A random interval: endpoints from a few scales, sometimes a point, sometimes straddling 0.
Interval RandomInterval(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> pick(0, 5);
  double scale = std::array<double, 6>{0.1, 1, 2, 5, 10, 100}[static_cast<std::size_t>(pick(rng))];
  double a = unit(rng) * scale, b = unit(rng) * scale;
  if (pick(rng) == 0) b = a;
  return {std::min(a, b), std::max(a, b)};
}

double Sample(std::mt19937& rng, Interval a, int k) {
  if (k == 0) return a.lo;
  if (k == 1) return a.hi;
  std::uniform_real_distribution<double> t(0, 1);
  return a.lo + (a.hi - a.lo) * t(rng);
}

// Success when v lies in r, allowing for round-to-nearest error at the ends.
::testing::AssertionResult Encloses(Interval r, double v) {
  if (std::isnan(v)) return ::testing::AssertionSuccess();  // no value to enclose
  if (std::isinf(v) && (v > 0 ? r.hi == v : r.lo == v)) return ::testing::AssertionSuccess();
  double slack = std::isinf(v) ? 0 : 1e-9 * std::max(1.0, std::fabs(v));
  if (v >= r.lo - slack && v <= r.hi + slack) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << v << " is not in [" << r.lo << ", " << r.hi << "]";
}

TEST(IntervalTest, ResultsEncloseSampledValues) {
  std::vector<UnaryCase> unary = {
      {"neg", [](Interval a) { return -a; }, [](double x) { return -x; }},
      {"square", Square, [](double x) { return x * x; }},
      {"abs", Abs, [](double x) { return std::fabs(x); }},
      {"sqrt", Sqrt, [](double x) { return std::sqrt(x); }},
      {"exp",
       [](Interval a) {
         return Exp(Interval{a.lo / 10, a.hi / 10});
       },
       [](double x) { return std::exp(x / 10); }},
      {"log", Log, [](double x) { return std::log(x); }},
      {"sin", Sin, [](double x) { return std::sin(x); }},
      {"cos", Cos, [](double x) { return std::cos(x); }},
      {"tan", Tan, [](double x) { return std::tan(x); }},
      {"pow2", [](Interval a) { return Pow(a, Interval::Point(2)); },
       [](double x) { return std::pow(x, 2); }},
      {"pow3", [](Interval a) { return Pow(a, Interval::Point(3)); },
       [](double x) { return std::pow(x, 3); }},
      {"pow-1", [](Interval a) { return Pow(a, Interval::Point(-1)); },
       [](double x) { return std::pow(x, -1); }},
      {"pow-2", [](Interval a) { return Pow(a, Interval::Point(-2)); },
       [](double x) { return std::pow(x, -2); }},
      {"pow0.5", [](Interval a) { return Pow(a, Interval::Point(0.5)); },
       [](double x) { return std::pow(x, 0.5); }},
  };
  std::vector<BinaryCase> binary = {
      {"+", [](Interval a, Interval b) { return a + b; }, [](double x, double y) { return x + y; }},
      {"-", [](Interval a, Interval b) { return a - b; }, [](double x, double y) { return x - y; }},
      {"*", [](Interval a, Interval b) { return a * b; }, [](double x, double y) { return x * y; }},
      {"/", [](Interval a, Interval b) { return a / b; }, [](double x, double y) { return x / y; }},
      {"atan2", Atan2, [](double y, double x) { return std::atan2(y, x); }},
      {"min", Min, [](double x, double y) { return std::min(x, y); }},
      {"max", Max, [](double x, double y) { return std::max(x, y); }},
      {"pow",
       [](Interval a, Interval b) {
         return Pow(a, Interval{b.lo / 10, b.hi / 10});
       },
       [](double x, double y) { return std::pow(x, y / 10); }},
  };
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    Interval a = RandomInterval(rng), b = RandomInterval(rng);
    for (const UnaryCase& u : unary) {
      Interval r = u.interval(a);
      for (int k = 0; k < 12; ++k) {
        double x = Sample(rng, a, k);
        EXPECT_TRUE(Encloses(r, u.point(x)))
            << u.name << " over [" << a.lo << ", " << a.hi << "] at " << x;
      }
    }
    for (const BinaryCase& op : binary) {
      Interval r = op.interval(a, b);
      for (int k = 0; k < 12; ++k) {
        double x = Sample(rng, a, k % 3);  // k = 0, 1, 3, 4: the four corners
        double y = Sample(rng, b, (k / 3) % 3);
        EXPECT_TRUE(Encloses(r, op.point(x, y)))
            << op.name << " over [" << a.lo << ", " << a.hi << "] x [" << b.lo << ", " << b.hi
            << "] at " << x << ", " << y;
      }
    }
  }
}

}  // namespace
}  // namespace tltl
