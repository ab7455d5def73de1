// The helper files the generated headers embed (compiler/helpers/*.h), compiled and tested on
// their own: they are real C++ under the project's warnings, not text in string literals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "helpers/fma.h"
#include "helpers/generic.h"
#include "helpers/minmax.h"
#include "helpers/sqrt.h"

namespace {

namespace h = tltl_helpers;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Helpers, MinAndMaxPropagateNaNAndTheFastOnesDoNot) {
  EXPECT_EQ(h::min(1.0, 2.0), 1.0);
  EXPECT_EQ(h::max(1.0, 2.0), 2.0);
  EXPECT_TRUE(std::isnan(h::min(1.0, kNaN)));
  EXPECT_TRUE(std::isnan(h::min(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(h::max(kNaN, 1.0)));
  EXPECT_EQ(h::min_fast(3.0, -1.0), -1.0);
  EXPECT_EQ(h::max_fast(3.0, -1.0), 3.0);
}

// The semantics' min/max select b when b is NaN or below (above) a, else a: the same operand,
// bit for bit (signed zeros, infinities and NaN payloads included), as the one-expression form
// `(b < a || b != b) ? b : a` the helpers were spelled as before.
TEST(Helpers, MinAndMaxSelectTheSemanticsOperand) {
  const double inf = std::numeric_limits<double>::infinity();
  const double payload = std::nan("7");
  const double values[] = {-inf, -2.5, -0.0, 0.0, 1.0, 3.0, inf, kNaN, -kNaN, payload};
  auto bits = [](double x) {
    std::uint64_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u;
  };
  for (double a : values) {
    for (double b : values) {
      const double min = (b < a || b != b) ? b : a;
      const double max = (b > a || b != b) ? b : a;
      EXPECT_EQ(bits(h::min(a, b)), bits(min)) << a << " " << b;
      EXPECT_EQ(bits(h::max(a, b)), bits(max)) << a << " " << b;
    }
  }
}

TEST(Helpers, TheNanFlagIsSetByATrueTestAndStaysSet) {
  double flag = 0.0;
  flag = h::nan_flag(flag, false);
  EXPECT_EQ(flag, 0.0);
  flag = h::nan_flag(flag, true);
  EXPECT_EQ(flag, 1.0);
  flag = h::nan_flag(flag, false);
  EXPECT_EQ(flag, 1.0);
  EXPECT_EQ(h::nan_flag(1.0, true), 1.0);
}

TEST(Helpers, SquareRootsAreStdSqrtBitForBit) {
  for (double x : {0.0, -0.0, 1e-310, 0.5, 2.0, 1e300, h::inf}) {
    EXPECT_EQ(h::scalar_sqrt(x), std::sqrt(x)) << x;
    EXPECT_EQ(h::lane_sqrt(x), std::sqrt(x)) << x;
    EXPECT_EQ(std::signbit(h::lane_sqrt(x)), std::signbit(std::sqrt(x))) << x;
  }
  EXPECT_TRUE(std::isnan(h::lane_sqrt(-1.0)));
  double v[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  h::sqrt_lanes(v);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(v[k], std::sqrt(static_cast<double>(k)));
}

// One rounding with FMA instructions, two without: (1 + 2^-30)(1 - 2^-30) - 1 is -2^-60
// exactly, and 0 when the product is rounded first.
TEST(Helpers, MulAddRoundsOnceWhereTheTargetHasFma) {
  const double x = 1 + 0x1p-30, y = 1 - 0x1p-30;
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__ARM_FEATURE_FMA)
  EXPECT_EQ(h::mul_add(x, y, -1.0), -0x1p-60);
#else
  EXPECT_EQ(h::mul_add(x, y, -1.0), 0.0);
#endif
  EXPECT_EQ(h::mul_add(2.0, 3.0, 1.0), 7.0);
  EXPECT_TRUE(std::isnan(h::mul_add(kNaN, 1.0, 1.0)));
}

TEST(Helpers, ContextsSelectTheOperandAndItsCode) {
  h::hard_ctx cx;
  const h::gv a{1.0, 3.0}, b{2.0, 5.0};
  EXPECT_EQ(cx.min(a, b).c, 3.0);
  EXPECT_EQ(cx.max(a, b).c, 5.0);
  EXPECT_EQ(cx.min_fast(b, a).c, 3.0);
  EXPECT_EQ(cx.neg(a).c, -3.0);
  h::soft_ctx soft{1e6};
  EXPECT_NEAR(soft.max(a, b).v, 2.0, 1e-9);
  EXPECT_NEAR(soft.min_fast(a, b).v, 1.0, 1e-9);
}

}  // namespace
