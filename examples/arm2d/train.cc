// tltl_arm2d_train: learns task 1 or task 2 of the paper's 2-D arm experiments with episodic
// REPS on the TLTL robustness, compiled from examples/arm2d/task1.tltl / task2.tltl at build
// time. Prints the learning progress, writes a CSV log, and evaluates the learned policy.
//
//   tltl_arm2d_train [--task 1|2] [--iterations N] [--samples N] [--threads N] [--seed N]
//                    [--epsilon X] [--csv FILE] [--paths FILE]
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "examples/arm2d/arm2d.h"
#include "examples/parse_number.h"
#include "runtime/trainer.h"
#include "task1.hpp"
#include "task2.hpp"

namespace {

using tltl::examples::Arm2d;
using tltl::examples::Arm2dConfig;
using tltl::rt::LinearGaussianPolicy;

struct Args {
  int task = 1;
  std::size_t iterations = 100;
  std::size_t samples = 30;
  unsigned threads = 2;
  std::uint64_t seed = 1;
  double epsilon = 0.5;
  std::string csv = "arm2d_task1.csv";
  std::string paths;
};

using tltl::examples::ParseNumber;

bool ParseArgs(int argc, char** argv, Args* args) {
  bool csv_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "tltl_arm2d_train: missing value after %s\n", argv[i]);
      return false;
    }
    const std::string_view value = argv[++i];
    bool ok = true;
    if (flag == "--task") {
      ok = ParseNumber(value, &args->task) && (args->task == 1 || args->task == 2);
    } else if (flag == "--iterations") {
      ok = ParseNumber(value, &args->iterations) && args->iterations > 0;
    } else if (flag == "--samples") {
      ok = ParseNumber(value, &args->samples) && args->samples >= 2;
    } else if (flag == "--threads") {
      ok = ParseNumber(value, &args->threads);
    } else if (flag == "--seed") {
      ok = ParseNumber(value, &args->seed);
    } else if (flag == "--epsilon") {
      ok = ParseNumber(value, &args->epsilon) && args->epsilon > 0;
    } else if (flag == "--csv") {
      args->csv = std::string(value);
      csv_given = true;
    } else if (flag == "--paths") {
      args->paths = std::string(value);
    } else {
      std::fprintf(stderr, "tltl_arm2d_train: unknown flag %s\n", argv[i - 1]);
      return false;
    }
    if (!ok) {
      std::fprintf(stderr, "tltl_arm2d_train: bad value for %s: %s\n", argv[i - 1], argv[i]);
      return false;
    }
  }
  if (!csv_given) args->csv = fmt::format("arm2d_task{}.csv", args->task);
  return true;
}

double Task1(const double* s, std::size_t n) { return task1::phi1(s, n); }
double Task2(const double* s, std::size_t n) { return task2::phi2(s, n); }

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, &args)) return 2;
  Arm2dConfig config;
  config.horizon = args.task == 1 ? 200 : 500;
  const Arm2d arm(config);
  tltl::rt::KernelFn kernel = args.task == 1 ? &Task1 : &Task2;

  // k_t = 0 (the arm at rest), exploration of 0.4 rad/s per joint and step.
  auto policy = LinearGaussianPolicy::Create(config.horizon, arm.state_dim(), arm.action_dim(),
                                             Eigen::VectorXd::Zero(3),
                                             0.16 * Eigen::MatrixXd::Identity(3, 3));
  if (!policy.ok()) {
    std::fprintf(stderr, "tltl_arm2d_train: %s\n", policy.status().message().c_str());
    return 1;
  }
  std::ofstream csv(args.csv);
  if (!csv) {
    std::fprintf(stderr, "tltl_arm2d_train: cannot write %s\n", args.csv.c_str());
    return 1;
  }
  tltl::rt::Objective objective;
  objective.reward = tltl::rt::KernelReward(kernel);
  objective.robustness = objective.reward;
  tltl::rt::TrainerOptions options;
  options.iterations = args.iterations;
  options.num_samples = args.samples;
  options.seed = args.seed;
  options.num_threads = args.threads;
  options.reps.epsilon = args.epsilon;
  options.csv = &csv;
  fmt::print(stderr, "task {}: {} = {}\n", args.task, args.task == 1 ? "phi1" : "phi2",
             args.task == 1 ? task1::phi1_spec::source : task2::phi2_spec::source);
  fmt::print(stderr, "episodic REPS: {} iterations x {} samples, horizon {}, epsilon {}\n",
             args.iterations, args.samples, config.horizon, args.epsilon);
  tltl::rt::TrainResult result = tltl::rt::Train(arm, std::move(*policy), objective, options);
  if (!result.status.ok()) {
    std::fprintf(stderr, "tltl_arm2d_train: %s\n", result.status.message().c_str());
    return 1;
  }

  // Evaluate the learned mean policy (the command noise stays on): 10 rollouts.
  std::ofstream paths;
  if (!args.paths.empty()) paths.open(args.paths);
  int satisfied = 0;
  double total = 0;
  const int runs = 10;
  for (int r = 0; r < runs; ++r) {
    tltl::rt::Rng rng = tltl::rt::Rng::ForSample(args.seed, 1000000, static_cast<unsigned>(r));
    std::vector<double> states((config.horizon + 1) * 8);
    Eigen::Map<Eigen::VectorXd> s0(states.data(), 8);
    arm.Reset(rng, s0);
    Eigen::VectorXd action(3);
    for (std::size_t t = 0; t < config.horizon; ++t) {
      Eigen::Map<const Eigen::VectorXd> s(states.data() + t * 8, 8);
      Eigen::Map<Eigen::VectorXd> next(states.data() + (t + 1) * 8, 8);
      result.policy.MeanAction(t, s, action);
      arm.Step(s, action, rng, next);
    }
    double rho = kernel(states.data(), config.horizon + 1);
    total += rho;
    satisfied += rho > 0;
    if (paths) {
      for (std::size_t t = 0; t <= config.horizon; ++t) {
        paths << r << ' ' << states[t * 8 + 6] << ' ' << states[t * 8 + 7] << '\n';
      }
      paths << "\n\n";
    }
  }
  const auto& last = result.history.back();
  fmt::print("task {}: final iteration mean robustness {:.4f}, satisfied {:.0f}%\n", args.task,
             last.mean_robustness.value_or(0), 100 * last.satisfied_fraction.value_or(0));
  fmt::print("learned mean policy: mean robustness {:.4f} over {} runs, {}/{} satisfy the task\n",
             total / runs, runs, satisfied, runs);
  fmt::print("learning curve (CSV): {}\n", args.csv);
  if (paths) fmt::print("end-effector paths: {}\n", args.paths);
  return 0;
}
