// Dense rewards from a spec (runtime/dense_reward.h) on the point mass of docs/runtime.md:
// the prefix-difference rewards sum to the terminal robustness, the prefix rewards are the
// prefix robustness, a wrong state width is an error, and step-based REPS trains on them.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "point_mass_reach.hpp"
#include "runtime/dense_reward.h"
#include "runtime/point_mass.h"
#include "runtime/rollout_engine.h"
#include "runtime/trainer.h"

namespace tltl::rt {
namespace {

using Spec = point_mass_reach::reach_spec;

// One rollout of a random policy (seeded) on the point mass.
Trajectory SomeTrajectory(const PointMass& env, std::uint64_t seed) {
  auto policy =
      LinearGaussianPolicy::Create(env.horizon(), env.state_dim(), env.action_dim(),
                                   Eigen::Vector2d(0.3, 0.2), Eigen::Matrix2d::Identity());
  EXPECT_TRUE(policy.ok());
  Rng rng = Rng::ForSample(seed, 0, 0);
  Rollout rollout;
  EXPECT_TRUE(RolloutOne(env, *policy, rng, &rollout).ok());
  return rollout.trajectory;
}

TEST(DenseRewardTest, PrefixDifferencesSumToTheTerminalRobustness) {
  const PointMass env;
  StatusOr<StepRewardFn> dense = PrefixDifferenceReward<Spec>(env);
  ASSERT_TRUE(dense.ok()) << dense.status().message();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Trajectory t = SomeTrajectory(env, seed);
    std::vector<double> rewards(t.num_steps(), 99.0);
    (*dense)(t, rewards);
    const double terminal = Spec::robustness(t.states_data(), t.num_states());
    const double sum = std::accumulate(rewards.begin(), rewards.end(), 0.0);
    EXPECT_NEAR(sum, terminal, 1e-9 * (1 + std::fabs(terminal))) << "seed " << seed;
    // Each reward is the change of the prefix robustness over one step.
    point_mass_reach::reach_monitor monitor;
    double before = monitor.push(t.states_data());
    for (std::size_t k = 0; k < rewards.size(); ++k) {
      const double after = monitor.push(t.states_data() + (k + 1) * Spec::state_dim);
      EXPECT_EQ(rewards[k], k == 0 ? after : after - before) << "step " << k;
      before = after;
    }
  }
}

TEST(DenseRewardTest, PrefixRobustnessIsTheValueOfEveryPrefix) {
  const PointMass env;
  StatusOr<StepRewardFn> dense = PrefixRobustnessReward<Spec>(env);
  ASSERT_TRUE(dense.ok());
  const Trajectory t = SomeTrajectory(env, 3);
  std::vector<double> rewards(t.num_steps());
  (*dense)(t, rewards);
  for (std::size_t k = 0; k < rewards.size(); ++k) {
    EXPECT_EQ(rewards[k], Spec::robustness(t.states_data(), k + 2)) << "step " << k;
  }
}

// An environment one state component wider than the spec.
struct WidePointMass : PointMass {
  WidePointMass() : PointMass(PointMassConfig{}) {}
  std::size_t state_dim() const { return PointMass::state_dim() + 1; }
};

TEST(DenseRewardTest, WrongStateWidthIsAnError) {
  const WidePointMass wide;
  const StatusOr<StepRewardFn> dense = PrefixDifferenceReward<Spec>(wide);
  ASSERT_FALSE(dense.ok());
  EXPECT_NE(dense.status().message().find("state_dim is 5"), std::string::npos)
      << dense.status().message();
}

TEST(DenseRewardTest, StepBasedRepsTrainsOnTheDenseReward) {
  const PointMass env;
  StatusOr<StepRewardFn> dense = PrefixDifferenceReward<Spec>(env);
  StatusOr<RewardFn> rho = SpecReward<Spec>(env);
  ASSERT_TRUE(dense.ok() && rho.ok());
  Objective objective;
  objective.step_reward = *dense;
  objective.use_step_rewards = true;
  objective.robustness = *rho;
  TrainerOptions options;
  options.iterations = 30;
  options.num_samples = 30;
  options.seed = 4;
  options.variant = RepsVariant::kStepBased;
  options.progress.mode = ProgressMode::kOff;
  auto policy = LinearGaussianPolicy::Create(env.horizon(), env.state_dim(), env.action_dim(),
                                             Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
  ASSERT_TRUE(policy.ok());
  const TrainResult result = Train(env, std::move(policy).value(), objective, options);
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  ASSERT_EQ(result.history.size(), 30u);
  // The return of a sample is its dense rewards' sum: the terminal robustness.
  EXPECT_NEAR(result.history[0].returns.mean, *result.history[0].mean_robustness, 1e-6);
  EXPECT_GT(*result.history.back().mean_robustness, *result.history.front().mean_robustness);
}

}  // namespace
}  // namespace tltl::rt
