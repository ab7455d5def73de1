// tltl_point_mass_demo: trains the 2-D point-mass reaching task with REPS and prints progress.
//
//   tltl_point_mass_demo [--iterations N] [--samples N] [--threads N] [--seed N]
//                        [--horizon N] [--epsilon X] [--step] [--csv FILE]
//
// Episodic REPS (default) maximises the terminal reward -|p_N - goal|; --step uses
// step-based REPS on the per-step reward -dt |p_t - goal| instead. Both log the robustness
// of "eventually within 0.1 of the goal".
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "runtime/point_mass.h"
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

template <class T>
bool ParseNumber(std::string_view text, T* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

bool ParseArgs(int argc, char** argv, Args* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--step") {
      args->step = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "missing value after %s\n", argv[i]);
      return false;
    }
    const std::string_view value = argv[++i];
    bool ok = false;
    if (flag == "--iterations") {
      ok = ParseNumber(value, &args->iterations);
    } else if (flag == "--samples") {
      ok = ParseNumber(value, &args->samples);
    } else if (flag == "--threads") {
      ok = ParseNumber(value, &args->threads);
    } else if (flag == "--seed") {
      ok = ParseNumber(value, &args->seed);
    } else if (flag == "--horizon") {
      ok = ParseNumber(value, &args->horizon);
    } else if (flag == "--epsilon") {
      ok = ParseNumber(value, &args->epsilon);
    } else if (flag == "--csv") {
      args->csv = std::string(value);
      ok = true;
    } else {
      std::fprintf(stderr, "unknown flag %s\n", argv[i - 1]);
      return false;
    }
    if (!ok) {
      std::fprintf(stderr, "bad value for %s: %s\n", argv[i - 1], argv[i]);
      return false;
    }
  }
  return true;
}

// Runs the mean policy (no exploration noise) once and returns its final distance to goal.
double MeanPolicyDistance(const PointMass& env, const LinearGaussianPolicy& policy) {
  tltl::rt::Rng rng(0);
  Eigen::VectorXd state(4), next(4), action(2);
  env.Reset(rng, state);
  for (std::size_t t = 0; t < env.horizon(); ++t) {
    policy.MeanAction(t, state, action);
    const tltl::rt::StepOutcome outcome = env.Step(state, action, rng, next);
    state.swap(next);
    if (outcome.done) break;
  }
  return (state.head<2>() - env.config().goal).norm();
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, &args)) return 2;

  PointMassConfig config;
  config.horizon = args.horizon;
  const PointMass env(config);
  auto policy =
      LinearGaussianPolicy::Create(env.horizon(), env.state_dim(), env.action_dim(),
                                   Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
  if (!policy.ok()) {
    std::fprintf(stderr, "error: %s\n", policy.status().message().c_str());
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
  std::ofstream csv;
  if (!args.csv.empty()) {
    csv.open(args.csv);
    if (!csv) {
      std::fprintf(stderr, "error: cannot write %s\n", args.csv.c_str());
      return 1;
    }
    options.csv = &csv;
  }

  std::cout << fmt::format("point mass: {} REPS, {} iterations x {} samples, horizon {}\n",
                           tltl::rt::RepsVariantName(options.variant), args.iterations,
                           args.samples, args.horizon);
  std::cout << fmt::format("mean policy before: distance to goal {:.4f}\n",
                           MeanPolicyDistance(env, *policy));
  const tltl::rt::TrainResult result =
      tltl::rt::Train(env, std::move(policy).value(), objective, options);
  if (!result.status.ok()) {
    std::fprintf(stderr, "error: %s\n", result.status.message().c_str());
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
