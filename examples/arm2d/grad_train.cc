// tltl_arm2d_grad: learns task 1 or task 2 of the 2-D arm by gradient ascent on the smooth
// TLTL robustness through the arm model (backpropagation through time, Adam on the
// feed-forward terms k_t), or, with --method reps, by episodic REPS, and logs both the same
// way: environment steps, wall time, and the exact robustness of the mean policy on noisy
// runs. docs/gradient-learner.md explains the method and compares the two. `--help` lists
// the flags.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "examples/arm2d/arm2d.h"
#include "examples/arm2d/arm2d_gradient.h"
#include "examples/cli.h"
#include "examples/paths.h"
#include "runtime/output_file.h"
#include "runtime/policy_run.h"
#include "runtime/spec_reward.h"
#include "runtime/trainer.h"
#include "runtime/trajectory_csv.h"
#include "task1.hpp"
#include "task2.hpp"

namespace {

using tltl::examples::Arm2d;
using tltl::examples::Arm2dConfig;
using tltl::rt::LinearGaussianPolicy;

struct Args {
  int task = 1;
  std::string method = "bptt";
  std::size_t iterations = 0;  // 0: bptt 300 (task 1) / 1000 (task 2), reps 200
  std::uint64_t seed = 1;
  double beta = 0;      // 0: 50
  double beta_end = 0;  // 0: 10 x beta
  double lr = 0.1;
  std::size_t rollouts = 0;  // 0: the noise-free model
  std::size_t samples = 30;
  double epsilon = 0.5;
  unsigned threads = 1;
  std::size_t eval_every = 5;
  std::size_t eval_runs = 10;
  std::string csv;
  std::string paths;
  std::string trajectories;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "tltl_arm2d_grad: %s\n", message.c_str());
  return 1;
}

double Task1Smooth(const double* s, std::size_t n, double beta, double* grad, double* work) {
  return task1::phi1_smooth_grad(s, n, beta, grad, work);
}
double Task2Smooth(const double* s, std::size_t n, double beta, double* grad, double* work) {
  return task2::phi2_smooth_grad(s, n, beta, grad, work);
}
std::size_t Task1Work(std::size_t n) { return task1::phi1_grad_work_size(n); }
std::size_t Task2Work(std::size_t n) { return task2::phi2_grad_work_size(n); }

// One CSV row per evaluated iteration: the cumulative cost so far and the policy's score.
class Log {
 public:
  Log(std::ostream& csv, const Args& args, const Arm2d& arm, tltl::rt::RewardFn robustness)
      : csv_(csv), args_(args), arm_(arm), robustness_(std::move(robustness)) {
    csv_ << "method,task,iteration,env_steps,seconds,train_robustness,smooth_robustness,beta,"
            "eval_robustness,eval_satisfied\n";
  }

  // Records iteration `done` (completed iterations) and evaluates every eval_every-th.
  // Returns false (and keeps the error) when the evaluation fails.
  bool Record(std::size_t done, std::size_t steps, double seconds, double train, double smooth,
              double beta, const LinearGaussianPolicy& policy, bool last) {
    env_steps_ += steps;
    seconds_ += seconds;
    std::string eval = ",";
    if (done % args_.eval_every == 0 || last) {
      tltl::rt::PolicyRunOptions options;
      options.episodes = args_.eval_runs;
      options.seed = args_.seed;
      auto runs = tltl::rt::RunPolicy(arm_, policy, robustness_, options);
      if (!runs.ok()) {
        error_ = runs.status();
        return false;
      }
      eval = fmt::format("{},{}", runs->mean_robustness, runs->satisfied_fraction);
      fmt::print(stderr,
                 "{} {:4d}: {:9d} steps {:8.2f} s  train rho {:8.4f}  eval rho {:8.4f} ({:.0f}%)\n",
                 args_.method, done, env_steps_, seconds_, train, runs->mean_robustness,
                 100 * runs->satisfied_fraction);
      final_ = std::move(runs).value();
    }
    csv_ << fmt::format("{},{},{},{},{},{},{},{},{}\n", args_.method, args_.task, done, env_steps_,
                        seconds_, train, smooth, beta, eval);
    return true;
  }

  const tltl::rt::PolicyRuns& final_evaluation() const { return final_; }
  const tltl::rt::Status& error() const { return error_; }
  std::size_t env_steps() const { return env_steps_; }
  double seconds() const { return seconds_; }

 private:
  std::ostream& csv_;
  const Args& args_;
  const Arm2d& arm_;
  tltl::rt::RewardFn robustness_;
  std::size_t env_steps_ = 0;
  double seconds_ = 0;
  tltl::rt::PolicyRuns final_;
  tltl::rt::Status error_;
};

template <class Spec, class Fields>
int Run(const Args& args, const Fields& fields, tltl::rt::KernelFn kernel,
        const tltl::examples::SmoothObjective& smooth) {
  Arm2dConfig config;
  config.horizon = args.task == 1 ? 200 : 500;
  const Arm2d arm(config);
  const auto reward = tltl::rt::SpecReward<Spec>(arm);
  if (!reward.ok()) return Fail(reward.status().message());
  auto csv = tltl::rt::OutputFile::Open(args.csv);
  if (!csv.ok()) return Fail(csv.status().message());
  std::optional<tltl::rt::OutputFile> paths;
  if (!args.paths.empty()) {
    auto opened = tltl::rt::OutputFile::Open(args.paths);
    if (!opened.ok()) return Fail(opened.status().message());
    paths.emplace(std::move(*opened));
  }

  // The initial policy of tltl_arm2d_train: k_t = 0 (the arm at rest), Sigma_t = 0.16 I.
  auto policy = LinearGaussianPolicy::Create(config.horizon, arm.state_dim(), arm.action_dim(),
                                             Eigen::VectorXd::Zero(3),
                                             0.16 * Eigen::MatrixXd::Identity(3, 3));
  if (!policy.ok()) return Fail(policy.status().message());
  Log log(csv->stream(), args, arm, *reward);
  if (!log.Record(0, 0, 0, NAN, NAN, NAN, *policy, false)) return Fail(log.error().message());
  std::optional<LinearGaussianPolicy> learned;
  tltl::rt::Status status;

  if (args.method == "bptt") {
    tltl::examples::GradientLearnerOptions options;
    options.iterations = args.iterations;
    options.rollouts = args.rollouts;
    options.beta_start = args.beta > 0 ? args.beta : 50.0;
    options.beta_end = args.beta_end > 0 ? args.beta_end : 10 * options.beta_start;
    options.adam.learning_rate = args.lr;
    options.seed = args.seed;
    options.num_threads = args.threads;
    options.robustness = kernel;
    fmt::print(stderr,
               "BPTT + Adam: {} iterations x {} rollout(s), horizon {}, beta {} -> {}, lr {}\n",
               args.iterations, args.rollouts, config.horizon, options.beta_start, options.beta_end,
               args.lr);
    tltl::examples::GradientResult result = tltl::examples::TrainGradient(
        arm, std::move(*policy), smooth, options,
        [&](const tltl::examples::GradientIterationStats& s, const LinearGaussianPolicy& p) {
          return log.Record(s.iteration + 1, s.env_steps, s.seconds, s.robustness.value_or(NAN),
                            s.smooth_robustness, s.beta, p, s.iteration + 1 == args.iterations);
        });
    status = result.status;
    learned = std::move(result.policy);
  } else {
    tltl::rt::Objective objective;
    objective.reward = *reward;
    objective.robustness = *reward;
    tltl::rt::TrainerOptions options;
    options.iterations = args.iterations;
    options.num_samples = args.samples;
    options.seed = args.seed;
    options.num_threads = args.threads;
    options.reps.epsilon = args.epsilon;
    options.progress.mode = tltl::rt::ProgressMode::kOff;
    fmt::print(stderr, "episodic REPS: {} iterations x {} samples, horizon {}, epsilon {}\n",
               args.iterations, args.samples, config.horizon, args.epsilon);
    tltl::rt::TrainResult result =
        tltl::rt::Train(arm, std::move(*policy), objective, options,
                        [&](const tltl::rt::IterationStats& s, const LinearGaussianPolicy& p,
                            std::span<const tltl::rt::Rollout>) {
                          return log.Record(s.iteration + 1, args.samples * config.horizon,
                                            s.seconds, s.mean_robustness.value_or(NAN), NAN, NAN, p,
                                            s.iteration + 1 == args.iterations);
                        });
    status = result.status;
    learned = std::move(result.policy);
  }
  // The log of the iterations that ran is kept even when training failed.
  if (auto s = csv->Commit(); !s.ok()) return Fail(s.message());
  if (!status.ok()) return Fail(status.message());
  if (!log.error().ok()) return Fail(log.error().message());

  const tltl::rt::PolicyRuns& runs = log.final_evaluation();
  if (!args.trajectories.empty()) {
    const std::vector<std::string> columns = tltl::rt::StateColumns(fields);
    if (auto s = tltl::rt::WritePolicyRuns(args.trajectories, runs, columns); !s.ok()) {
      return Fail(s.message());
    }
  }
  if (paths) {
    const auto ee_offset = tltl::examples::FieldOffset(fields, "ee");
    if (!ee_offset) return Fail(fmt::format("spec {} has no field ee", Spec::name));
    const std::size_t ee[] = {*ee_offset, *ee_offset + 1};
    paths->stream() << tltl::examples::PathsText(runs, ee);
    if (auto s = paths->Commit(); !s.ok()) return Fail(s.message());
  }
  fmt::print(
      "task {} {}: {} environment steps, {:.2f} s; learned mean policy: robustness {:.4f} "
      "over {} noisy runs, {:.0f}% satisfy the task\n",
      args.task, args.method, log.env_steps(), log.seconds(), runs.mean_robustness, args.eval_runs,
      100 * runs.satisfied_fraction);
  fmt::print("log (CSV): {}\n", args.csv);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app(
      "Learns task 1 or 2 of the 2-D arm by gradient ascent on the smooth TLTL robustness "
      "(bptt) or by episodic REPS (reps), logging both by environment steps and wall time.",
      "tltl_arm2d_grad");
  app.add_option("--task", args.task, "the task, 1 or 2")->check(CLI::IsMember({1, 2}));
  app.add_option("--method", args.method, "the learner")
      ->check(CLI::IsMember({"bptt", "reps"}))
      ->capture_default_str();
  tltl::examples::AddIterations(app, &args.iterations)
      ->description("iterations (bptt: 300 for task 1, 1000 for task 2; reps: 200)");
  tltl::examples::AddSeed(app, &args.seed)->capture_default_str();
  app.add_option("--beta", args.beta, "bptt: the first soft-min/max sharpness (50)")
      ->check(tltl::examples::kPositive);
  app.add_option("--beta-end", args.beta_end, "bptt: the last sharpness (10 x --beta)")
      ->check(tltl::examples::kPositive);
  app.add_option("--lr", args.lr, "bptt: the Adam learning rate")
      ->check(tltl::examples::kPositive)
      ->capture_default_str();
  app.add_option("--rollouts", args.rollouts,
                 "bptt: noisy rollouts per gradient (0: one of the noise-free model)")
      ->check(CLI::Range(std::size_t{0}, tltl::rt::kMaxSamples))
      ->capture_default_str();
  tltl::examples::AddSamples(app, &args.samples)->capture_default_str();
  tltl::examples::AddEpsilon(app, &args.epsilon)->capture_default_str();
  tltl::examples::AddThreads(app, &args.threads)->capture_default_str();
  app.add_option("--eval-every", args.eval_every, "score the mean policy every N iterations")
      ->check(CLI::Range(std::size_t{1}, tltl::rt::kMaxIterations))
      ->capture_default_str();
  tltl::examples::AddEvalRuns(app, &args.eval_runs)->capture_default_str();
  tltl::examples::AddCsv(app, &args.csv)->description("log (CSV; arm2d_METHOD_taskN.csv)");
  tltl::examples::AddPaths(app, &args.paths);
  tltl::examples::AddTrajectories(app, &args.trajectories);
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }
  if (args.iterations == 0) {
    args.iterations = args.method == "reps" ? 200 : args.task == 1 ? 300 : 1000;
  }
  if (args.csv.empty()) args.csv = fmt::format("arm2d_{}_task{}.csv", args.method, args.task);
  if (args.task == 1) {
    return Run<task1::phi1_spec>(args, task1::fields, &task1::phi1_spec::robustness,
                                 {&Task1Smooth, &Task1Work});
  }
  return Run<task2::phi2_spec>(args, task2::fields, &task2::phi2_spec::robustness,
                               {&Task2Smooth, &Task2Work});
}
