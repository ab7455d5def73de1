// The gradient and smooth kernels (docs/gradients.md) of every generated spec of the
// differential test (random formulas over every operator, an exhaustive set, and random
// formulas over every function):
//   - NAME_grad returns the exact kernel's value and, away from ties (where the one-sided
//     differences agree), the central finite difference of the exact kernel (1e-5 relative);
//   - NAME_smooth_grad returns NAME_smooth and its central finite difference, everywhere;
//   - |NAME_smooth - NAME| stays within the documented bound B(phi, N) / beta for beta from 1
//     to 1e6, on ties too, so the smooth value converges to the exact one as beta grows;
//   - NaN states give NaN from every kernel that the exact kernel gives NaN for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "diagnostics.h"
#include "differential_registry.h"
#include "frontend.h"
#include "generated_spec.h"
#include "model.h"

namespace tltl {
namespace {

using test::Load;
using test::LoadedSpec;

bool Same(double a, double b, double rel = 1e-12) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b));
}

// The documented bound on |smooth - exact| times beta (docs/gradients.md), for N steps.
double SoftBound(const Model& m, NodeId id, std::size_t n) {
  const FormulaNode& f = m.formulas.node(id);
  const double ln2 = std::log(2.0);
  switch (f.op) {
    case FormulaOp::kTrue:
    case FormulaOp::kFalse:
    case FormulaOp::kAtom:
      return 0;
    case FormulaOp::kNot:
    case FormulaOp::kNext:
    case FormulaOp::kPrevious:
      return SoftBound(m, f.a, n);
    case FormulaOp::kAnd:
    case FormulaOp::kOr:
    case FormulaOp::kImplies:
      return std::max(SoftBound(m, f.a, n), SoftBound(m, f.b, n)) + ln2;
    case FormulaOp::kEventually:
    case FormulaOp::kAlways:
    case FormulaOp::kOnce:  // the past operators: the bounds of their mirrors
    case FormulaOp::kHistorically:
      return SoftBound(m, f.a, n) +
             std::log(f.bounded ? static_cast<double>(f.hi - f.lo + 1) : static_cast<double>(n));
    case FormulaOp::kUntil:
    case FormulaOp::kThen:
    case FormulaOp::kSince:
      return std::max(SoftBound(m, f.a, n), SoftBound(m, f.b, n)) +
             (2.0 * static_cast<double>(n) + 1) * ln2;
  }
  return 0;
}

std::vector<double> Uniform(std::mt19937_64& rng, std::size_t size) {
  std::uniform_real_distribution<double> u(-1.25, 1.25);
  std::vector<double> s(size);
  for (double& v : s) v = u(rng);
  return s;
}

std::vector<double> Grid(std::mt19937_64& rng, std::size_t size) {
  std::uniform_int_distribution<int> grid(-5, 5);
  std::vector<double> s(size);
  for (double& v : s) v = 0.25 * grid(rng);
  return s;
}

#ifdef TLTL_DIFFERENTIAL_TRIALS
constexpr int kTrials = 1;
// How much each test must have checked, so that it cannot pass by checking nothing (the
// sanitizer build has one trial on 300 random formulas, the default build 3 on 1000).
constexpr std::size_t kMinCompared = 500, kMinChecked = 2000, kMinNaN = 200;
#else
constexpr int kTrials = 3;
constexpr std::size_t kMinCompared = 10000, kMinChecked = 10000, kMinNaN = 500;
#endif
constexpr double kStep = 1e-6;
constexpr double kRelTol = 1e-5;

std::size_t TrialLength(std::mt19937_64& rng, int trial) {
  return trial == 0 ? 1 : trial == 1 ? 2 : 3 + rng() % 10;
}

TEST(Gradient, ExactGradientMatchesFiniteDifferencesAwayFromTies) {
  const auto& entries = test::Registry();
  ASSERT_GE(entries.size(), static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS));
  std::mt19937_64 rng(6);
  std::size_t compared = 0, kinks = 0, failures = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr);
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      const std::size_t n = TrialLength(rng, trial);
      std::vector<double> s = Uniform(rng, n * dim), grad(n * dim, 7.0);
      std::vector<double> work(k.grad_work_size(n) + 1);
      const double value = k.grad(s.data(), n, grad.data(), work.data());
      const double exact = k.single(s.data(), n);
      if (!Same(value, exact)) {
        ++failures;
        ADD_FAILURE() << k.spec << " " << k.formula << " = " << def->text << ": grad value "
                      << value << ", kernel " << exact;
        continue;
      }
      if (!std::isfinite(value)) {
        for (double g : grad) EXPECT_EQ(g, 0.0) << k.formula << " (infinite value)";
        continue;
      }
      for (std::size_t c = 0; c < n * dim; ++c) {
        const double x = s[c];
        s[c] = x + kStep;
        const double up = k.single(s.data(), n);
        s[c] = x - kStep;
        const double down = k.single(s.data(), n);
        s[c] = x;
        const double fwd = (up - value) / kStep, bwd = (value - down) / kStep;
        if (std::fabs(fwd - bwd) > 1e-3 * std::max({1.0, std::fabs(fwd), std::fabs(bwd)})) {
          ++kinks;  // an active set changes within the step: not differentiable here
          continue;
        }
        const double fd = (up - down) / (2 * kStep);
        ++compared;
        if (std::fabs(grad[c] - fd) <= kRelTol * std::max({1.0, std::fabs(fd), std::fabs(grad[c])}))
          continue;
        ++failures;
        ADD_FAILURE() << k.spec << " " << k.formula << " = " << def->text << ": n = " << n
                      << ", component " << c << ": grad " << grad[c] << ", finite difference "
                      << fd;
        break;
      }
    }
  }
  std::printf("exact gradients: %zu components compared, %zu skipped at kinks\n", compared, kinks);
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(compared, kMinCompared);
  EXPECT_LT(kinks * 100, compared) << "too many kinks: " << kinks;  // ties are rare
}

TEST(Gradient, SmoothGradientMatchesFiniteDifferences) {
  const auto& entries = test::Registry();
  std::mt19937_64 rng(7);
  std::size_t compared = 0, failures = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr);
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      const std::size_t n = TrialLength(rng, trial);
      const double beta = trial % 2 == 0 ? 3.0 : 25.0;
      std::vector<double> s = Uniform(rng, n * dim), grad(n * dim, 7.0);
      std::vector<double> work(k.grad_work_size(n) + 1);
      const double value = k.smooth_grad(s.data(), n, beta, grad.data(), work.data());
      const double smooth = k.smooth(s.data(), n, beta);
      if (!Same(value, smooth)) {
        ++failures;
        ADD_FAILURE() << k.spec << " " << k.formula << ": smooth_grad value " << value
                      << ", smooth " << smooth;
        continue;
      }
      if (!std::isfinite(value)) {
        for (double g : grad) EXPECT_EQ(g, 0.0) << k.formula << " (infinite value)";
        continue;
      }
      for (std::size_t c = 0; c < n * dim; ++c) {
        const double x = s[c];
        s[c] = x + kStep;
        const double up = k.smooth(s.data(), n, beta);
        s[c] = x - kStep;
        const double down = k.smooth(s.data(), n, beta);
        s[c] = x;
        const double fd = (up - down) / (2 * kStep);
        ++compared;
        if (std::fabs(grad[c] - fd) <= kRelTol * std::max({1.0, std::fabs(fd), std::fabs(grad[c])}))
          continue;
        ++failures;
        ADD_FAILURE() << k.spec << " " << k.formula << " = " << def->text << ": beta " << beta
                      << ", n = " << n << ", component " << c << ": grad " << grad[c]
                      << ", finite difference " << fd;
        break;
      }
    }
  }
  std::printf("smooth gradients: %zu components compared\n", compared);
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(compared, kMinCompared);
}

TEST(Gradient, SmoothValueIsWithinTheBoundAndConverges) {
  const auto& entries = test::Registry();
  std::mt19937_64 rng(8);
  std::size_t checked = 0, failures = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr);
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      const std::size_t n = trial == 0 ? 1 : 1 + rng() % 40;
      // Ties (a coarse grid) on odd trials: the bound holds there too.
      std::vector<double> s = trial % 2 ? Grid(rng, n * dim) : Uniform(rng, n * dim);
      const double exact = k.single(s.data(), n);
      const double bound = SoftBound(spec.model, def->root, n);
      for (double beta : {1.0, 10.0, 100.0, 1e3, 1e4, 1e6}) {
        const double smooth = k.smooth(s.data(), n, beta);
        ++checked;
        if (!std::isfinite(exact)) {
          if (smooth == exact) continue;
        } else {
          const double error = std::fabs(smooth - exact);
          const double slack = 1e-9 * std::max(1.0, std::fabs(exact));
          if (error <= bound / beta + slack) continue;
        }
        ++failures;
        ADD_FAILURE() << k.spec << " " << k.formula << " = " << def->text << ": n = " << n
                      << ", beta " << beta << ": smooth " << smooth << ", exact " << exact
                      << ", bound " << bound / beta;
        break;
      }
    }
  }
  std::printf("smooth values: %zu checked against the bound\n", checked);
  EXPECT_EQ(failures, 0u);
  EXPECT_GT(checked, kMinChecked);
}

TEST(Gradient, NaNStatesGiveNaN) {
  std::mt19937_64 rng(9);
  std::size_t nan_cases = 0;
  for (const test::KernelEntry& k : test::Registry()) {
    const std::size_t dim = Load(k.spec).model.state_dim;
    const std::size_t n = 1 + rng() % 12;
    std::vector<double> s = Uniform(rng, n * dim), grad(n * dim);
    s[rng() % s.size()] = std::nan("");
    std::vector<double> work(k.grad_work_size(n) + 1);
    const double exact = k.single(s.data(), n);
    const double value = k.grad(s.data(), n, grad.data(), work.data());
    EXPECT_TRUE(Same(value, exact)) << k.formula << ": " << value << " vs " << exact;
    if (std::isnan(exact)) {
      ++nan_cases;
      for (double g : grad) EXPECT_TRUE(std::isnan(g)) << k.formula;
      EXPECT_TRUE(std::isnan(k.smooth(s.data(), n, 10.0))) << k.formula;
      EXPECT_TRUE(std::isnan(k.smooth_grad(s.data(), n, 10.0, grad.data(), work.data())))
          << k.formula;
      for (double g : grad) EXPECT_TRUE(std::isnan(g)) << k.formula;
    }
    EXPECT_TRUE(std::isnan(k.grad(nullptr, 0, nullptr, work.data())));
    EXPECT_TRUE(std::isnan(k.smooth(nullptr, 0, 1.0)));
    EXPECT_TRUE(std::isnan(k.smooth_grad(nullptr, 0, 1.0, nullptr, work.data())));
  }
  std::printf("NaN: %zu kernels with a NaN value checked\n", nan_cases);
  EXPECT_GT(nan_cases, kMinNaN);
}

}  // namespace
}  // namespace tltl
