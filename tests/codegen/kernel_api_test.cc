// The generated API, on headers compiled at build time by tltl_add_specs: the NaN policy,
// empty trajectories, the spec type as a template parameter, caller work memory, and several
// generated headers linked into one program (kernel_api_other.cc includes them too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "long_window.hpp"
#include "task1.hpp"
#include "task2.hpp"
#include "truncated.hpp"

double OtherTranslationUnitTask1(const double* states, std::size_t n);

namespace {

std::vector<double> SmoothTrajectory(std::size_t n, std::size_t dim, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0, 0.05);
  std::vector<double> s(n * dim, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t c = 0; c < dim; ++c) s[i * dim + c] = s[(i - 1) * dim + c] + step(rng);
  }
  return s;
}

// A generic user of a spec type: the runtime takes specs like this.
template <typename Spec>
double MeanRobustness(const std::vector<double>& states, std::size_t n, std::size_t count) {
  std::vector<double> out(count);
  Spec::batch(states.data(), n, count, out.data());
  double sum = 0;
  for (double v : out) sum += v;
  return sum / static_cast<double>(count);
}

TEST(KernelApi, NaNInAnyReadStateGivesNaN) {
  const std::size_t n = 30;
  std::vector<double> base = SmoothTrajectory(n, task1::state_dim, 1);
  ASSERT_FALSE(std::isnan(task1::phi1(base.data(), n)));
  // phi1 reads ee (components 6 and 7) at every step, through G.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c : {6u, 7u}) {
      std::vector<double> s = base;
      s[i * task1::state_dim + c] = std::nan("");
      EXPECT_TRUE(std::isnan(task1::phi1(s.data(), n))) << "step " << i << " component " << c;
      EXPECT_TRUE(std::isnan(task2::phi2(s.data(), n))) << "step " << i << " component " << c;
      double out[9];
      std::vector<double> many;
      for (int j = 0; j < 9; ++j) many.insert(many.end(), s.begin(), s.end());
      task1::phi1_batch(many.data(), n, 9, out);
      for (double v : out) EXPECT_TRUE(std::isnan(v));
    }
  }
  // The joint angles are not read: a NaN there changes nothing.
  std::vector<double> s = base;
  s[3] = std::nan("");
  EXPECT_EQ(task1::phi1(s.data(), n), task1::phi1(base.data(), n));
}

TEST(KernelApi, EmptyTrajectoryGivesNaN) {
  EXPECT_TRUE(std::isnan(task1::phi1(nullptr, 0)));
  EXPECT_TRUE(std::isnan(truncated::both_temporal(nullptr, 0)));
}

TEST(KernelApi, SpecTypeAsTemplateParameter) {
  const std::size_t n = 50, count = 13;
  std::vector<double> all;
  for (unsigned j = 0; j < count; ++j) {
    std::vector<double> s = SmoothTrajectory(n, task1::state_dim, 100 + j);
    all.insert(all.end(), s.begin(), s.end());
  }
  double direct = 0;
  for (std::size_t j = 0; j < count; ++j) direct += task1::phi1(all.data() + j * n * 8, n);
  EXPECT_DOUBLE_EQ(MeanRobustness<task1::phi1_spec>(all, n, count), direct / count);
  EXPECT_EQ(task1::phi1_spec::state_dim, 8u);
  EXPECT_STREQ(task1::phi1_spec::name, "phi1");
  EXPECT_TRUE(task1::phi1_spec::linear_time);
  EXPECT_FALSE(truncated::both_temporal_spec::linear_time);
}

TEST(KernelApi, CallerWorkMemoryMatchesAllocatingCall) {
  const std::size_t n = 40;
  std::vector<double> s = SmoothTrajectory(n, truncated::state_dim, 7);
  std::vector<double> work(truncated::both_temporal_work_size(n));
  EXPECT_EQ(truncated::both_temporal(s.data(), n, work.data()),
            truncated::both_temporal(s.data(), n));
  EXPECT_EQ(task1::phi1_work_size(1000), 0u);
  std::vector<double> long_work(long_window::long_hold_work_size(n));
  EXPECT_EQ(long_window::long_hold(s.data(), n, long_work.data()),
            long_window::long_hold(s.data(), n));
}

TEST(KernelApi, TwoTranslationUnitsLinkTheSameHeaders) {
  const std::size_t n = 20;
  std::vector<double> s = SmoothTrajectory(n, task1::state_dim, 3);
  EXPECT_EQ(OtherTranslationUnitTask1(s.data(), n), task1::phi1(s.data(), n));
}

// The gradient API (docs/gradients.md) through the spec type: central differences of
// Spec::smooth against Spec::smooth_grad, and of the exact kernel against Spec::grad.
template <typename Spec>
void CheckGradients(const std::vector<double>& base, std::size_t n, double beta) {
  std::vector<double> s = base, grad(n * Spec::state_dim), sgrad(n * Spec::state_dim);
  std::vector<double> work(Spec::grad_work_size(n));
  const double value = Spec::grad(s.data(), n, grad.data(), work.data());
  EXPECT_EQ(value, Spec::robustness(s.data(), n)) << Spec::name;
  const double smooth = Spec::smooth_grad(s.data(), n, beta, sgrad.data(), work.data());
  EXPECT_DOUBLE_EQ(smooth, Spec::smooth(s.data(), n, beta)) << Spec::name;
  const double h = 1e-6;
  for (std::size_t c = 0; c < n * Spec::state_dim; ++c) {
    const double x = s[c];
    s[c] = x + h;
    const double up = Spec::robustness(s.data(), n), sup = Spec::smooth(s.data(), n, beta);
    s[c] = x - h;
    const double down = Spec::robustness(s.data(), n), sdown = Spec::smooth(s.data(), n, beta);
    s[c] = x;
    EXPECT_NEAR(sgrad[c], (sup - sdown) / (2 * h), 1e-5 * std::max(1.0, std::fabs(sgrad[c])))
        << Spec::name << " component " << c;
    if (std::fabs((up - value) - (value - down)) < 1e-3 * h) {  // away from ties
      EXPECT_NEAR(grad[c], (up - down) / (2 * h), 1e-5 * std::max(1.0, std::fabs(grad[c])))
          << Spec::name << " component " << c;
    }
  }
}

TEST(KernelApi, GradientsThroughTheSpecType) {
  const std::size_t n = 60;
  std::vector<double> arm = SmoothTrajectory(n, task1::state_dim, 11);
  for (std::size_t i = 0; i < n; ++i) {  // pass near the goals
    arm[i * 8 + 6] += 0.6 * std::cos(0.1 * static_cast<double>(i));
    arm[i * 8 + 7] += 0.6 * std::sin(0.1 * static_cast<double>(i));
  }
  CheckGradients<task1::phi1_spec>(arm, n, 20.0);
  CheckGradients<task2::phi2_spec>(arm, n, 20.0);
  std::vector<double> xy = SmoothTrajectory(25, truncated::state_dim, 12);
  for (double& v : xy) v += 0.3;
  CheckGradients<truncated::eventually_until_spec>(xy, 25, 5.0);
  CheckGradients<truncated::both_temporal_spec>(xy, 25, 5.0);
  CheckGradients<truncated::bounded_left_spec>(xy, 25, 5.0);
  CheckGradients<truncated::then_temporal_spec>(xy, 25, 5.0);
  std::vector<double> x = SmoothTrajectory(40, long_window::state_dim, 13);
  for (double& v : x) v += 0.9;
  CheckGradients<long_window::long_hold_spec>(x, 40, 5.0);
  // Work sizes: task 1's tape is linear in n.
  EXPECT_EQ(task1::phi1_grad_work_size(2000) - task1::phi1_grad_work_size(1000),
            task1::phi1_grad_work_size(1000) - task1::phi1_grad_work_size(0));
}

TEST(KernelApi, GradientsOfNaNAreNaN) {
  const std::size_t n = 30;
  std::vector<double> s = SmoothTrajectory(n, task1::state_dim, 14);
  s[17 * 8 + 6] = std::nan("");
  std::vector<double> grad(n * 8), work(task1::phi1_grad_work_size(n));
  EXPECT_TRUE(std::isnan(task1::phi1_grad(s.data(), n, grad.data(), work.data())));
  for (double g : grad) EXPECT_TRUE(std::isnan(g));
  EXPECT_TRUE(std::isnan(task1::phi1_smooth(s.data(), n, 10.0)));
  EXPECT_TRUE(std::isnan(task1::phi1_smooth_grad(s.data(), n, 10.0, grad.data(), work.data())));
  for (double g : grad) EXPECT_TRUE(std::isnan(g));
  EXPECT_TRUE(std::isnan(task1::phi1_grad(nullptr, 0, nullptr, work.data())));
  EXPECT_TRUE(std::isnan(task1::phi1_smooth(nullptr, 0, 10.0)));
}

TEST(KernelApi, SmoothConvergesToExact) {
  const std::size_t n = 80;
  std::vector<double> s = SmoothTrajectory(n, task2::state_dim, 15);
  const double exact = task2::phi2(s.data(), n);
  // The bound the header states: B(phi2, N) = (8 + 4N) ln 2 + 2 ln N (docs/gradients.md),
  // about 236 at N = 80.
  for (double beta : {1.0, 10.0, 100.0, 1e3, 1e4, 1e5}) {
    const double error = std::fabs(task2::phi2_smooth(s.data(), n, beta) - exact);
    EXPECT_LE(error, 236.0 / beta) << "beta " << beta;
  }
}

}  // namespace

namespace {

// Work sizes past the plan's limit saturate to SIZE_MAX instead of wrapping around, and the
// kernels that take work memory then return NaN without touching it (issue 17, finding 8).
TEST(KernelApi, WorkSizesSaturateAndTheKernelsRefuse) {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  const std::size_t huge = std::size_t{1} << 32;  // a cubic work size past 2^64 bytes
  EXPECT_EQ(truncated::both_temporal_work_size(huge), kMax);
  EXPECT_EQ(truncated::both_temporal_grad_work_size(huge), kMax);
  EXPECT_EQ(task1::phi1_grad_work_size(kMax / 2), kMax);
  EXPECT_LT(truncated::both_temporal_work_size(1000), std::size_t{1} << 30);
  double work[1] = {42}, grad[1] = {42}, states[1] = {0};
  EXPECT_TRUE(std::isnan(truncated::both_temporal(states, huge, work)));
  EXPECT_TRUE(std::isnan(truncated::both_temporal_grad(states, huge, grad, work)));
  EXPECT_TRUE(std::isnan(truncated::both_temporal(states, huge)));  // allocates nothing
  EXPECT_EQ(work[0], 42);
  EXPECT_EQ(grad[0], 42);
}

}  // namespace
