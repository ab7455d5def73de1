// The generated API, on headers compiled at build time by tltl_add_specs: the NaN policy,
// empty trajectories, the spec type as a template parameter, caller work memory, and several
// generated headers linked into one program (kernel_api_other.cc includes them too).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "task1.hpp"
#include "task2.hpp"
#include "truncated.hpp"
#include "long_window.hpp"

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

}  // namespace
