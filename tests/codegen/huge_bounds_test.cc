// Huge time bounds (issue 17: 7): `F[1e9,1e9] p`, `F[0,1e9] p`, `U[0,1e9]`, `G[..]` and their
// combinations called on a few steps. Every kernel kind (exact, work-memory form, batch,
// gradient, smooth, smooth gradient) answers with work memory sized by min(bound, n) and agrees
// with the interpreter; ctest runs this under a 1 GB address-space limit (the kernels used to
// ask for 8-16 GB whatever n).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "diagnostics.h"
#include "frontend.h"
#include "huge_bounds.hpp"
#include "interpreter.h"
#include "model.h"

namespace tltl {
namespace {

struct Loaded {
  std::unique_ptr<SourceFile> file;
  Model model;
};

const Loaded& Spec() {
  static const Loaded* spec = [] {
    auto* s = new Loaded;
    std::string text, error;
    if (!ReadFile(TLTL_HUGE_BOUNDS_SPEC, text, error)) ADD_FAILURE() << error;
    s->file = std::make_unique<SourceFile>("huge_bounds.tltl", text);
    Diagnostics diags(*s->file);
    if (!CompileSpec(*s->file, diags, s->model)) ADD_FAILURE() << diags.Render();
    return s;
  }();
  return *spec;
}

bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

std::vector<double> States(std::mt19937_64& rng, std::size_t n) {
  std::uniform_int_distribution<int> grid(-4, 4);
  std::vector<double> s(n * huge_bounds::state_dim + 1);  // + 1: never a null pointer
  for (double& v : s) v = 0.25 * grid(rng);
  return s;
}

template <class S>
void Check(std::mt19937_64& rng) {
  const FormulaDef* def = Spec().model.FindFormula(S::name);
  ASSERT_NE(def, nullptr) << S::name;
  // A few steps need a few doubles of work memory, whatever the bounds.
  EXPECT_LE(S::work_size(5), 64u) << S::name;
  EXPECT_LE(S::grad_work_size(5), 100000u) << S::name;
  for (std::size_t n : {0, 1, 2, 5, 17, 40}) {
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<double> s = States(rng, n);
      if (trial == 3 && n > 0) s[rng() % (n * huge_bounds::state_dim)] = std::nan("");
      const std::string what = std::string(S::name) + " n=" + std::to_string(n);
      double expected = std::nan("");
      if (n > 0) {
        Interpreter interp(Spec().model, s.data(), n);
        expected = interp.Robustness(def->root);
      }
      EXPECT_PRED2(Same, S::robustness(s.data(), n), expected) << what;
      std::vector<double> work(S::work_size(n) + 1);
      EXPECT_PRED2(Same, S::robustness(s.data(), n, work.data()), expected) << what;
      // 9 trajectories: one group of 8 lanes and a remainder; trajectory 4 is this one.
      std::vector<double> all;
      std::vector<double> want(9);
      for (std::size_t j = 0; j < 9; ++j) {
        std::vector<double> t = j == 4 ? s : States(rng, n);
        if (n > 0) {
          Interpreter interp(Spec().model, t.data(), n);
          want[j] = interp.Robustness(def->root);
        } else {
          want[j] = std::nan("");
        }
        all.insert(all.end(), t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n * S::state_dim));
      }
      all.push_back(0);
      std::vector<double> out(9);
      S::batch(all.data(), n, 9, out.data());
      for (std::size_t j = 0; j < 9; ++j) EXPECT_PRED2(Same, out[j], want[j]) << what << " j=" << j;
      std::vector<double> grad(n * S::state_dim + 1), gwork(S::grad_work_size(n) + 1);
      EXPECT_PRED2(Same, S::grad(s.data(), n, grad.data(), gwork.data()), expected) << what;
      for (std::size_t k = 0; k < n * S::state_dim; ++k) {
        EXPECT_TRUE(std::isnan(expected) ? std::isnan(grad[k]) : std::isfinite(grad[k])) << what;
      }
      const double smooth = S::smooth(s.data(), n, 8.0);
      EXPECT_EQ(std::isnan(smooth), std::isnan(expected)) << what;
      EXPECT_PRED2(Same, S::smooth_grad(s.data(), n, 8.0, grad.data(), gwork.data()), smooth)
          << what;
    }
  }
}

TEST(HugeBounds, EveryKernelKindAgreesWithTheInterpreterOnFewSteps) {
  std::mt19937_64 rng(17007);
  using namespace huge_bounds;
  Check<at_bound_spec>(rng);
  Check<to_bound_spec>(rng);
  Check<from_five_spec>(rng);
  Check<until_huge_spec>(rng);
  Check<until_late_spec>(rng);
  Check<always_huge_spec>(rng);
  Check<mixed_spec>(rng);
  Check<nested_spec>(rng);
  Check<right_huge_spec>(rng);
  Check<left_huge_spec>(rng);
  Check<cubic_huge_spec>(rng);
  Check<cubic_both_spec>(rng);
}

// The work sizes follow min(bound, n): linear in n for the linear kernels, not 1e9.
TEST(HugeBounds, WorkSizesGrowWithTheTrajectoryNotTheBound) {
  using namespace huge_bounds;
  EXPECT_EQ(to_bound_work_size(0) + 5, to_bound_work_size(5));       // a block of min(W, n) + 1
  EXPECT_EQ(until_huge_work_size(0) + 10, until_huge_work_size(5));  // 2 buffers of min(h, n) + 1
  EXPECT_LE(at_bound_work_size(1000), 2100u);
  EXPECT_LE(nested_work_size(1000), 4100u);
}

}  // namespace
}  // namespace tltl
