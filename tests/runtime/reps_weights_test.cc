// Tests of the REPS weights: the dual against naive and brute-force evaluation, the KL
// property (random returns, ties, unreachable bounds), degenerate inputs and extreme scales.
#include "runtime/reps_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

// g(eta) without the shift, in long double: only valid for moderate returns.
long double NaiveDual(const std::vector<double>& r, long double eta, long double eps) {
  long double sum = 0;
  for (double x : r) sum += std::exp(static_cast<long double>(x) / eta);
  return eta * eps + eta * std::log(sum / static_cast<long double>(r.size()));
}

std::vector<double> RandomReturns(std::mt19937_64& gen, std::size_t n, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  std::vector<double> r(n);
  for (double& x : r) x = normal(gen);
  return r;
}

void ExpectValidWeights(const RepsWeights& w, std::size_t n) {
  ASSERT_EQ(w.weights.size(), n);
  double sum = 0.0;
  for (double p : w.weights) {
    ASSERT_TRUE(std::isfinite(p));
    ASSERT_GE(p, 0.0);
    sum += p;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(w.eta));
  EXPECT_TRUE(std::isfinite(w.kl));
}

TEST(RepsDualTest, ShiftedFormEqualsNaiveForm) {
  const std::vector<double> r = {-1.0, 0.5, 2.0, 0.0, -3.5};
  for (double eta : {0.05, 0.3, 1.0, 7.0, 100.0}) {
    EXPECT_NEAR(RepsDual(r, eta, 0.4), static_cast<double>(NaiveDual(r, eta, 0.4)), 1e-12) << eta;
  }
}

TEST(RepsDualTest, DerivativeMatchesFiniteDifference) {
  const std::vector<double> r = {-1.0, 0.5, 2.0, 0.0, -3.5};
  for (double eta : {0.2, 1.0, 5.0}) {
    const double h = 1e-6 * eta;
    const double fd = (RepsDual(r, eta + h, 0.3) - RepsDual(r, eta - h, 0.3)) / (2 * h);
    EXPECT_NEAR(RepsDualDerivative(r, eta, 0.3), fd, 1e-6) << eta;
  }
}

TEST(RepsDualTest, InvalidArgumentsGiveNaN) {
  const std::vector<double> r = {1, 2};
  EXPECT_TRUE(std::isnan(RepsDual(r, 0.0, 0.1)));
  EXPECT_TRUE(std::isnan(RepsDual({}, 1.0, 0.1)));
  EXPECT_TRUE(std::isnan(RepsDual(std::vector<double>{1, NAN}, 1.0, 0.1)));
  EXPECT_TRUE(BoltzmannWeights(r, -1.0).empty());
}

TEST(RepsDualTest, OverflowFreeForHugeReturns) {
  const std::vector<double> r = {kMax, -kMax, 0.5 * kMax};
  const double g = RepsDual(r, 1e300, 0.1);
  EXPECT_TRUE(std::isfinite(g));
  const std::vector<double> p = BoltzmannWeights(r, 1e300);
  ASSERT_EQ(p.size(), 3u);
  for (double x : p) EXPECT_TRUE(std::isfinite(x));
}

// The solved eta minimises g: compare with a dense scan of eta on small cases.
TEST(SolveRepsWeightsTest, MatchesBruteForceScanOfTheDual) {
  std::mt19937_64 gen(1);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 6);
    const std::vector<double> r = RandomReturns(gen, n, 1.0);
    const double eps = 0.05 + 0.1 * (trial % 5);
    auto solved = SolveRepsWeights(r, eps);
    ASSERT_TRUE(solved.ok()) << solved.status().message();
    ASSERT_TRUE(solved->constraint_active);
    long double best_g = std::numeric_limits<long double>::infinity();
    double best_eta = 0.0;
    const double ratio = 1.001;
    for (double eta = 1e-3; eta < 1e3; eta *= ratio) {
      const long double g = NaiveDual(r, eta, eps);
      if (g < best_g) {
        best_g = g;
        best_eta = eta;
      }
    }
    EXPECT_NEAR(std::log(solved->eta), std::log(best_eta), 2 * std::log(ratio)) << trial;
    EXPECT_LE(static_cast<long double>(RepsDual(r, solved->eta, eps)), best_g + 1e-12L) << trial;
    // The weights are the Boltzmann weights at the solved eta (naive, long double).
    long double sum = 0;
    for (double x : r) sum += std::exp(static_cast<long double>(x) / solved->eta);
    for (std::size_t i = 0; i < n; ++i) {
      const long double naive = std::exp(static_cast<long double>(r[i]) / solved->eta) / sum;
      EXPECT_NEAR(solved->weights[i], static_cast<double>(naive), 1e-12) << trial;
    }
    EXPECT_NEAR(RepsDualDerivative(r, solved->eta, eps), 0.0, 1e-6 * eps);
  }
}

TEST(SolveRepsWeightsTest, KlEqualsEpsilonForRandomReturns) {
  std::mt19937_64 gen(2);
  for (std::size_t n : {2u, 5u, 10u, 30u, 100u}) {
    for (double eps : {1e-6, 1e-3, 0.01, 0.1, 0.5, 1.0, 2.0, 4.0}) {
      if (eps >= std::log(static_cast<double>(n)) - 0.01) continue;
      for (double scale : {1e-6, 1.0, 1e6}) {
        const std::vector<double> r = RandomReturns(gen, n, scale);
        auto w = SolveRepsWeights(r, eps);
        ASSERT_TRUE(w.ok()) << w.status().message();
        ExpectValidWeights(*w, n);
        EXPECT_TRUE(w->constraint_active);
        EXPECT_NEAR(w->kl, eps, 1e-3 * eps) << n << " " << eps << " " << scale;
        EXPECT_NEAR(KlToUniform(w->weights), eps, 1e-3 * eps) << n << " " << eps;
      }
    }
  }
}

TEST(SolveRepsWeightsTest, TiedBestReturns) {
  // k = 3 of N = 10 tied at the best return: the largest reachable KL is log(10/3) ~ 1.204.
  std::vector<double> r = {5, 1, 5, 2, 0, 5, -1, 3, 0.5, 4};
  auto reachable = SolveRepsWeights(r, 1.0);
  ASSERT_TRUE(reachable.ok());
  EXPECT_TRUE(reachable->constraint_active);
  EXPECT_NEAR(KlToUniform(reachable->weights), 1.0, 1e-3);

  // Just below the largest reachable KL is still reached.
  const double almost = std::log(10.0 / 3.0) - 1e-6;
  auto barely = SolveRepsWeights(r, almost);
  ASSERT_TRUE(barely.ok());
  EXPECT_TRUE(barely->constraint_active);
  EXPECT_NEAR(KlToUniform(barely->weights), almost, 1e-3 * almost);

  auto unreachable = SolveRepsWeights(r, 1.5);
  ASSERT_TRUE(unreachable.ok());
  ExpectValidWeights(*unreachable, r.size());
  EXPECT_FALSE(unreachable->constraint_active);
  EXPECT_LE(KlToUniform(unreachable->weights), 1.5);
  EXPECT_NEAR(KlToUniform(unreachable->weights), std::log(10.0 / 3.0), 1e-9);
  for (std::size_t i : {0u, 2u, 5u}) EXPECT_NEAR(unreachable->weights[i], 1.0 / 3.0, 1e-12);
}

TEST(SolveRepsWeightsTest, UnreachableWithoutTiesPutsAllWeightOnTheBest) {
  const std::vector<double> r = {0.1, 0.7, 0.3, 0.2};
  for (double eps : {std::log(4.0), 3.0, 50.0}) {
    auto w = SolveRepsWeights(r, eps);
    ASSERT_TRUE(w.ok());
    EXPECT_FALSE(w->constraint_active);
    EXPECT_LE(w->kl, eps);
    EXPECT_LE(KlToUniform(w->weights), eps);
    EXPECT_NEAR(w->weights[1], 1.0, 1e-12);
  }
}

TEST(SolveRepsWeightsTest, AllEqualReturnsGiveUniformWeights) {
  for (double value : {0.0, -3.0, 1e300, -kMax}) {
    const std::vector<double> r(7, value);
    auto w = SolveRepsWeights(r, 0.5);
    ASSERT_TRUE(w.ok());
    for (double p : w->weights) EXPECT_EQ(p, 1.0 / 7.0);
    EXPECT_EQ(w->kl, 0.0);
    EXPECT_EQ(w->eta, 0.0);
    EXPECT_FALSE(w->constraint_active);
  }
  auto single = SolveRepsWeights(std::vector<double>{2.0}, 0.5);
  ASSERT_TRUE(single.ok());
  EXPECT_EQ(single->weights, std::vector<double>{1.0});
}

TEST(SolveRepsWeightsTest, ExtremeMagnitudesAndSpreadsGiveNoNaN) {
  const std::vector<std::vector<double>> cases = {
      {1e300, -1e300, 5e299, 0.0},
      {kMax, -kMax, 0.0, 1.0},
      {kMax, kMax, -kMax},
      {0.0, 1e-300, 2e-300, 3e-300},
      {1e-300, 2e-300},
      {0.0, 5e-324, 1e-323},  // subnormal spread
      {1e300, std::nextafter(1e300, kMax), std::nextafter(1e300, 0.0)},
      {-1e300, -1e300 + 1e285, -1e300 + 2e285},
  };
  for (const std::vector<double>& r : cases) {
    for (double eps : {1e-3, 0.1, 0.5}) {
      auto w = SolveRepsWeights(r, eps);
      ASSERT_TRUE(w.ok()) << w.status().message();
      ExpectValidWeights(*w, r.size());
      EXPECT_LE(KlToUniform(w->weights), eps * (1 + 1e-3));
      if (w->constraint_active) {
        EXPECT_NEAR(KlToUniform(w->weights), eps, 1e-3 * eps);
      }
    }
  }
}

TEST(SolveRepsWeightsTest, ScaleAndShiftInvariant) {
  const std::vector<double> base = {0.0, 1.0, 2.0, 3.5, -1.0};
  auto reference = SolveRepsWeights(base, 0.3);
  ASSERT_TRUE(reference.ok());
  for (double scale : {1e-300, 1e-10, 1e10, 1e290}) {
    for (double shift : {0.0, 1.0}) {
      std::vector<double> r;
      for (double x : base) r.push_back(scale * x + shift * scale);
      auto w = SolveRepsWeights(r, 0.3);
      ASSERT_TRUE(w.ok());
      for (std::size_t i = 0; i < r.size(); ++i) {
        EXPECT_NEAR(w->weights[i], reference->weights[i], 1e-9) << scale;
      }
      EXPECT_NEAR(w->eta / scale, reference->eta, 1e-6 * reference->eta) << scale;
    }
  }
}

TEST(SolveRepsWeightsTest, EtaStaysWithinTheRelativeBounds) {
  const std::vector<double> r = {0.0, 1.0, 2.0};
  auto tiny_eps = SolveRepsWeights(r, kMinEpsilon);
  ASSERT_TRUE(tiny_eps.ok());
  EXPECT_LE(tiny_eps->eta, kEtaMaxRelative * 2.0);
  EXPECT_NEAR(tiny_eps->kl, kMinEpsilon, 1e-3 * kMinEpsilon);
  auto huge_eps = SolveRepsWeights(r, 100.0);
  ASSERT_TRUE(huge_eps.ok());
  EXPECT_DOUBLE_EQ(huge_eps->eta, kEtaMinRelative * 2.0);
}

TEST(SolveRepsWeightsTest, RejectsBadInput) {
  EXPECT_EQ(SolveRepsWeights({}, 0.5).status().message(), "REPS needs at least one return");
  const std::vector<double> with_nan = {1.0, std::nan(""), 2.0};
  EXPECT_EQ(SolveRepsWeights(with_nan, 0.5).status().message(), "return 1 is not finite (nan)");
  const std::vector<double> with_inf = {1.0, 2.0, -INFINITY};
  EXPECT_EQ(SolveRepsWeights(with_inf, 0.5).status().message(), "return 2 is not finite (-inf)");
  const std::vector<double> ok = {1.0, 2.0};
  EXPECT_FALSE(SolveRepsWeights(ok, 0.0).ok());
  EXPECT_FALSE(SolveRepsWeights(ok, -1.0).ok());
  EXPECT_FALSE(SolveRepsWeights(ok, std::nan("")).ok());
  EXPECT_FALSE(SolveRepsWeights(ok, INFINITY).ok());
}

TEST(KlToUniformTest, KnownValues) {
  EXPECT_EQ(KlToUniform(std::vector<double>{0.25, 0.25, 0.25, 0.25}), 0.0);
  EXPECT_NEAR(KlToUniform(std::vector<double>{1.0, 0.0, 0.0, 0.0}), std::log(4.0), 1e-15);
  EXPECT_NEAR(KlToUniform(std::vector<double>{0.5, 0.5, 0.0}), std::log(1.5), 1e-15);
}

}  // namespace
}  // namespace tltl::rt
