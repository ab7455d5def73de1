// tltl_arm2d_train: learns task 1 or task 2 of the paper's 2-D arm experiments with episodic
// REPS on the TLTL robustness, compiled from examples/arm2d/task1.tltl / task2.tltl at build
// time. Prints the learning progress, writes a CSV log, and scores the learned mean policy
// (optionally writing its episodes as CSV files for `tltlc eval`). `--help` lists the flags.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "examples/arm2d/arm2d.h"
#include "examples/arm2d/exploration.h"
#include "examples/cli.h"
#include "examples/paths.h"
#include "runtime/output_file.h"
#include "runtime/policy_run.h"
#include "runtime/spec_reward.h"
#include "runtime/trainer.h"
#include "runtime/trajectory_csv.h"
#include "task1.hpp"
#include "task2.hpp"
#include "task2_literal.hpp"

namespace {

using tltl::examples::Arm2d;
using tltl::examples::Arm2dConfig;

struct Args {
  int task = 1;
  bool literal = false;
  std::size_t iterations = 100;
  std::size_t samples = 30;
  unsigned threads = 2;
  std::uint64_t seed = 1;
  double epsilon = 0.5;
  std::size_t eval_runs = 10;
  std::string csv;
  std::string paths;
  std::string trajectories;
  tltl::examples::Exploration exploration;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "tltl_arm2d_train: %s\n", message.c_str());
  return 1;
}

template <class Spec, class Fields>
int Run(const Args& args, const Fields& fields) {
  Arm2dConfig config;
  config.horizon = args.task == 1 ? 200 : 500;
  const Arm2d arm(config);
  const auto reward = tltl::rt::SpecReward<Spec>(arm);
  if (!reward.ok()) return Fail(reward.status().message());

  // Every output asked for is created up front (a bad path fails before training).
  auto csv = tltl::rt::OutputFile::Open(args.csv);
  if (!csv.ok()) return Fail(csv.status().message());
  std::optional<tltl::rt::OutputFile> paths;
  if (!args.paths.empty()) {
    auto opened = tltl::rt::OutputFile::Open(args.paths);
    if (!opened.ok()) return Fail(opened.status().message());
    paths.emplace(std::move(*opened));
  }

  // k_t = 0 (the arm at rest), exploration of 0.4 rad/s per joint and step.
  auto policy = tltl::examples::ArmPolicy(config.horizon, arm.state_dim(), args.exploration);
  if (!policy.ok()) return Fail(policy.status().message());
  tltl::rt::Objective objective;
  objective.reward = *reward;
  objective.robustness = *reward;
  tltl::rt::TrainerOptions options;
  options.iterations = args.iterations;
  options.num_samples = args.samples;
  options.seed = args.seed;
  options.num_threads = args.threads;
  options.reps.epsilon = args.epsilon;
  options.reps.covariance_floor = args.exploration.covariance_floor;
  options.csv = &csv->stream();
  fmt::print(stderr, "task {}: {} = {}\n", args.task, Spec::name, Spec::source);
  fmt::print(stderr,
             "episodic REPS: {} iterations x {} samples, horizon {}, epsilon {}, noise knots "
             "every {} steps, covariance floor {:g}, gain {:g}\n",
             args.iterations, args.samples, config.horizon, args.epsilon,
             args.exploration.noise_knots, args.exploration.covariance_floor,
             args.exploration.gain);
  tltl::rt::TrainResult result = tltl::rt::Train(arm, std::move(*policy), objective, options);
  // The log of the iterations that ran is kept even when training failed.
  if (auto s = csv->Commit(); !s.ok()) return Fail(s.message());
  if (!result.status.ok()) return Fail(result.status.message());

  // Score the learned mean policy (the command noise stays on).
  tltl::rt::PolicyRunOptions run_options;
  run_options.episodes = args.eval_runs;
  run_options.seed = args.seed;
  run_options.num_threads = args.threads;
  const auto runs = tltl::rt::RunPolicy(arm, result.policy, *reward, run_options);
  if (!runs.ok()) return Fail(runs.status().message());
  if (!args.trajectories.empty()) {
    const std::vector<std::string> columns = tltl::rt::StateColumns(fields);
    if (auto s = tltl::rt::WritePolicyRuns(args.trajectories, *runs, columns); !s.ok()) {
      return Fail(s.message());
    }
  }
  if (paths) {
    const auto ee_offset = tltl::examples::FieldOffset(fields, "ee");
    if (!ee_offset) return Fail(fmt::format("spec {} has no field ee", Spec::name));
    const std::size_t ee[] = {*ee_offset, *ee_offset + 1};
    paths->stream() << tltl::examples::PathsText(*runs, ee);
    if (auto s = paths->Commit(); !s.ok()) return Fail(s.message());
  }

  const auto& last = result.history.back();
  fmt::print("task {}: final iteration mean robustness {:.4f}, satisfied {:.0f}%\n", args.task,
             last.mean_robustness.value_or(0), 100 * last.satisfied_fraction.value_or(0));
  fmt::print("learned mean policy: mean robustness {:.4f} over {} runs, {}/{} satisfy the task\n",
             runs->mean_robustness, args.eval_runs, runs->satisfied, args.eval_runs);
  fmt::print("learning curve (CSV): {}\n", args.csv);
  if (paths) fmt::print("end-effector paths: {}\n", args.paths);
  if (!args.trajectories.empty()) {
    fmt::print("episodes (CSV for tltlc eval): {}/episode_*.csv\n", args.trajectories);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app("Learns task 1 or 2 of the 2-D arm with episodic REPS on the TLTL robustness.",
               "tltl_arm2d_train");
  app.add_option("--task", args.task, "the task, 1 or 2")->check(CLI::IsMember({1, 2}));
  app.add_flag("--literal", args.literal,
               "task 2: train on task2_literal.tltl (the paper's equation as written)");
  tltl::examples::AddIterations(app, &args.iterations)->capture_default_str();
  tltl::examples::AddSamples(app, &args.samples)->capture_default_str();
  tltl::examples::AddThreads(app, &args.threads)->capture_default_str();
  tltl::examples::AddSeed(app, &args.seed)->capture_default_str();
  tltl::examples::AddEpsilon(app, &args.epsilon)->capture_default_str();
  tltl::examples::AddEvalRuns(app, &args.eval_runs)->capture_default_str();
  tltl::examples::AddCsv(app, &args.csv)->description("training log (CSV; arm2d_taskN.csv)");
  tltl::examples::AddPaths(app, &args.paths);
  tltl::examples::AddTrajectories(app, &args.trajectories);
  tltl::examples::AddExplorationFlags(app, &args.exploration);
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }
  if (args.csv.empty()) args.csv = fmt::format("arm2d_task{}.csv", args.task);
  if (args.literal && args.task != 2) {
    std::fprintf(stderr, "tltl_arm2d_train: --literal needs --task 2\n");
    return 2;
  }
  if (args.task == 1) return Run<task1::phi1_spec>(args, task1::fields);
  return args.literal ? Run<task2_literal::phi2_spec>(args, task2_literal::fields)
                      : Run<task2::phi2_spec>(args, task2::fields);
}
