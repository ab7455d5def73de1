// Objective: what the trainer maximises (a reward on finished trajectories, step rewards)
// and the optional TLTL robustness it logs; plus the adapter for generated kernels.
#ifndef TLTL_RUNTIME_OBJECTIVE_H_
#define TLTL_RUNTIME_OBJECTIVE_H_

#include <cstddef>
#include <functional>
#include <span>

#include "runtime/trajectory.h"

namespace tltl::rt {

/// A reward on a finished trajectory, e.g. a compiled TLTL robustness. When rollouts run on
/// several threads it is called concurrently for different trajectories, so it must be
/// thread-safe (a generated kernel is: it is a pure function).
using RewardFn = std::function<double(const Trajectory&)>;

/// The signature of a kernel emitted by the compiler: `states` is row-major, n_rows rows of
/// state_dim doubles.
using KernelFn = double (*)(const double* states, std::size_t n_rows);

/// Returns a RewardFn that evaluates `kernel`, which reads rows of `state_dim` doubles, on all
/// states of the trajectory, s_0 .. s_N. On a trajectory of another state width (or with no
/// states) it returns NaN without calling the kernel, so the trainer stops with a non-finite
/// reward instead of training on misread rows. Prefer SpecReward (spec_reward.h), which
/// checks the environment's width when it is built.
RewardFn KernelReward(KernelFn kernel, std::size_t state_dim);

/// Per-step rewards computed from a finished trajectory: writes r_0 .. r_{N-1} (N =
/// num_steps() entries), e.g. the dense TLTL rewards of dense_reward.h. Called concurrently
/// for different trajectories, like RewardFn.
using StepRewardFn = std::function<void(const Trajectory&, std::span<double>)>;

/// The return of sample i is R_i = (use_step_rewards ? sum_t r_{i,t} : 0) + reward(tau_i).
struct Objective {
  /// The reward of a finished trajectory (the paper's terminal TLTL reward). May be empty
  /// when use_step_rewards is set.
  RewardFn reward;
  /// Whether the environment's per-step rewards count towards the return (and give the
  /// returns-to-go of step-based REPS).
  bool use_step_rewards = false;
  /// Optional: step rewards computed from each finished trajectory, which replace the
  /// environment's (they count towards the return when use_step_rewards is set).
  StepRewardFn step_reward;
  /// Optional: the TLTL robustness rho(tau) of a trajectory; only logged (its mean over the
  /// samples and the fraction with rho > 0), never optimised.
  RewardFn robustness;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_OBJECTIVE_H_
