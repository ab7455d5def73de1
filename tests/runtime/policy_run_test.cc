// Tests of RunPolicy and WritePolicyRuns: mean and sampled episodes, determinism across
// threads, the robustness summary, the error cases and the CSV files.
#include "runtime/policy_run.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/point_mass.h"
#include "runtime/trajectory_csv.h"
#include "test_environments.h"

namespace tltl::rt {
namespace {

namespace fs = std::filesystem;

LinearGaussianPolicy Policy(std::size_t horizon, double mean_x) {
  auto p = LinearGaussianPolicy::Create(horizon, 4, 2, Eigen::Vector2d(mean_x, 0),
                                        0.25 * Eigen::Matrix2d::Identity());
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

PointMassConfig Config() {
  PointMassConfig config;
  config.horizon = 12;
  return config;
}

// The final x position: positive when the point mass moved right.
double FinalX(const Trajectory& t) { return t.state(t.num_states() - 1)[0]; }

TEST(RunPolicyTest, MeanEpisodesFollowTheMeanAction) {
  PointMassConfig config = Config();
  config.process_noise = 0.0;
  const PointMass env(config);
  const LinearGaussianPolicy policy = Policy(config.horizon, 1.0);
  PolicyRunOptions options;
  options.episodes = 3;
  const StatusOr<PolicyRuns> runs = RunPolicy(env, policy, &FinalX, options);
  ASSERT_TRUE(runs.ok()) << runs.status().message();
  ASSERT_EQ(runs->trajectories.size(), 3u);
  ASSERT_EQ(runs->robustness.size(), 3u);
  for (const Trajectory& t : runs->trajectories) {
    ASSERT_EQ(t.num_states(), config.horizon + 1);
    for (std::size_t s = 0; s < t.num_steps(); ++s) EXPECT_EQ(t.action(s), Eigen::Vector2d(1, 0));
  }
  // No noise anywhere: the three episodes are the same, all move right.
  EXPECT_EQ(runs->robustness[0], runs->robustness[2]);
  EXPECT_GT(runs->robustness[0], 0.0);
  EXPECT_EQ(runs->satisfied, 3u);
  EXPECT_EQ(runs->satisfied_fraction, 1.0);
  EXPECT_EQ(runs->mean_robustness, runs->robustness[0]);
}

TEST(RunPolicyTest, SampledEpisodesExploreAndAreThreadIndependent) {
  const PointMass env(Config());
  const LinearGaussianPolicy policy = Policy(Config().horizon, 0.0);
  PolicyRunOptions options;
  options.episodes = 7;
  options.actions = PolicyActions::kSampled;
  options.seed = 5;
  const StatusOr<PolicyRuns> one = RunPolicy(env, policy, &FinalX, options);
  options.num_threads = 3;
  const StatusOr<PolicyRuns> three = RunPolicy(env, policy, &FinalX, options);
  ASSERT_TRUE(one.ok() && three.ok());
  EXPECT_EQ(one->robustness, three->robustness);
  EXPECT_NE(one->trajectories[0].action(0), Eigen::Vector2d::Zero());
  EXPECT_NE(one->robustness[0], one->robustness[1]);
  // Mean episodes of the same seed take other actions (no feed-forward noise).
  options.actions = PolicyActions::kMean;
  const StatusOr<PolicyRuns> mean = RunPolicy(env, policy, &FinalX, options);
  ASSERT_TRUE(mean.ok());
  EXPECT_EQ(mean->trajectories[0].action(0), Eigen::Vector2d::Zero());
}

TEST(RunPolicyTest, NoRobustnessGivesTrajectoriesOnly) {
  const PointMass env(Config());
  const StatusOr<PolicyRuns> runs = RunPolicy(env, Policy(Config().horizon, 0), nullptr, {});
  ASSERT_TRUE(runs.ok());
  EXPECT_EQ(runs->trajectories.size(), 10u);
  EXPECT_TRUE(runs->robustness.empty());
}

TEST(RunPolicyTest, Errors) {
  const PointMass env(Config());
  const LinearGaussianPolicy policy = Policy(Config().horizon, 0);
  PolicyRunOptions options;
  options.episodes = 0;
  EXPECT_EQ(RunPolicy(env, policy, &FinalX, options).status().message(),
            "episodes must be in [1, 100000], got 0");
  options.episodes = 18446744073709551615u;
  EXPECT_EQ(RunPolicy(env, policy, &FinalX, options).status().message(),
            "episodes must be in [1, 100000], got 18446744073709551615");
  options.episodes = 4;
  EXPECT_EQ(RunPolicy(env, Policy(Config().horizon + 1, 0), &FinalX, options).status().message(),
            "environment horizon 12 != policy horizon 13");
  const RewardFn nan = [](const Trajectory&) { return std::nan(""); };
  EXPECT_EQ(RunPolicy(env, policy, nan, options).status().message(),
            "episode 0: robustness is NaN");
  const testing::ThrowingPointMass throwing(Config(), -1e9);
  EXPECT_EQ(RunPolicy(throwing, policy, &FinalX, options).status().message(),
            "episode 0: exception: simulator exploded");
  // -inf is a value of the semantics (rho_max = inf), kept as such.
  const RewardFn minus_inf = [](const Trajectory&) {
    return -std::numeric_limits<double>::infinity();
  };
  const StatusOr<PolicyRuns> inf = RunPolicy(env, policy, minus_inf, options);
  ASSERT_TRUE(inf.ok());
  EXPECT_EQ(inf->satisfied, 0u);
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct FakeField {
  const char* name;
  std::size_t size;
};

TEST(StateColumnsTest, NamesComponentsAsTheSpecLanguageDoes) {
  const FakeField fields[] = {{"p", 2}, {"speed", 1}, {"v", 2}};
  EXPECT_EQ(StateColumns(fields),
            (std::vector<std::string>{"p[0]", "p[1]", "speed", "v[0]", "v[1]"}));
}

TEST(TrajectoryCsvTest, HeaderThenShortestRoundTripRows) {
  Trajectory t(2, 1, 1);
  t.Reset(Eigen::Vector2d(0.1, -3));
  t.Append(Eigen::VectorXd::Zero(1), Eigen::Vector2d(1.0 / 3.0, 1e-300));
  const std::vector<std::string> columns = {"x", "y"};
  const StatusOr<std::string> text = TrajectoryCsv(t, columns);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, "x,y\n0.1,-3\n0.3333333333333333,1e-300\n");
  const std::vector<std::string> three = {"x", "y", "z"};
  EXPECT_EQ(TrajectoryCsv(t, three).status().message(),
            "3 column names for a state of 2 components");
  Trajectory bad(2, 1, 0);
  bad.Reset(Eigen::Vector2d(0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(TrajectoryCsv(bad, columns).status().message(),
            "state 0, column 2 (y) is inf; states must be finite");
}

TEST(WritePolicyRunsTest, OneCsvPerEpisodeAndTheRobustness) {
  const fs::path parent = fs::temp_directory_path() / "tltl_policy_run_test";
  fs::remove_all(parent);
  fs::create_directories(parent);
  const PointMass env(Config());
  PolicyRunOptions options;
  options.episodes = 2;
  const StatusOr<PolicyRuns> runs = RunPolicy(env, Policy(Config().horizon, 1), &FinalX, options);
  ASSERT_TRUE(runs.ok());
  const std::vector<std::string> columns = {"p[0]", "p[1]", "v[0]", "v[1]"};
  const fs::path dir = parent / "runs";
  ASSERT_TRUE(WritePolicyRuns(dir.string(), *runs, columns).ok());
  EXPECT_EQ(Read(dir / "episode_1.csv"), *TrajectoryCsv(runs->trajectories[1], columns));
  EXPECT_EQ(Read(dir / "robustness.csv"), fmt::format("episode,robustness\n0,{}\n1,{}\n",
                                                      runs->robustness[0], runs->robustness[1]));
  // Written again into the existing directory: fine. A missing parent: an error.
  EXPECT_TRUE(WritePolicyRuns(dir.string(), *runs, columns).ok());
  const Status missing = WritePolicyRuns((parent / "no" / "runs").string(), *runs, columns);
  EXPECT_EQ(
      missing.message().rfind("cannot create directory " + (parent / "no" / "runs").string(), 0),
      0u)
      << missing.message();
}

}  // namespace
}  // namespace tltl::rt
