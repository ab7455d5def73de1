// Tests of the rollout engine: per-sample streams, bit-identical results for 1, 2 and 8
// threads, the done signal, and errors naming the iteration and sample.
#include "runtime/rollout_engine.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "runtime/point_mass.h"
#include "test_environments.h"

namespace tltl::rt {
namespace {

LinearGaussianPolicy PointMassPolicy(std::size_t horizon) {
  auto p = LinearGaussianPolicy::Create(horizon, 4, 2, Eigen::Vector2d(0.2, 0.1),
                                        Eigen::MatrixXd::Identity(2, 2));
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

void ExpectBitIdentical(const std::vector<Rollout>& a, const std::vector<Rollout>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].feed_forward, b[i].feed_forward) << i;
    EXPECT_EQ(a[i].trajectory.states(), b[i].trajectory.states()) << i;
    EXPECT_EQ(a[i].trajectory.actions(), b[i].trajectory.actions()) << i;
    EXPECT_TRUE(
        std::equal(a[i].trajectory.step_rewards().begin(), a[i].trajectory.step_rewards().end(),
                   b[i].trajectory.step_rewards().begin(), b[i].trajectory.step_rewards().end()))
        << i;
  }
}

TEST(RolloutEngineTest, BitIdenticalForOneTwoAndEightThreads) {
  PointMassConfig config;
  config.horizon = 30;
  config.initial_noise = 0.05;
  const PointMass env(config);
  const LinearGaussianPolicy policy = PointMassPolicy(30);
  std::vector<Rollout> one, two, eight;
  ASSERT_TRUE(RunRollouts(env, policy, {5, 2, 17, 1}, &one).ok());
  ASSERT_TRUE(RunRollouts(env, policy, {5, 2, 17, 2}, &two).ok());
  ASSERT_TRUE(RunRollouts(env, policy, {5, 2, 17, 8}, &eight).ok());
  ExpectBitIdentical(one, two);
  ExpectBitIdentical(one, eight);
  // Reusing the buffers gives the same result again.
  ASSERT_TRUE(RunRollouts(env, policy, {5, 2, 17, 2}, &one).ok());
  ExpectBitIdentical(one, eight);
}

TEST(RolloutEngineTest, EachSampleUsesItsOwnStream) {
  const PointMass env{PointMassConfig{}};
  const LinearGaussianPolicy policy = PointMassPolicy(env.horizon());
  std::vector<Rollout> batch;
  ASSERT_TRUE(RunRollouts(env, policy, {9, 4, 3, 2}, &batch).ok());
  for (std::size_t i = 0; i < 3; ++i) {
    Rng rng = Rng::ForSample(9, 4, i);
    Rollout single;
    ASSERT_TRUE(RolloutOne(env, policy, rng, &single).ok());
    EXPECT_EQ(single.feed_forward, batch[i].feed_forward);
    EXPECT_EQ(single.trajectory.states(), batch[i].trajectory.states());
  }
  EXPECT_NE(batch[0].feed_forward, batch[1].feed_forward);
  std::vector<Rollout> other_iteration;
  ASSERT_TRUE(RunRollouts(env, policy, {9, 5, 3, 2}, &other_iteration).ok());
  EXPECT_NE(batch[0].feed_forward, other_iteration[0].feed_forward);
}

TEST(RolloutEngineTest, TrajectoriesFollowThePolicyAndTheEnvironment) {
  PointMassConfig config;
  config.horizon = 5;
  config.process_noise = 0.0;
  const PointMass env(config);
  const LinearGaussianPolicy policy = PointMassPolicy(5);
  std::vector<Rollout> batch;
  ASSERT_TRUE(RunRollouts(env, policy, {1, 0, 2, 1}, &batch).ok());
  const Trajectory& t = batch[1].trajectory;
  ASSERT_EQ(t.num_steps(), 5u);
  ASSERT_EQ(t.num_states(), 6u);
  EXPECT_FALSE(t.done());
  Rng unused(0);
  Eigen::VectorXd next(4);
  for (std::size_t s = 0; s < 5; ++s) {
    EXPECT_EQ(t.action(s), batch[1].feed_forward.row(static_cast<Eigen::Index>(s)).transpose());
    const StepOutcome o = env.Step(t.state(s), t.action(s), unused, next);
    EXPECT_EQ(t.state(s + 1), next);
    EXPECT_EQ(t.step_rewards()[s], o.reward);
  }
}

TEST(RolloutEngineTest, DoneSignalEndsTheEpisodeEarly) {
  PointMassConfig config;
  config.horizon = 40;
  config.bound = 0.3;
  const PointMass env(config);
  auto policy = LinearGaussianPolicy::Create(40, 4, 2, Eigen::Vector2d(5, 0),
                                             Eigen::MatrixXd::Identity(2, 2) * 0.01);
  ASSERT_TRUE(policy.ok());
  std::vector<Rollout> batch;
  ASSERT_TRUE(RunRollouts(env, *policy, {1, 0, 4, 2}, &batch).ok());
  for (const Rollout& r : batch) {
    EXPECT_TRUE(r.trajectory.done());
    EXPECT_LT(r.trajectory.num_steps(), 40u);
    EXPECT_GT(std::abs(r.trajectory.state(r.trajectory.num_states() - 1)[0]), 0.3);
    EXPECT_LE(std::abs(r.trajectory.state(r.trajectory.num_states() - 2)[0]), 0.3);
    EXPECT_EQ(r.feed_forward.rows(), 40);  // drawn for the whole horizon
  }
}

// The lowest sample whose feed-forward exceeds `threshold` in x at some step, and that step.
std::pair<std::size_t, std::size_t> FirstExceeding(const LinearGaussianPolicy& policy,
                                                   std::uint64_t seed, std::uint64_t iteration,
                                                   std::size_t n, double threshold) {
  for (std::size_t i = 0; i < n; ++i) {
    Rng rng = Rng::ForSample(seed, iteration, i);
    RowMatrix ff;
    policy.SampleFeedForward(rng, &ff);
    for (Eigen::Index t = 0; t < ff.rows(); ++t) {
      if (ff(t, 0) > threshold) return {i, static_cast<std::size_t>(t)};
    }
  }
  return {n, 0};
}

TEST(RolloutEngineTest, NonFiniteStateNamesIterationSampleAndStep) {
  PointMassConfig config;
  config.horizon = 10;
  const testing::NanStatePointMass env(config, 2.0);
  const LinearGaussianPolicy policy = PointMassPolicy(10);
  // A seed whose first failing sample is not sample 0, so the index is really tested.
  std::uint64_t seed = 0;
  std::pair<std::size_t, std::size_t> first{0, 0};
  for (; seed < 100; ++seed) {
    first = FirstExceeding(policy, seed, 7, 20, 2.0);
    if (first.first > 0 && first.first < 20) break;
  }
  ASSERT_LT(seed, 100u);
  const auto [sample, step] = first;
  for (unsigned threads : {1u, 2u, 8u}) {
    std::vector<Rollout> batch;
    const Status s = RunRollouts(env, policy, {seed, 7, 20, threads}, &batch);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message(), fmt::format("iteration 7, sample {}: non-finite state at step {} "
                                       "(entry 1 = nan)",
                                       sample, step + 1));
  }
}

TEST(RolloutEngineTest, ExceptionsFromTheEnvironmentBecomeErrors) {
  PointMassConfig config;
  config.horizon = 10;
  const testing::ThrowingPointMass env(config, 2.0);
  const LinearGaussianPolicy policy = PointMassPolicy(10);
  const auto [sample, step] = FirstExceeding(policy, 3, 7, 20, 2.0);
  ASSERT_LT(sample, 20u);
  std::vector<Rollout> batch;
  const Status s = RunRollouts(env, policy, {3, 7, 20, 2}, &batch);
  EXPECT_EQ(s.message(),
            fmt::format("iteration 7, sample {}: exception: simulator exploded", sample));
}

TEST(RolloutEngineTest, HookErrorsAreReportedPerSample) {
  const PointMass env{PointMassConfig{}};
  const LinearGaussianPolicy policy = PointMassPolicy(env.horizon());
  std::vector<Rollout> batch;
  const Status s =
      RunRollouts(env, policy, {0, 1, 6, 2}, &batch, [](std::size_t i, const Rollout&) {
        return i >= 4 ? Status::Error("bad hook") : Status::Ok();
      });
  EXPECT_EQ(s.message(), "iteration 1, sample 4: bad hook");
}

TEST(RolloutEngineTest, IncompatibleDimensionsAreRejected) {
  const PointMass env{PointMassConfig{}};
  std::vector<Rollout> batch;
  auto wrong_state = LinearGaussianPolicy::Create(env.horizon(), 3, 2, Eigen::Vector2d(0, 0),
                                                  Eigen::MatrixXd::Identity(2, 2));
  ASSERT_TRUE(wrong_state.ok());
  EXPECT_EQ(RunRollouts(env, *wrong_state, {0, 0, 2, 1}, &batch).message(),
            "environment state_dim 4 != policy state_dim 3");
  auto wrong_action = LinearGaussianPolicy::Create(env.horizon(), 4, 3, Eigen::Vector3d(0, 0, 0),
                                                   Eigen::MatrixXd::Identity(3, 3));
  ASSERT_TRUE(wrong_action.ok());
  EXPECT_EQ(RunRollouts(env, *wrong_action, {0, 0, 2, 1}, &batch).message(),
            "environment action_dim 2 != policy action_dim 3");
  const LinearGaussianPolicy wrong_horizon = PointMassPolicy(env.horizon() + 1);
  EXPECT_EQ(RunRollouts(env, wrong_horizon, {0, 0, 2, 1}, &batch).message(),
            "environment horizon 50 != policy horizon 51");
}

}  // namespace
}  // namespace tltl::rt
