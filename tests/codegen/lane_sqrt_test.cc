// The square roots of the generated kernels, which must give the same bits as std::sqrt:
// detail::lane_sqrt, the vectorizable one of the batch kernels (built with -mfma, so the header
// takes its software branch), and detail::scalar_sqrt, the single kernels' (the sqrtsd
// builtin). Checked on special values, random bit patterns of every binade, exact squares,
// their neighbours and the doubles next to rounding midpoints; and the batch kernels that use
// lane_sqrt equal the single ones bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "task1.hpp"
#include "task2.hpp"

#if !defined(__FMA__) && !defined(__FP_FAST_FMA)
#error "lane_sqrt_test must be compiled with FMA enabled (-mfma)"
#endif

namespace {

std::uint64_t Bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

double FromBits(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, sizeof d);
  return d;
}

// Counts the inputs where lane_sqrt or scalar_sqrt differs from std::sqrt (any NaN equals
// any NaN), and reports the first few.
class Checker {
 public:
  void Check(double x) {
    ++checked_;
    const double want = std::sqrt(x);
    Compare(x, want, task2::detail::lane_sqrt(x), "lane_sqrt");
    Compare(x, want, task2::detail::scalar_sqrt(x), "scalar_sqrt");
  }
  long checked() const { return checked_; }
  long mismatches() const { return mismatches_; }

 private:
  void Compare(double x, double want, double got, const char* name) {
    if (std::isnan(want) && std::isnan(got)) return;
    if (Bits(want) == Bits(got)) return;
    if (++mismatches_ <= 5) {
      ADD_FAILURE() << std::hexfloat << "sqrt(" << x << "): std::sqrt " << want << ", " << name
                    << " " << got;
    }
  }

  long checked_ = 0;
  long mismatches_ = 0;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LaneSqrt, SpecialValues) {
  Checker c;
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             2.0,
                             4.0,
                             0.25,
                             kInf,
                             -kInf,
                             -1.0,
                             -std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::denorm_min(),
                             2 * std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(),
                             std::nextafter(std::numeric_limits<double>::min(), 0.0),
                             std::numeric_limits<double>::max(),
                             std::nextafter(std::numeric_limits<double>::max(), 0.0),
                             0x1p-900,
                             std::nextafter(0x1p-900, 0.0),
                             std::nextafter(0x1p-900, 1.0),
                             0x1p-1022,
                             0x1p1023};
  for (double x : specials) c.Check(x);
  EXPECT_EQ(c.mismatches(), 0);
  // The sign of zero is kept, and negative inputs give NaN.
  EXPECT_TRUE(std::signbit(task2::detail::lane_sqrt(-0.0)));
  EXPECT_TRUE(std::isnan(task2::detail::lane_sqrt(-1e-300)));
  EXPECT_TRUE(std::signbit(task2::detail::scalar_sqrt(-0.0)));
  EXPECT_TRUE(std::isnan(task2::detail::scalar_sqrt(-1e-300)));
}

TEST(LaneSqrt, RandomBitPatternsOfEveryBinade) {
  Checker c;
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000000; ++i) {
    const double x = FromBits(rng() & 0x7FFFFFFFFFFFFFFFu);  // positive, any exponent
    if (std::isfinite(x)) c.Check(x);
  }
  for (int i = 0; i < 200000; ++i) c.Check(FromBits(rng() & 0x000FFFFFFFFFFFFFu));  // subnormal
  EXPECT_GT(c.checked(), 1000000);
  EXPECT_EQ(c.mismatches(), 0);
}

TEST(LaneSqrt, SquaresTheirNeighboursAndNearMidpoints) {
  Checker c;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 10.0);
  for (int i = 0; i < 300000; ++i) {
    const double y = uniform(rng);
    const double x = y * y;
    c.Check(x);
    c.Check(std::nextafter(x, 0.0));
    c.Check(std::nextafter(x, kInf));
    // x close to (y + ulp/2)^2, where the rounding of sqrt(x) is hardest to decide.
    const double y1 = 1 + y;
    const long double mid =
        static_cast<long double>(y1) + static_cast<long double>(std::nextafter(y1, kInf) - y1) / 2;
    const double m = static_cast<double>(mid * mid);
    c.Check(m);
    c.Check(std::nextafter(m, 0.0));
    c.Check(std::nextafter(m, kInf));
  }
  EXPECT_EQ(c.mismatches(), 0);
}

// Arm-like rows (8 doubles; ee at 6 and 7) with a NaN planted in some trajectories.
std::vector<double> Trajectories(std::size_t n, std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.05);
  std::vector<double> s(n * count * 8, 0.0);
  for (std::size_t j = 0; j < count; ++j) {
    double* t = s.data() + j * n * 8;
    for (std::size_t i = 1; i < n; ++i) {
      for (std::size_t k = 0; k < 8; ++k) t[i * 8 + k] = t[(i - 1) * 8 + k] + step(rng);
    }
    if (j % 5 == 3) t[(j % n) * 8 + 6 + j % 2] = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

TEST(LaneSqrt, BatchKernelsEqualSingleKernelsBitForBit) {
  for (std::size_t n : {1u, 2u, 17u, 200u}) {
    const std::size_t count = 19;  // two groups of 8 lanes and a remainder
    const std::vector<double> s = Trajectories(n, count, static_cast<unsigned>(n));
    std::vector<double> out1(count), out2(count);
    task1::phi1_batch(s.data(), n, count, out1.data());
    task2::phi2_batch(s.data(), n, count, out2.data());
    for (std::size_t j = 0; j < count; ++j) {
      const double* t = s.data() + j * n * 8;
      const double want1 = task1::phi1(t, n);
      const double want2 = task2::phi2(t, n);
      EXPECT_EQ(std::isnan(want1), std::isnan(out1[j])) << "n " << n << " trajectory " << j;
      EXPECT_EQ(std::isnan(want2), std::isnan(out2[j])) << "n " << n << " trajectory " << j;
      if (!std::isnan(want1)) EXPECT_EQ(Bits(want1), Bits(out1[j])) << "n " << n << " j " << j;
      if (!std::isnan(want2)) EXPECT_EQ(Bits(want2), Bits(out2[j])) << "n " << n << " j " << j;
    }
  }
}

}  // namespace
