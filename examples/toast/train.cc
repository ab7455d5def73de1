// tltl_toast_train: learns the paper's toast-placing task (a simulated Baxter arm) with
// episodic REPS, on the TLTL robustness of examples/toast/toast.tltl (compiled at build time)
// or on the paper's comparison reward, eq. (16). Both are judged by the TLTL robustness:
// after training, 10 runs of the learned mean policy succeed when their robustness is > 0.
// `--help` lists the flags.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "examples/cli.h"
#include "examples/paths.h"
#include "examples/toast/toast.h"
#include "runtime/output_file.h"
#include "runtime/policy_run.h"
#include "runtime/spec_reward.h"
#include "runtime/trainer.h"
#include "runtime/trajectory_csv.h"
#include "toast.hpp"

namespace {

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
  std::string gripper = "relative";
  PaperRewardOptions paper;
  std::size_t eval_runs = 10;
  std::string csv;
  std::string paths;
  std::string trajectories;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "tltl_toast_train: %s\n", message.c_str());
  return 1;
}

int Run(const Args& args) {
  const ToastConfig config;
  const Toast arm(config);
  const auto robustness = tltl::rt::SpecReward<toast::phi_spec>(arm);
  if (!robustness.ok()) return Fail(robustness.status().message());
  auto csv = tltl::rt::OutputFile::Open(args.csv);
  if (!csv.ok()) return Fail(csv.status().message());
  std::optional<tltl::rt::OutputFile> paths;
  if (!args.paths.empty()) {
    auto opened = tltl::rt::OutputFile::Open(args.paths);
    if (!opened.ok()) return Fail(opened.status().message());
    paths.emplace(std::move(*opened));
  }
  auto policy = tltl::examples::InitialToastPolicy(config, args.explore);
  if (!policy.ok()) return Fail(policy.status().message());
  tltl::rt::Objective objective;
  objective.robustness = *robustness;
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
  options.csv = &csv->stream();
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
  // The log of the iterations that ran is kept even when training failed.
  if (auto s = csv->Commit(); !s.ok()) return Fail(s.message());
  if (!result.status.ok()) return Fail(result.status.message());

  // Score the learned mean policy (the command noise stays on).
  tltl::rt::PolicyRunOptions run_options;
  run_options.episodes = args.eval_runs;
  run_options.seed = args.seed;
  run_options.num_threads = args.threads;
  const auto runs = tltl::rt::RunPolicy(arm, result.policy, *robustness, run_options);
  if (!runs.ok()) return Fail(runs.status().message());
  std::size_t collisions = 0;
  for (const auto& trajectory : runs->trajectories) collisions += trajectory.done() ? 1 : 0;
  if (!args.trajectories.empty()) {
    const std::vector<std::string> columns = tltl::rt::StateColumns(toast::fields);
    if (auto s = tltl::rt::WritePolicyRuns(args.trajectories, *runs, columns); !s.ok()) {
      return Fail(s.message());
    }
  }
  if (paths) {
    constexpr auto kEe = tltl::examples::FieldOffset(toast::fields, "ee");
    constexpr auto kGrip = tltl::examples::FieldOffset(toast::fields, "grip");
    static_assert(kEe && kGrip, "toast.tltl declares ee and grip");
    const std::size_t columns[] = {*kEe, *kEe + 1, *kEe + 2, *kGrip};
    paths->stream() << tltl::examples::PathsText(*runs, columns);
    if (auto s = paths->Commit(); !s.ok()) return Fail(s.message());
  }
  const auto& last = result.history.back();
  fmt::print("reward {}: final iteration mean robustness {:.4f}, satisfied {:.0f}%\n", args.reward,
             last.mean_robustness.value_or(0), 100 * last.satisfied_fraction.value_or(0));
  fmt::print(
      "learned mean policy: mean robustness {:.4f} over {} runs, {} table collisions, {}/{} "
      "succeed\n",
      runs->mean_robustness, args.eval_runs, collisions, runs->satisfied, args.eval_runs);
  fmt::print("learning curve (CSV): {}\n", args.csv);
  if (paths) fmt::print("end-effector paths: {}\n", args.paths);
  if (!args.trajectories.empty()) {
    fmt::print("episodes (CSV for tltlc eval): {}/episode_*.csv\n", args.trajectories);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using tltl::examples::kFinite;
  using tltl::examples::kNonNegative;
  using tltl::examples::kPositive;
  Args args;
  CLI::App app(
      "Learns the toast-placing task of a simulated Baxter arm with episodic REPS, on the TLTL "
      "robustness (tltl) or the paper's eq. (16) (paper), and scores the learned mean policy.",
      "tltl_toast_train");
  app.add_option("--reward", args.reward, "the reward")
      ->check(CLI::IsMember({"tltl", "paper"}))
      ->capture_default_str();
  tltl::examples::AddIterations(app, &args.iterations)->capture_default_str();
  tltl::examples::AddSamples(app, &args.samples)->capture_default_str();
  tltl::examples::AddThreads(app, &args.threads)->capture_default_str();
  tltl::examples::AddSeed(app, &args.seed)->capture_default_str();
  tltl::examples::AddEpsilon(app, &args.epsilon)->capture_default_str();
  app.add_option("--floor", args.floor, "covariance floor")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--explore-joint", args.explore.joint, "initial joint exploration (rad/s)")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--explore-gripper", args.explore.gripper, "initial gripper exploration")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--gripper", args.gripper, "gripper command")
      ->check(CLI::IsMember({"relative", "absolute"}))
      ->capture_default_str();
  app.add_option("--gripper-drift", args.explore.gripper_mean, "initial mean gripper command")
      ->check(kFinite)
      ->capture_default_str();
  app.add_option("--c1", args.paper.c1, "eq. (16): weight of the slot distance")
      ->check(kNonNegative)
      ->capture_default_str();
  app.add_option("--c2", args.paper.c2, "eq. (16): weight of the toaster distance")
      ->check(kNonNegative)
      ->capture_default_str();
  app.add_option("--c3", args.paper.c3, "eq. (16): weight of the gripper error")
      ->check(kNonNegative)
      ->capture_default_str();
  tltl::examples::AddEvalRuns(app, &args.eval_runs)->capture_default_str();
  tltl::examples::AddCsv(app, &args.csv)->description("training log (CSV; toast_REWARD.csv)");
  tltl::examples::AddPaths(app, &args.paths)
      ->description("end-effector paths and gripper of the scored episodes (gnuplot data)");
  tltl::examples::AddTrajectories(app, &args.trajectories);
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }
  args.explore.relative_gripper = args.gripper == "relative";
  if (args.csv.empty()) args.csv = fmt::format("toast_{}.csv", args.reward);
  return Run(args);
}
