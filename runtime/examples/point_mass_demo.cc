// tltl_point_mass_demo: trains the 2-D point-mass reaching task with REPS and prints progress.
//
// Episodic REPS (default) maximises the terminal reward -|p_N - goal|; --step uses
// step-based REPS on the per-step reward -dt |p_t - goal| instead. Both log the robustness
// of "eventually within 0.1 of the goal". `--help` lists the flags.
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "examples/cli.h"
#include "runtime/output_file.h"
#include "runtime/point_mass.h"
#include "runtime/policy_run.h"
#include "runtime/trainer.h"

namespace {

using tltl::rt::LinearGaussianPolicy;
using tltl::rt::PointMass;
using tltl::rt::PointMassConfig;

struct Args {
  std::size_t iterations = 100;
  std::size_t samples = 30;
  unsigned threads = 2;
  std::uint64_t seed = 1;
  std::size_t horizon = 50;
  double epsilon = 0.5;
  bool step = false;
  std::string csv;
};

// The distance to the goal where one run of the mean policy ends (the runtime's RunPolicy;
// the process noise stays on), or NaN when the run fails.
double MeanPolicyDistance(const PointMass& env, const LinearGaussianPolicy& policy) {
  tltl::rt::PolicyRunOptions options;
  options.episodes = 1;
  const Eigen::Vector2d goal = env.config().goal;
  const auto runs = tltl::rt::RunPolicy(
      env, policy,
      [goal](const tltl::rt::Trajectory& t) {
        return (t.state(t.num_states() - 1).head<2>() - goal).norm();
      },
      options);
  return runs.ok() ? runs->robustness[0] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app("Trains the 2-D point-mass reaching task with episodic or step-based REPS.",
               "tltl_point_mass_demo");
  tltl::examples::AddIterations(app, &args.iterations)->capture_default_str();
  tltl::examples::AddSamples(app, &args.samples)->capture_default_str();
  tltl::examples::AddThreads(app, &args.threads)->capture_default_str();
  tltl::examples::AddSeed(app, &args.seed)->capture_default_str();
  app.add_option("--horizon", args.horizon, "time steps per episode")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}))
      ->capture_default_str();
  tltl::examples::AddEpsilon(app, &args.epsilon)->capture_default_str();
  app.add_flag("--step", args.step, "step-based REPS on the per-step reward");
  tltl::examples::AddCsv(app, &args.csv);
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }

  PointMassConfig config;
  config.horizon = args.horizon;
  const PointMass env(config);
  auto policy =
      LinearGaussianPolicy::Create(env.horizon(), env.state_dim(), env.action_dim(),
                                   Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
  if (!policy.ok()) {
    std::fprintf(stderr, "tltl_point_mass_demo: %s\n", policy.status().message().c_str());
    return 1;
  }

  tltl::rt::Objective objective;
  if (args.step) {
    objective.use_step_rewards = true;
  } else {
    objective.reward = tltl::rt::PointMassTerminalReward(config.goal);
  }
  objective.robustness = tltl::rt::PointMassReachRobustness(config.goal, 0.1);

  tltl::rt::TrainerOptions options;
  options.iterations = args.iterations;
  options.num_samples = args.samples;
  options.num_threads = args.threads;
  options.seed = args.seed;
  options.reps.epsilon = args.epsilon;
  options.variant =
      args.step ? tltl::rt::RepsVariant::kStepBased : tltl::rt::RepsVariant::kEpisodic;
  std::optional<tltl::rt::OutputFile> csv;
  if (!args.csv.empty()) {
    auto opened = tltl::rt::OutputFile::Open(args.csv);
    if (!opened.ok()) {
      std::fprintf(stderr, "tltl_point_mass_demo: %s\n", opened.status().message().c_str());
      return 1;
    }
    csv.emplace(std::move(*opened));
    options.csv = &csv->stream();
  }

  std::cout << fmt::format("point mass: {} REPS, {} iterations x {} samples, horizon {}\n",
                           tltl::rt::RepsVariantName(options.variant), args.iterations,
                           args.samples, args.horizon);
  std::cout << fmt::format("mean policy before: distance to goal {:.4f}\n",
                           MeanPolicyDistance(env, *policy));
  const tltl::rt::TrainResult result =
      tltl::rt::Train(env, std::move(policy).value(), objective, options);
  if (csv) {
    if (tltl::rt::Status s = csv->Commit(); !s.ok()) {
      std::fprintf(stderr, "tltl_point_mass_demo: %s\n", s.message().c_str());
      return 1;
    }
  }
  if (!result.status.ok()) {
    std::fprintf(stderr, "tltl_point_mass_demo: %s\n", result.status.message().c_str());
    return 1;
  }
  if (result.history.empty()) return 0;
  const tltl::rt::IterationStats& last = result.history.back();
  std::cout << fmt::format(
      "last iteration: mean return {:.4f}, robustness {:.4f}, satisfied {:.0f}%\n",
      last.returns.mean, last.mean_robustness.value_or(0.0),
      100.0 * last.satisfied_fraction.value_or(0.0));
  std::cout << fmt::format("mean policy after: distance to goal {:.4f}\n",
                           MeanPolicyDistance(env, result.policy));
  return 0;
}
