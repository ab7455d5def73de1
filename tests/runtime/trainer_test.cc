// Tests of the trainer: convergence (quadratic bandit, point mass with episodic and
// step-based REPS), determinism across thread counts, logging, and the error cases.
#include "runtime/trainer.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <new>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "runtime/point_mass.h"
#include "test_environments.h"

namespace tltl::rt {
namespace {

constexpr std::size_t kHorizon = 40;

PointMassConfig ReachingConfig() {
  PointMassConfig config;
  config.horizon = kHorizon;
  return config;
}

LinearGaussianPolicy InitialPolicy(std::size_t horizon, std::size_t state_dim,
                                   std::size_t action_dim) {
  auto p = LinearGaussianPolicy::Create(
      horizon, state_dim, action_dim, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(action_dim)),
      Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(action_dim),
                                static_cast<Eigen::Index>(action_dim)));
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

TrainerOptions QuietOptions(std::size_t iterations, std::size_t samples) {
  TrainerOptions options;
  options.iterations = iterations;
  options.num_samples = samples;
  options.seed = 2024;
  options.progress.mode = ProgressMode::kOff;
  return options;
}

// Final distance to the goal of the mean policy (no exploration, no process noise).
double MeanPolicyDistance(const LinearGaussianPolicy& policy, PointMassConfig config) {
  config.process_noise = 0.0;
  const PointMass env(config);
  Rng rng(0);
  Eigen::VectorXd s(4), next(4), a(2);
  env.Reset(rng, s);
  for (std::size_t t = 0; t < env.horizon(); ++t) {
    policy.MeanAction(t, s, a);
    env.Step(s, a, rng, next);
    s.swap(next);
  }
  return (s.head<2>() - config.goal).norm();
}

// The CSV log without its last column (seconds), which is the only one allowed to differ.
std::string WithoutSeconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

void ExpectSamePolicy(const LinearGaussianPolicy& a, const LinearGaussianPolicy& b) {
  ASSERT_EQ(a.horizon(), b.horizon());
  for (std::size_t t = 0; t < a.horizon(); ++t) {
    EXPECT_EQ(a.mean(t), b.mean(t)) << t;
    EXPECT_EQ(a.covariance(t), b.covariance(t)) << t;
  }
}

TEST(TrainerTest, EpisodicRepsSolvesAQuadraticBandit) {
  const testing::Bandit env(3);
  const Eigen::Vector3d target(1.0, -2.0, 0.5);
  Objective objective;
  objective.reward = testing::QuadraticBanditReward(target);
  const TrainResult result = Train(env, InitialPolicy(1, 3, 3), objective, QuietOptions(40, 50));
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  ASSERT_EQ(result.history.size(), 40u);
  EXPECT_LT((result.policy.mean(0) - target).norm(), 0.05);
  EXPECT_LT(result.policy.covariance(0).trace(), 0.01);
  EXPECT_LT(result.history.front().returns.mean, -3.0);
  EXPECT_GT(result.history.back().returns.mean, -0.01);
}

TEST(TrainerTest, EpisodicRepsLearnsPointMassReachingWithATerminalReward) {
  const PointMassConfig config = ReachingConfig();
  const PointMass env(config);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  objective.robustness = PointMassReachRobustness(config.goal, 0.1);
  TrainerOptions options = QuietOptions(60, 30);
  options.num_threads = 2;
  const TrainResult result = Train(env, InitialPolicy(kHorizon, 4, 2), objective, options);
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  EXPECT_GT(MeanPolicyDistance(InitialPolicy(kHorizon, 4, 2), config), 1.4);
  EXPECT_LT(MeanPolicyDistance(result.policy, config), 0.06);
  const IterationStats& first = result.history.front();
  const IterationStats& last = result.history.back();
  EXPECT_LT(first.returns.mean, -0.5);
  EXPECT_GT(last.returns.mean, -0.1);
  ASSERT_TRUE(last.satisfied_fraction.has_value());
  EXPECT_LT(*first.satisfied_fraction, 0.2);
  EXPECT_GT(*last.satisfied_fraction, 0.6);
  EXPECT_GT(*last.mean_robustness, 0.0);
}

TEST(TrainerTest, StepBasedRepsLearnsPointMassReachingWithAStepReward) {
  const PointMassConfig config = ReachingConfig();
  const PointMass env(config);
  Objective objective;
  objective.use_step_rewards = true;
  objective.robustness = PointMassReachRobustness(config.goal, 0.1);
  TrainerOptions options = QuietOptions(60, 30);
  options.variant = RepsVariant::kStepBased;
  const TrainResult result = Train(env, InitialPolicy(kHorizon, 4, 2), objective, options);
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  EXPECT_LT(MeanPolicyDistance(result.policy, config), 0.25);
  EXPECT_GT(result.history.back().returns.mean, 0.5 * result.history.front().returns.mean);
  EXPECT_GT(*result.history.back().satisfied_fraction, 0.8);
}

TEST(TrainerTest, StepBasedWithATerminalOnlyRewardEqualsEpisodic) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 15;
  const PointMass env(config);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  TrainerOptions options = QuietOptions(8, 10);
  std::ostringstream episodic_csv, step_csv;
  options.csv = &episodic_csv;
  const TrainResult episodic = Train(env, InitialPolicy(15, 4, 2), objective, options);
  options.variant = RepsVariant::kStepBased;
  options.csv = &step_csv;
  const TrainResult step = Train(env, InitialPolicy(15, 4, 2), objective, options);
  ASSERT_TRUE(episodic.status.ok());
  ASSERT_TRUE(step.status.ok());
  ExpectSamePolicy(episodic.policy, step.policy);
  EXPECT_EQ(WithoutSeconds(episodic_csv.str()), WithoutSeconds(step_csv.str()));
}

TEST(TrainerTest, BitIdenticalForOneTwoAndEightThreads) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 20;
  config.initial_noise = 0.05;
  config.bound = 1.5;  // variable-length episodes too
  const PointMass env(config);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  objective.use_step_rewards = true;
  objective.robustness = PointMassReachRobustness(config.goal, 0.2);
  for (RepsVariant variant : {RepsVariant::kEpisodic, RepsVariant::kStepBased}) {
    std::vector<std::string> logs;
    std::vector<LinearGaussianPolicy> policies;
    for (unsigned threads : {1u, 2u, 8u}) {
      TrainerOptions options = QuietOptions(6, 12);
      options.variant = variant;
      options.num_threads = threads;
      std::ostringstream csv;
      options.csv = &csv;
      TrainResult result = Train(env, InitialPolicy(20, 4, 2), objective, options);
      ASSERT_TRUE(result.status.ok()) << result.status.message();
      ASSERT_EQ(result.history.size(), 6u);
      logs.push_back(WithoutSeconds(csv.str()));
      policies.push_back(std::move(result.policy));
    }
    EXPECT_EQ(logs[0], logs[1]);
    EXPECT_EQ(logs[0], logs[2]);
    ExpectSamePolicy(policies[0], policies[1]);
    ExpectSamePolicy(policies[0], policies[2]);
    // Another seed gives another run, so the comparison above is not vacuous.
    TrainerOptions options = QuietOptions(6, 12);
    options.variant = variant;
    options.seed = 7;
    std::ostringstream csv;
    options.csv = &csv;
    ASSERT_TRUE(Train(env, InitialPolicy(20, 4, 2), objective, options).status.ok());
    EXPECT_NE(WithoutSeconds(csv.str()), logs[0]);
  }
}

// Smooth exploration (knots every 4 steps) keeps runs bit-identical across thread counts, and
// is another run than independent noise.
TEST(TrainerTest, KnotNoiseRunsAreBitIdenticalForOneAndTwoThreads) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 20;
  const PointMass env(config);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  std::vector<std::string> logs;
  std::vector<LinearGaussianPolicy> policies;
  for (unsigned threads : {1u, 2u}) {
    LinearGaussianPolicy policy = InitialPolicy(20, 4, 2);
    ASSERT_TRUE(policy.SetNoiseKnotInterval(4).ok());
    TrainerOptions options = QuietOptions(6, 12);
    options.num_threads = threads;
    std::ostringstream csv;
    options.csv = &csv;
    TrainResult result = Train(env, std::move(policy), objective, options);
    ASSERT_TRUE(result.status.ok()) << result.status.message();
    EXPECT_EQ(result.policy.noise_knot_interval(), 4u);  // kept through the updates
    logs.push_back(WithoutSeconds(csv.str()));
    policies.push_back(std::move(result.policy));
  }
  EXPECT_EQ(logs[0], logs[1]);
  ExpectSamePolicy(policies[0], policies[1]);
  TrainerOptions options = QuietOptions(6, 12);
  std::ostringstream csv;
  options.csv = &csv;
  ASSERT_TRUE(Train(env, InitialPolicy(20, 4, 2), objective, options).status.ok());
  EXPECT_NE(WithoutSeconds(csv.str()), logs[0]);
}

TEST(TrainerTest, CsvLogAndProgressLines) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 10;
  const PointMass env(config);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  objective.robustness = PointMassReachRobustness(config.goal, 0.5);
  TrainerOptions options = QuietOptions(5, 8);
  std::ostringstream csv, progress;
  options.csv = &csv;
  options.progress = {ProgressMode::kPlain, 2, &progress};
  const TrainResult result = Train(env, InitialPolicy(10, 4, 2), objective, options);
  ASSERT_TRUE(result.status.ok());
  std::string expected = CsvHeader();
  for (const IterationStats& s : result.history) expected += CsvRow(s);
  EXPECT_EQ(csv.str(), expected);
  const IterationStats& s = result.history[2];
  EXPECT_EQ(s.iteration, 2u);
  EXPECT_LE(s.returns.min, s.returns.mean);
  EXPECT_LE(s.returns.mean, s.returns.max);
  EXPECT_GT(s.returns.std, 0.0);
  EXPECT_GT(s.eta, 0.0);
  EXPECT_NEAR(s.kl, options.reps.epsilon, 1e-3 * options.reps.epsilon);
  ASSERT_TRUE(s.satisfied_fraction.has_value());
  EXPECT_GE(*s.satisfied_fraction, 0.0);
  EXPECT_LE(*s.satisfied_fraction, 1.0);
  // Plain progress: iterations 1, 2, 4 and 5 (1-based) with every = 2.
  std::istringstream lines(progress.str());
  std::vector<std::string> got;
  for (std::string line; std::getline(lines, line);) got.push_back(line.substr(0, 9));
  EXPECT_EQ(got, (std::vector<std::string>{"iter 1/5 ", "iter 2/5 ", "iter 4/5 ", "iter 5/5 "}));
}

TEST(TrainerTest, NoRobustnessLeavesItsColumnsEmpty) {
  const testing::Bandit env(2);
  Objective objective;
  objective.reward = testing::QuadraticBanditReward(Eigen::Vector2d(1, 1));
  TrainerOptions options = QuietOptions(2, 5);
  std::ostringstream csv;
  options.csv = &csv;
  const TrainResult result = Train(env, InitialPolicy(1, 2, 2), objective, options);
  ASSERT_TRUE(result.status.ok());
  EXPECT_FALSE(result.history[0].mean_robustness.has_value());
  EXPECT_NE(csv.str().find(",,,"), std::string::npos);
}

TEST(TrainerTest, CallbackSeesEveryIterationAndCanStop) {
  const testing::Bandit env(2);
  Objective objective;
  objective.reward = testing::QuadraticBanditReward(Eigen::Vector2d(1, 1));
  std::vector<std::size_t> seen;
  const TrainResult result =
      Train(env, InitialPolicy(1, 2, 2), objective, QuietOptions(10, 5),
            [&](const IterationStats& stats, const LinearGaussianPolicy& policy,
                std::span<const Rollout> rollouts) {
              seen.push_back(stats.iteration);
              EXPECT_EQ(rollouts.size(), 5u);
              EXPECT_EQ(policy.horizon(), 1u);
              return stats.iteration < 3;
            });
  ASSERT_TRUE(result.status.ok());
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(result.history.size(), 4u);
}

TEST(TrainerTest, HugeReturnsTrainWithoutNaN) {
  const testing::Bandit env(2);
  const Eigen::Vector2d target(1, -1);
  for (double scale : {1e300, 1e-300}) {
    Objective objective;
    const RewardFn base = testing::QuadraticBanditReward(target);
    objective.reward = [base, scale](const Trajectory& t) { return scale * base(t); };
    const TrainResult result = Train(env, InitialPolicy(1, 2, 2), objective, QuietOptions(30, 50));
    ASSERT_TRUE(result.status.ok()) << result.status.message();
    for (const IterationStats& s : result.history) {
      EXPECT_TRUE(std::isfinite(s.returns.mean) && std::isfinite(s.returns.std));
      EXPECT_TRUE(std::isfinite(s.eta) && std::isfinite(s.kl));
    }
    EXPECT_TRUE(result.policy.mean(0).allFinite());
    EXPECT_LT((result.policy.mean(0) - target).norm(), 0.05) << scale;
  }
}

// The lowest sample of `batch` whose first x action exceeds `threshold`.
std::size_t FirstSampleAbove(const std::vector<Rollout>& batch, double threshold) {
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (batch[i].trajectory.action(0)[0] > threshold) return i;
  }
  return batch.size();
}

TEST(TrainerTest, NonFiniteRewardStopsWithIterationAndSample) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 10;
  const PointMass env(config);
  std::atomic<bool> poisoned{false};
  const RewardFn base = PointMassTerminalReward(config.goal);
  Objective objective;
  objective.reward = [&poisoned, base](const Trajectory& t) {
    if (poisoned.load() && t.action(0)[0] > 0.0) return std::numeric_limits<double>::quiet_NaN();
    return base(t);
  };
  const TrainerOptions options = QuietOptions(10, 12);
  std::vector<LinearGaussianPolicy> after_second;
  const TrainResult result =
      Train(env, InitialPolicy(10, 4, 2), objective, options,
            [&](const IterationStats& stats, const LinearGaussianPolicy& policy,
                std::span<const Rollout>) {
              if (stats.iteration == 1) {
                after_second.push_back(policy);
                poisoned = true;  // from iteration 2 on
              }
              return true;
            });
  ASSERT_EQ(after_second.size(), 1u);
  // Replay iteration 2 to find which sample must be named.
  std::vector<Rollout> batch;
  ASSERT_TRUE(RunRollouts(env, after_second[0], {options.seed, 2, 12, 1}, &batch).ok());
  const std::size_t sample = FirstSampleAbove(batch, 0.0);
  ASSERT_LT(sample, 12u);
  ASSERT_FALSE(result.status.ok());
  EXPECT_EQ(result.status.message(),
            fmt::format("iteration 2, sample {}: non-finite reward (nan)", sample));
  EXPECT_EQ(result.history.size(), 2u);
  ExpectSamePolicy(result.policy, after_second[0]);
}

TEST(TrainerTest, NonFiniteRobustnessIsAnError) {
  const testing::Bandit env(2);
  Objective objective;
  objective.reward = testing::QuadraticBanditReward(Eigen::Vector2d(1, 1));
  objective.robustness = [](const Trajectory& t) {
    return t.action(0)[1] > 0.5 ? -std::numeric_limits<double>::infinity() : 1.0;
  };
  const TrainerOptions options = QuietOptions(3, 8);
  const TrainResult result = Train(env, InitialPolicy(1, 2, 2), objective, options);
  std::vector<Rollout> batch;
  ASSERT_TRUE(RunRollouts(env, InitialPolicy(1, 2, 2), {options.seed, 0, 8, 1}, &batch).ok());
  std::size_t sample = 0;
  while (sample < batch.size() && !(batch[sample].trajectory.action(0)[1] > 0.5)) ++sample;
  ASSERT_LT(sample, 8u);
  EXPECT_EQ(result.status.message(),
            fmt::format("iteration 0, sample {}: non-finite robustness (-inf); if it is a TLTL "
                        "robustness, set `option rho_max = C` (a finite C) in the spec to bound "
                        "`true`, empty windows and `X` at the end",
                        sample));
  EXPECT_TRUE(result.history.empty());
}

// Issue 17, finding 21: a -inf reward (the default rho_max = inf) names `option rho_max`.
TEST(TrainerTest, InfiniteRewardNamesOptionRhoMax) {
  const testing::Bandit env(1);
  Objective objective;
  objective.reward = [](const Trajectory&) { return -std::numeric_limits<double>::infinity(); };
  const TrainResult result = Train(env, InitialPolicy(1, 1, 1), objective, QuietOptions(3, 4));
  EXPECT_EQ(result.status.message().rfind("iteration 0, sample 0: non-finite reward (-inf); ", 0),
            0u)
      << result.status.message();
  EXPECT_NE(result.status.message().find("`option rho_max = C`"), std::string::npos);
}

// Issue 17, finding 14: a huge user-given count is an error, not a length_error or bad_alloc.
TEST(TrainerTest, HugeCountsAreErrorsNotAborts) {
  const testing::Bandit env(1);
  Objective objective;
  objective.reward = testing::QuadraticBanditReward(Eigen::VectorXd::Ones(1));
  const LinearGaussianPolicy policy = InitialPolicy(1, 1, 1);
  EXPECT_EQ(Train(env, policy, objective, QuietOptions(18446744073709551615u, 4)).status.message(),
            "iterations must be at most 10000000, got 18446744073709551615");
  EXPECT_EQ(Train(env, policy, objective, QuietOptions(100000000000u, 4)).status.message(),
            "iterations must be at most 10000000, got 100000000000");
  EXPECT_EQ(Train(env, policy, objective, QuietOptions(3, 18446744073709551615u)).status.message(),
            "samples per iteration must be in [2, 100000], got 18446744073709551615");
  // The largest accepted count runs (and stops at once through the callback).
  std::size_t calls = 0;
  const TrainResult most = Train(env, policy, objective, QuietOptions(kMaxIterations, 4),
                                 [&](const IterationStats&, const LinearGaussianPolicy&,
                                     std::span<const Rollout>) { return ++calls < 2; });
  EXPECT_TRUE(most.status.ok()) << most.status.message();
  EXPECT_EQ(most.history.size(), 2u);
}

// Memory running out inside the loop is an error value, not an exception.
TEST(TrainerTest, BadAllocInTheSamplerIsAnError) {
  const BatchSampler sampler = [](const LinearGaussianPolicy&, const RolloutRequest&,
                                  std::vector<Rollout>*,
                                  const SampleHook&) -> Status { throw std::bad_alloc(); };
  Objective objective;
  objective.reward = [](const Trajectory&) { return 0.0; };
  const TrainResult result =
      TrainWithSampler(sampler, InitialPolicy(1, 1, 1), objective, QuietOptions(3, 4));
  EXPECT_EQ(result.status.message(), "out of memory after 0 iterations (4 samples per iteration)");
}

// A one-step bandit whose step reward is the largest double.
class HugeStepRewardBandit : public testing::Bandit {
 public:
  HugeStepRewardBandit() : Bandit(1) {}
  StepOutcome Step(ConstVectorRef s, ConstVectorRef a, Rng& rng, VectorRef next) const {
    Bandit::Step(s, a, rng, next);
    return {std::numeric_limits<double>::max(), false};
  }
};

TEST(TrainerTest, OverflowingReturnIsAnError) {
  const HugeStepRewardBandit env;
  Objective objective;
  objective.use_step_rewards = true;
  objective.reward = [](const Trajectory&) { return std::numeric_limits<double>::max(); };
  const TrainResult result = Train(env, InitialPolicy(1, 1, 1), objective, QuietOptions(3, 4));
  EXPECT_EQ(result.status.message(), "iteration 0, sample 0: non-finite return (inf)");
}

TEST(TrainerTest, NonFiniteStateStopsWithIterationAndSample) {
  PointMassConfig config = ReachingConfig();
  config.horizon = 10;
  const testing::NanStatePointMass env(config, 1.5);
  Objective objective;
  objective.reward = PointMassTerminalReward(config.goal);
  const TrainResult result = Train(env, InitialPolicy(10, 4, 2), objective, QuietOptions(3, 12));
  ASSERT_FALSE(result.status.ok());
  EXPECT_EQ(result.status.message().rfind("iteration 0, sample ", 0), 0u)
      << result.status.message();
  EXPECT_NE(result.status.message().find(": non-finite state at step "), std::string::npos);
  EXPECT_TRUE(result.history.empty());
}

TEST(TrainerTest, RejectsBadConfigurations) {
  const PointMass env(ReachingConfig());
  Objective objective;
  objective.reward = PointMassTerminalReward(Eigen::Vector2d(1, 1));
  const LinearGaussianPolicy policy = InitialPolicy(kHorizon, 4, 2);
  EXPECT_EQ(Train(env, policy, objective, QuietOptions(3, 0)).status.message(),
            "samples per iteration must be in [2, 100000], got 0");
  EXPECT_EQ(Train(env, policy, objective, QuietOptions(3, 1)).status.message(),
            "samples per iteration must be in [2, 100000], got 1");
  EXPECT_EQ(Train(env, policy, Objective{}, QuietOptions(3, 5)).status.message(),
            "objective has no reward: set a reward, use_step_rewards, or both");
  TrainerOptions bad_eps = QuietOptions(3, 5);
  bad_eps.reps.epsilon = std::nan("");
  EXPECT_FALSE(Train(env, policy, objective, bad_eps).status.ok());
  TrainerOptions bad_floor = QuietOptions(3, 5);
  bad_floor.reps.covariance_floor = -1.0;
  EXPECT_FALSE(Train(env, policy, objective, bad_floor).status.ok());
  EXPECT_EQ(
      Train(env, InitialPolicy(kHorizon, 3, 2), objective, QuietOptions(3, 5)).status.message(),
      "environment state_dim 4 != policy state_dim 3");
  EXPECT_EQ(
      Train(env, InitialPolicy(kHorizon + 1, 4, 2), objective, QuietOptions(3, 5)).status.message(),
      "environment horizon 40 != policy horizon 41");
  const TrainResult none = Train(env, policy, objective, QuietOptions(0, 5));
  EXPECT_TRUE(none.status.ok());
  EXPECT_TRUE(none.history.empty());
}

}  // namespace
}  // namespace tltl::rt
