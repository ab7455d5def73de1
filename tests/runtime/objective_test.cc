// Tests of the objective helpers: a generated-kernel signature used as a reward, and
// SpecReward's state-width check.
#include "runtime/objective.h"

#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "runtime/spec_reward.h"
#include "test_environments.h"

namespace tltl::rt {
namespace {

// Shaped like a compiled TLTL kernel for state_dim 2: min over rows of (x - y).
double MinXMinusY(const double* states, std::size_t n_rows) {
  double rho = states[0] - states[1];
  for (std::size_t t = 1; t < n_rows; ++t) {
    const double v = states[2 * t] - states[2 * t + 1];
    rho = v < rho ? v : rho;
  }
  return rho;
}

// Generated kernels are `inline ... noexcept`; their address converts to KernelFn.
inline double LastX(const double* states, std::size_t n_rows) noexcept {
  return states[2 * (n_rows - 1)];
}

TEST(KernelRewardTest, AcceptsNoexceptKernels) {
  Trajectory t(2, 1, 1);
  t.Reset(Eigen::Vector2d(3, 1));
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(-7, 4));
  EXPECT_EQ(KernelReward(&LastX, 2)(t), -7.0);
}

TEST(KernelRewardTest, EvaluatesTheKernelOnAllStates) {
  Trajectory t(2, 1, 2);
  t.Reset(Eigen::Vector2d(3, 1));                               // 2
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(5, 4));    // 1
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(1, 1.5));  // -0.5 (the final state)
  const RewardFn reward = KernelReward(&MinXMinusY, 2);
  EXPECT_EQ(reward(t), -0.5);
}

TEST(KernelRewardTest, AnotherStateWidthGivesNaNWithoutCallingTheKernel) {
  Trajectory t(3, 1, 1);
  t.Reset(Eigen::Vector3d(3, 1, 0));
  EXPECT_TRUE(std::isnan(KernelReward(&LastX, 2)(t)));
  EXPECT_TRUE(std::isnan(KernelReward(&LastX, 2)(Trajectory(2, 1, 0))));  // no states
}

// Shaped like a generated `NAME_spec` type for a state of 2 doubles.
struct TwoWideSpec {
  static constexpr std::size_t state_dim = 2;
  static constexpr const char* name = "last_x";
  static double robustness(const double* states, std::size_t n) noexcept {
    return LastX(states, n);
  }
  static double robustness(const double*, std::size_t, double*) noexcept { return 0; }
};

TEST(SpecRewardTest, MatchingWidthEvaluatesTheSpec) {
  const testing::Bandit env(2);
  StatusOr<RewardFn> reward = SpecReward<TwoWideSpec>(env);
  ASSERT_TRUE(reward.ok()) << reward.status().message();
  Trajectory t(2, 2, 1);
  t.Reset(Eigen::Vector2d(3, 1));
  t.Append(Eigen::Vector2d::Zero(), Eigen::Vector2d(-7, 4));
  EXPECT_EQ((*reward)(t), -7.0);
}

// Issue 15: a 5-wide environment on a narrower spec is an error, not misread rows.
TEST(SpecRewardTest, WrongStateWidthIsAnErrorAtConstruction) {
  const testing::Bandit five(5);
  const StatusOr<RewardFn> reward = SpecReward<TwoWideSpec>(five);
  ASSERT_FALSE(reward.ok());
  EXPECT_EQ(reward.status().message(),
            "spec formula last_x reads states of 2 doubles, but the environment's state_dim is 5");
}

}  // namespace
}  // namespace tltl::rt
