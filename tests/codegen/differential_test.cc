// The correctness bar of the code generator: every generated kernel (single and batch)
// against the reference interpreter, on seeded random trajectories with N from 1 to 60,
// ties (values on a coarse grid) and NaN states. Any mismatch prints the formula and the
// trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "diagnostics.h"
#include "differential_registry.h"
#include "frontend.h"
#include "generated_spec.h"
#include "interpreter.h"
#include "model.h"

namespace tltl {
namespace {

using test::Agree;
using test::Load;
using test::LoadedSpec;

std::string Show(const std::vector<double>& states, std::size_t n, std::size_t dim) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += "  ";
    for (std::size_t c = 0; c < dim; ++c) {
      out += (c ? ", " : "") + std::to_string(states[i * dim + c]);
    }
    out += "\n";
  }
  return out;
}

// Values on a grid of 0.25 in [-1.25, 1.25]: atoms tie often.
std::vector<double> RandomStates(std::mt19937_64& rng, std::size_t n, std::size_t dim) {
  std::uniform_int_distribution<int> grid(-5, 5);
  std::vector<double> s(n * dim);
  for (double& v : s) v = 0.25 * grid(rng);
  return s;
}

// Trajectory sets per formula: N = 1, N = 2, then random N in [1, 60]; the last ones hold NaN.
// The sanitizer build runs fewer (it is there for memory errors, not for more cases).
#ifdef TLTL_DIFFERENTIAL_TRIALS
constexpr int kTrials = TLTL_DIFFERENTIAL_TRIALS;
#else
constexpr int kTrials = 6;
#endif

TEST(Differential, KernelsAgreeWithTheInterpreter) {
  const auto& entries = test::Registry();
  ASSERT_GE(entries.size(), static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS));
  std::mt19937_64 rng(20261213);
  std::size_t checked = 0, failures = 0;
  for (const test::KernelEntry& k : entries) {
    const LoadedSpec& spec = Load(k.spec);
    const FormulaDef* def = spec.model.FindFormula(k.formula);
    ASSERT_NE(def, nullptr) << k.spec << ": " << k.formula;
    const std::size_t dim = spec.model.state_dim;
    for (int trial = 0; trial < kTrials && failures < 10; ++trial) {
      std::size_t n = trial == 0 ? 1 : trial == 1 ? 2 : 1 + rng() % 60;
      const std::size_t count = 11;  // one batch of 8 lanes and a remainder of 3
      std::vector<double> all;
      std::vector<double> expected(count);
      std::vector<std::vector<double>> trajectories;
      for (std::size_t j = 0; j < count; ++j) {
        std::vector<double> s = RandomStates(rng, n, dim);
        if (trial == kTrials - 1 && j % 2 == 0) s[rng() % s.size()] = std::nan("");
        Interpreter interp(spec.model, s.data(), n);
        expected[j] = interp.Robustness(def->root);
        all.insert(all.end(), s.begin(), s.end());
        trajectories.push_back(std::move(s));
      }
      std::vector<double> batch(count, 12345.0);
      k.batch(all.data(), n, count, batch.data());
      for (std::size_t j = 0; j < count; ++j) {
        double single = k.single(trajectories[j].data(), n);
        ++checked;
        if (Agree(single, expected[j]) && Agree(batch[j], expected[j])) continue;
        ++failures;
        ADD_FAILURE() << k.spec << ": formula " << k.formula << " = " << def->text
                      << "\n  interpreter " << expected[j] << ", kernel " << single << ", batch "
                      << batch[j] << ", n = " << n << ", trajectory:\n"
                      << Show(trajectories[j], n, dim);
      }
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(checked, static_cast<std::size_t>(TLTL_DIFF_MIN_KERNELS) * kTrials * 11);
}

TEST(Differential, EmptyTrajectoryIsNaN) {
  for (const test::KernelEntry& k : test::Registry()) {
    EXPECT_TRUE(std::isnan(k.single(nullptr, 0))) << k.formula;
    double out[3] = {0, 0, 0};
    k.batch(nullptr, 0, 3, out);
    for (double v : out) EXPECT_TRUE(std::isnan(v)) << k.formula;
  }
}

}  // namespace
}  // namespace tltl
