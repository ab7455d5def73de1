// tltl_toast_train: learns the paper's toast-placing task (a simulated Baxter arm) with
// episodic REPS, on the TLTL robustness of examples/toast/toast.tltl (compiled at build time)
// or on the paper's comparison reward, eq. (16). Both are judged by the TLTL robustness:
// after training, 10 runs of the learned mean policy succeed when their robustness is > 0.
//
//   tltl_toast_train [--reward tltl|paper] [--iterations N] [--samples N] [--threads N]
//                    [--seed N] [--epsilon X] [--floor X] [--explore-joint X]
//                    [--explore-gripper X] [--gripper relative|absolute] [--gripper-drift X]
//                    [--c1 X] [--c2 X] [--c3 X] [--csv FILE] [--paths FILE]
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "examples/parse_number.h"
#include "examples/toast/toast.h"
#include "runtime/trainer.h"
#include "toast.hpp"

namespace {

using tltl::examples::kEe;
using tltl::examples::kGrip;
using tltl::examples::PaperRewardOptions;
using tltl::examples::Toast;
using tltl::examples::ToastConfig;

struct Args {
  std::string reward = "tltl";
  std::size_t iterations = 80;
  std::size_t samples = 10;
  unsigned threads = 2;
  std::uint64_t seed = 1;
  double epsilon = 0.5;
  double floor = 1e-2;
  tltl::examples::ToastPolicyOptions explore;
  PaperRewardOptions paper;
  std::string csv;
  std::string paths;
};

using tltl::examples::ParseNumber;

using tltl::examples::ParseFinite;

constexpr const char* kUsage =
    "usage: tltl_toast_train [--reward tltl|paper] [--iterations N (80)] [--samples N (10)]\n"
    "         [--threads N (2)] [--seed N (1)] [--epsilon X (0.5)] [--floor X (0.01)]\n"
    "         [--explore-joint X (0.3)] [--explore-gripper X (10)] [--gripper relative|absolute]\n"
    "         [--gripper-drift X (10)] [--c1 X (1)] [--c2 X (0.2)] [--c3 X (0.01)]\n"
    "         [--csv FILE (toast_<reward>.csv)] [--paths FILE]\n";

bool ParseArgs(int argc, char** argv, Args* args) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "tltl_toast_train: missing value after %s\n", argv[i]);
      return false;
    }
    const std::string_view value = argv[++i];
    bool ok = true;
    if (flag == "--reward") {
      args->reward = std::string(value);
      ok = value == "tltl" || value == "paper";
    } else if (flag == "--iterations") {
      ok = ParseNumber(value, &args->iterations) && args->iterations > 0;
    } else if (flag == "--samples") {
      ok = ParseNumber(value, &args->samples) && args->samples >= 2;
    } else if (flag == "--threads") {
      ok = ParseNumber(value, &args->threads);
    } else if (flag == "--seed") {
      ok = ParseNumber(value, &args->seed);
    } else if (flag == "--epsilon") {
      ok = ParseFinite(value, &args->epsilon) && args->epsilon > 0;
    } else if (flag == "--floor") {
      ok = ParseFinite(value, &args->floor) && args->floor > 0;
    } else if (flag == "--explore-joint") {
      ok = ParseFinite(value, &args->explore.joint) && args->explore.joint > 0;
    } else if (flag == "--explore-gripper") {
      ok = ParseFinite(value, &args->explore.gripper) && args->explore.gripper > 0;
    } else if (flag == "--gripper") {
      args->explore.relative_gripper = value == "relative";
      ok = value == "relative" || value == "absolute";
    } else if (flag == "--gripper-drift") {
      ok = ParseFinite(value, &args->explore.gripper_mean);
    } else if (flag == "--c1") {
      ok = ParseFinite(value, &args->paper.c1) && args->paper.c1 >= 0;
    } else if (flag == "--c2") {
      ok = ParseFinite(value, &args->paper.c2) && args->paper.c2 >= 0;
    } else if (flag == "--c3") {
      ok = ParseFinite(value, &args->paper.c3) && args->paper.c3 >= 0;
    } else if (flag == "--csv") {
      args->csv = std::string(value);
    } else if (flag == "--paths") {
      args->paths = std::string(value);
    } else {
      std::fprintf(stderr, "tltl_toast_train: unknown flag %s\n%s", argv[i - 1], kUsage);
      return false;
    }
    if (!ok) {
      std::fprintf(stderr, "tltl_toast_train: bad value for %s: %s\n", argv[i - 1], argv[i]);
      return false;
    }
  }
  if (args->csv.empty()) args->csv = fmt::format("toast_{}.csv", args->reward);
  return true;
}

double Phi(const double* s, std::size_t n) { return toast::phi(s, n); }

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, &args)) return 2;
  const ToastConfig config;
  const Toast arm(config);
  auto policy = tltl::examples::InitialToastPolicy(config, args.explore);
  if (!policy.ok()) {
    std::fprintf(stderr, "tltl_toast_train: %s\n", policy.status().message().c_str());
    return 1;
  }
  std::ofstream csv(args.csv);
  if (!csv) {
    std::fprintf(stderr, "tltl_toast_train: cannot write %s\n", args.csv.c_str());
    return 1;
  }
  tltl::rt::Objective objective;
  objective.robustness = tltl::rt::KernelReward(&Phi);
  if (args.reward == "tltl") {
    objective.reward = objective.robustness;
  } else {
    objective.reward = [scene = config.scene, options = args.paper,
                        horizon = config.horizon](const tltl::rt::Trajectory& trajectory) {
      return tltl::examples::PaperReturn(scene, options, horizon, trajectory);
    };
  }
  tltl::rt::TrainerOptions options;
  options.iterations = args.iterations;
  options.num_samples = args.samples;
  options.seed = args.seed;
  options.num_threads = args.threads;
  options.reps.epsilon = args.epsilon;
  options.reps.covariance_floor = args.floor;
  options.csv = &csv;
  fmt::print(stderr, "toast: phi = {}\n", toast::phi_spec::source);
  if (args.reward == "tltl") {
    fmt::print(stderr, "reward: the TLTL robustness of phi\n");
  } else {
    fmt::print(stderr, "reward: eq. (16) with c1 = {}, c2 = {}, c3 = {} (scored by phi)\n",
               args.paper.c1, args.paper.c2, args.paper.c3);
  }
  fmt::print(stderr, "episodic REPS: {} iterations x {} samples, horizon {}, epsilon {}\n",
             args.iterations, args.samples, config.horizon, args.epsilon);
  tltl::rt::TrainResult result = tltl::rt::Train(arm, std::move(*policy), objective, options);
  if (!result.status.ok()) {
    std::fprintf(stderr, "tltl_toast_train: %s\n", result.status.message().c_str());
    return 1;
  }

  // Evaluate the learned mean policy (the command noise stays on): 10 runs.
  std::ofstream paths;
  if (!args.paths.empty()) {
    paths.open(args.paths);
    if (!paths) {
      std::fprintf(stderr, "tltl_toast_train: cannot write %s\n", args.paths.c_str());
      return 1;
    }
  }
  int satisfied = 0, collisions = 0;
  double total = 0;
  const int runs = 10;
  for (int r = 0; r < runs; ++r) {
    tltl::rt::Rng rng = tltl::rt::Rng::ForSample(args.seed, 1000000, static_cast<unsigned>(r));
    const tltl::rt::Trajectory trajectory = tltl::examples::RunMeanPolicy(arm, result.policy, rng);
    const double rho = Phi(trajectory.states_data(), trajectory.num_states());
    total += rho;
    satisfied += rho > 0;
    collisions += trajectory.done();
    if (paths) {
      for (std::size_t t = 0; t < trajectory.num_states(); ++t) {
        const auto s = trajectory.state(t);
        paths << r << ' ' << s[kEe] << ' ' << s[kEe + 1] << ' ' << s[kEe + 2] << ' ' << s[kGrip]
              << '\n';
      }
      paths << "\n\n";
    }
  }
  const auto& last = result.history.back();
  fmt::print("reward {}: final iteration mean robustness {:.4f}, satisfied {:.0f}%\n", args.reward,
             last.mean_robustness.value_or(0), 100 * last.satisfied_fraction.value_or(0));
  fmt::print(
      "learned mean policy: mean robustness {:.4f} over {} runs, {} table collisions, {}/{} "
      "succeed\n",
      total / runs, runs, collisions, satisfied, runs);
  fmt::print("learning curve (CSV): {}\n", args.csv);
  if (paths) fmt::print("end-effector paths: {}\n", args.paths);
  return 0;
}
