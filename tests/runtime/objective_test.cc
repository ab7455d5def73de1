// Tests of the objective helpers: a generated-kernel signature used as a reward.
#include "runtime/objective.h"

#include <cstddef>

#include <gtest/gtest.h>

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
  EXPECT_EQ(KernelReward(&LastX)(t), -7.0);
}

TEST(KernelRewardTest, EvaluatesTheKernelOnAllStates) {
  Trajectory t(2, 1, 2);
  t.Reset(Eigen::Vector2d(3, 1));                               // 2
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(5, 4));    // 1
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(1, 1.5));  // -0.5 (the final state)
  const RewardFn reward = KernelReward(&MinXMinusY);
  EXPECT_EQ(reward(t), -0.5);
}

}  // namespace
}  // namespace tltl::rt
