// tltl_arm2d_cost: where the training time of the arm goes, per environment step. On one
// thread it times, for the study's environment (Arm2dTask: the arm plus task 2's goal
// bookkeeping) and the initial policy, the three parts of a REPS iteration separately:
// the rollouts (sampling the feed-forward noise and stepping the environment), the TLTL
// robustness kernel on the finished trajectories, and the episodic and step-based REPS
// updates. docs/runtime.md quotes its output. `--help` lists the flags.
#include <chrono>
#include <cstdio>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "examples/arm2d/exploration.h"
#include "examples/arm2d/rewards.h"
#include "examples/cli.h"
#include "runtime/reps_update.h"
#include "runtime/rollout_engine.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

int main(int argc, char** argv) {
  int task = 2;
  std::size_t samples = 30;
  std::size_t repeats = 20;
  tltl::examples::Exploration exploration;
  CLI::App app("Times rollouts, the TLTL kernel and the REPS updates of the 2-D arm per step.",
               "tltl_arm2d_cost");
  app.add_option("--task", task, "the task, 1 or 2")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  tltl::examples::AddSamples(app, &samples)->capture_default_str();
  app.add_option("--repeats", repeats, "iterations timed (each: samples rollouts)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  tltl::examples::AddExplorationFlags(app, &exploration);
  if (const int status = tltl::examples::ParseCommandLine(app, argc, argv); status >= 0) {
    return status;
  }
  const tltl::examples::Arm2dTask env(task, tltl::examples::RewardKind::kDiscrete);
  auto policy = tltl::examples::ArmPolicy(env.horizon(), env.state_dim(), exploration);
  if (!policy.ok()) {
    std::fprintf(stderr, "tltl_arm2d_cost: %s\n", policy.status().message().c_str());
    return 1;
  }
  std::vector<tltl::rt::Rollout> rollouts;
  std::vector<double> rho(samples);
  double rollout_s = 0, kernel_s = 0, episodic_s = 0, step_s = 0, checksum = 0;
  for (std::size_t it = 0; it < repeats; ++it) {
    const auto t0 = Clock::now();
    if (auto s = tltl::rt::RunRollouts(env, *policy, {1, it, samples, 1}, &rollouts); !s.ok()) {
      std::fprintf(stderr, "tltl_arm2d_cost: %s\n", s.message().c_str());
      return 1;
    }
    const auto t1 = Clock::now();
    for (std::size_t i = 0; i < samples; ++i) {
      rho[i] = tltl::examples::TaskRobustness(task, rollouts[i].trajectory);
    }
    const auto t2 = Clock::now();
    // Both updates on copies, so every repeat times the same kind of update.
    tltl::rt::LinearGaussianPolicy episodic = *policy;
    const auto t3 = Clock::now();
    auto e = tltl::rt::EpisodicRepsUpdate(rollouts, rho, {}, &episodic);
    const auto t4 = Clock::now();
    const tltl::rt::RowMatrix to_go =
        tltl::rt::ReturnsToGo(rollouts, rho, /*use_step_rewards=*/true, env.horizon());
    tltl::rt::LinearGaussianPolicy stepped = *policy;
    const auto t5 = Clock::now();
    auto s = tltl::rt::StepRepsUpdate(rollouts, to_go, {}, &stepped);
    const auto t6 = Clock::now();
    if (!e.ok() || !s.ok()) {
      std::fprintf(stderr, "tltl_arm2d_cost: update failed\n");
      return 1;
    }
    rollout_s += Seconds(t1 - t0);
    kernel_s += Seconds(t2 - t1);
    episodic_s += Seconds(t4 - t3);
    step_s += Seconds(t6 - t5);
    checksum += rho[0] + episodic.mean(0)[0] + stepped.mean(0)[0];
  }
  const double steps = static_cast<double>(repeats * samples * env.horizon());
  fmt::print("task {}: {} iterations x {} samples x {} steps, noise knots every {}, 1 thread\n",
             task, repeats, samples, env.horizon(), exploration.noise_knots);
  fmt::print("rollouts (noise + environment): {:8.1f} ns per step\n", 1e9 * rollout_s / steps);
  fmt::print("TLTL robustness kernel:         {:8.1f} ns per step\n", 1e9 * kernel_s / steps);
  fmt::print("episodic REPS update:           {:8.1f} ns per step\n", 1e9 * episodic_s / steps);
  fmt::print("step-based REPS update:         {:8.1f} ns per step\n", 1e9 * step_s / steps);
  fmt::print("(checksum {:.6g})\n", checksum);
  return 0;
}
