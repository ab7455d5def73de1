// tltl_arm2d_grad: learns task 1 or task 2 of the 2-D arm by gradient ascent on the smooth
// TLTL robustness through the arm model (backpropagation through time, Adam on the
// feed-forward terms k_t), or, with --method reps, by episodic REPS, and logs both the same
// way: environment steps, wall time, and the exact robustness of the mean policy on noisy
// runs. docs/gradient-learner.md explains the method and compares the two.
//
//   tltl_arm2d_grad [--task 1|2] [--method bptt|reps] [--iterations N] [--seed N]
//                   [--beta X] [--beta-end X] [--lr X] [--rollouts N]     (bptt)
//                   [--samples N] [--epsilon X]                           (reps)
//                   [--threads N] [--eval-every N] [--eval-runs N] [--csv FILE] [--paths FILE]
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "examples/arm2d/arm2d.h"
#include "examples/arm2d/arm2d_gradient.h"
#include "examples/arm2d/evaluate.h"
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
  int eval_runs = 10;
  std::string csv;
  std::string paths;
};

using tltl::examples::ParseNumber;

bool ParseArgs(int argc, char** argv, Args* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "tltl_arm2d_grad: missing value after %s\n", argv[i]);
      return false;
    }
    const std::string_view value = argv[++i];
    bool ok = true;
    if (flag == "--task") {
      ok = ParseNumber(value, &args->task) && (args->task == 1 || args->task == 2);
    } else if (flag == "--method") {
      args->method = std::string(value);
      ok = args->method == "bptt" || args->method == "reps";
    } else if (flag == "--iterations") {
      ok = ParseNumber(value, &args->iterations) && args->iterations > 0;
    } else if (flag == "--seed") {
      ok = ParseNumber(value, &args->seed);
    } else if (flag == "--beta") {
      ok = ParseNumber(value, &args->beta) && args->beta > 0;
    } else if (flag == "--beta-end") {
      ok = ParseNumber(value, &args->beta_end) && args->beta_end > 0;
    } else if (flag == "--lr") {
      ok = ParseNumber(value, &args->lr) && args->lr > 0;
    } else if (flag == "--rollouts") {
      ok = ParseNumber(value, &args->rollouts);
    } else if (flag == "--samples") {
      ok = ParseNumber(value, &args->samples) && args->samples >= 2;
    } else if (flag == "--epsilon") {
      ok = ParseNumber(value, &args->epsilon) && args->epsilon > 0;
    } else if (flag == "--threads") {
      ok = ParseNumber(value, &args->threads);
    } else if (flag == "--eval-every") {
      ok = ParseNumber(value, &args->eval_every) && args->eval_every > 0;
    } else if (flag == "--eval-runs") {
      ok = ParseNumber(value, &args->eval_runs) && args->eval_runs > 0;
    } else if (flag == "--csv") {
      args->csv = std::string(value);
    } else if (flag == "--paths") {
      args->paths = std::string(value);
    } else {
      std::fprintf(stderr, "tltl_arm2d_grad: unknown flag %s\n", argv[i - 1]);
      return false;
    }
    if (!ok) {
      std::fprintf(stderr, "tltl_arm2d_grad: bad value for %s: %s\n", argv[i - 1], argv[i]);
      return false;
    }
  }
  if (args->iterations == 0) {
    args->iterations = args->method == "reps" ? 200 : args->task == 1 ? 300 : 1000;
  }
  if (args->csv.empty()) args->csv = fmt::format("arm2d_{}_task{}.csv", args->method, args->task);
  return true;
}

double Task1(const double* s, std::size_t n) { return task1::phi1(s, n); }
double Task2(const double* s, std::size_t n) { return task2::phi2(s, n); }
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
  Log(std::ostream& csv, const Args& args, const Arm2d& arm, tltl::rt::KernelFn kernel)
      : csv_(csv), args_(args), arm_(arm), kernel_(kernel) {
    csv_ << "method,task,iteration,env_steps,seconds,train_robustness,smooth_robustness,beta,"
            "eval_robustness,eval_satisfied\n";
  }

  // Records iteration `done` (completed iterations) and evaluates every eval_every-th.
  void Record(std::size_t done, std::size_t steps, double seconds, double train, double smooth,
              double beta, const LinearGaussianPolicy& policy, bool last) {
    env_steps_ += steps;
    seconds_ += seconds;
    std::string eval = ",";
    if (done % args_.eval_every == 0 || last) {
      const auto e =
          tltl::examples::EvaluateMeanPolicy(arm_, policy, kernel_, args_.seed, args_.eval_runs);
      eval = fmt::format("{},{}", e.mean_robustness, e.satisfied_fraction);
      final_ = e;
      fmt::print(stderr,
                 "{} {:4d}: {:9d} steps {:8.2f} s  train rho {:8.4f}  eval rho {:8.4f} ({:.0f}%)\n",
                 args_.method, done, env_steps_, seconds_, train, e.mean_robustness,
                 100 * e.satisfied_fraction);
    }
    csv_ << fmt::format("{},{},{},{},{},{},{},{},{}\n", args_.method, args_.task, done, env_steps_,
                        seconds_, train, smooth, beta, eval);
  }

  const tltl::examples::Evaluation& final_evaluation() const { return final_; }
  std::size_t env_steps() const { return env_steps_; }
  double seconds() const { return seconds_; }

 private:
  std::ostream& csv_;
  const Args& args_;
  const Arm2d& arm_;
  tltl::rt::KernelFn kernel_;
  std::size_t env_steps_ = 0;
  double seconds_ = 0;
  tltl::examples::Evaluation final_;
};

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, &args)) return 2;
  Arm2dConfig config;
  config.horizon = args.task == 1 ? 200 : 500;
  const Arm2d arm(config);
  const tltl::rt::KernelFn kernel = args.task == 1 ? &Task1 : &Task2;

  // The initial policy of tltl_arm2d_train: k_t = 0 (the arm at rest), Sigma_t = 0.16 I.
  auto policy = LinearGaussianPolicy::Create(config.horizon, arm.state_dim(), arm.action_dim(),
                                             Eigen::VectorXd::Zero(3),
                                             0.16 * Eigen::MatrixXd::Identity(3, 3));
  if (!policy.ok()) {
    std::fprintf(stderr, "tltl_arm2d_grad: %s\n", policy.status().message().c_str());
    return 1;
  }
  std::ofstream csv(args.csv);
  if (!csv) {
    std::fprintf(stderr, "tltl_arm2d_grad: cannot write %s\n", args.csv.c_str());
    return 1;
  }
  Log log(csv, args, arm, kernel);
  log.Record(0, 0, 0, NAN, NAN, NAN, *policy, false);
  const LinearGaussianPolicy* learned = nullptr;
  tltl::examples::GradientResult grad_result{tltl::rt::Status::Ok(), *policy, {}};
  tltl::rt::TrainResult reps_result{tltl::rt::Status::Ok(), *policy, {}};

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
    const tltl::examples::SmoothObjective objective =
        args.task == 1 ? tltl::examples::SmoothObjective{&Task1Smooth, &Task1Work}
                       : tltl::examples::SmoothObjective{&Task2Smooth, &Task2Work};
    fmt::print(stderr,
               "BPTT + Adam: {} iterations x {} rollout(s), horizon {}, beta {} -> {}, lr {}\n",
               args.iterations, args.rollouts, config.horizon, options.beta_start, options.beta_end,
               args.lr);
    grad_result = tltl::examples::TrainGradient(
        arm, std::move(*policy), objective, options,
        [&](const tltl::examples::GradientIterationStats& s, const LinearGaussianPolicy& p) {
          log.Record(s.iteration + 1, s.env_steps, s.seconds, s.robustness.value_or(NAN),
                     s.smooth_robustness, s.beta, p, s.iteration + 1 == args.iterations);
          return true;
        });
    if (!grad_result.status.ok()) {
      std::fprintf(stderr, "tltl_arm2d_grad: %s\n", grad_result.status.message().c_str());
      return 1;
    }
    learned = &grad_result.policy;
  } else {
    tltl::rt::Objective objective;
    objective.reward = tltl::rt::KernelReward(kernel);
    objective.robustness = objective.reward;
    tltl::rt::TrainerOptions options;
    options.iterations = args.iterations;
    options.num_samples = args.samples;
    options.seed = args.seed;
    options.num_threads = args.threads;
    options.reps.epsilon = args.epsilon;
    options.progress.mode = tltl::rt::ProgressMode::kOff;
    fmt::print(stderr, "episodic REPS: {} iterations x {} samples, horizon {}, epsilon {}\n",
               args.iterations, args.samples, config.horizon, args.epsilon);
    reps_result =
        tltl::rt::Train(arm, std::move(*policy), objective, options,
                        [&](const tltl::rt::IterationStats& s, const LinearGaussianPolicy& p,
                            std::span<const tltl::rt::Rollout>) {
                          log.Record(s.iteration + 1, args.samples * config.horizon, s.seconds,
                                     s.mean_robustness.value_or(NAN), NAN, NAN, p,
                                     s.iteration + 1 == args.iterations);
                          return true;
                        });
    if (!reps_result.status.ok()) {
      std::fprintf(stderr, "tltl_arm2d_grad: %s\n", reps_result.status.message().c_str());
      return 1;
    }
    learned = &reps_result.policy;
  }

  if (!args.paths.empty()) {
    std::ofstream paths(args.paths);
    tltl::examples::EvaluateMeanPolicy(arm, *learned, kernel, args.seed, args.eval_runs, &paths);
  }
  const auto& e = log.final_evaluation();
  fmt::print(
      "task {} {}: {} environment steps, {:.2f} s; learned mean policy: robustness {:.4f} "
      "over {} noisy runs, {:.0f}% satisfy the task\n",
      args.task, args.method, log.env_steps(), log.seconds(), e.mean_robustness, args.eval_runs,
      100 * e.satisfied_fraction);
  fmt::print("log (CSV): {}\n", args.csv);
  return 0;
}
