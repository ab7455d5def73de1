// Dense rewards from a spec: the robustness of every prefix of a trajectory, from the
// generated NAME_prefix kernel (equal to what NAME_monitor returns after each row), as step
// rewards for step-based learners. PrefixDifferenceReward's rewards sum to the terminal
// robustness; PrefixRobustnessReward gives the raw prefix values.
#ifndef TLTL_RUNTIME_DENSE_REWARD_H_
#define TLTL_RUNTIME_DENSE_REWARD_H_

#include <concepts>
#include <cstddef>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/spec_reward.h"
#include "runtime/status.h"

namespace tltl::rt {

/// A generated `NAME_spec` with its prefix kernel: prefix(states, n, out) writes rho(NAME, 0, t)
/// for t < n.
template <class Spec>
concept PrefixSpecType = SpecType<Spec> &&
    requires(const double* states, std::size_t n, double* out) {
  Spec::prefix(states, n, out);
};

namespace detail {

// rho(0..t) for the states s_0 .. s_N of `trajectory` (N + 1 values).
template <PrefixSpecType Spec>
std::vector<double> PrefixValues(const Trajectory& trajectory) {
  std::vector<double> prefix(trajectory.num_states());
  Spec::prefix(trajectory.states_data(), trajectory.num_states(), prefix.data());
  return prefix;
}

template <PrefixSpecType Spec, Environment Env>
Status CheckWidth(const Env& env) {
  if (env.state_dim() == Spec::state_dim) return Status::Ok();
  return Status::Error(fmt::format(
      "spec formula {} reads states of {} doubles, but the environment's state_dim is {}",
      Spec::name, Spec::state_dim, env.state_dim()));
}

// The step rewards from the prefix values: r_t = prefix[t+1] - prefix[t] (r_0 = prefix[1])
// with `differences`, else r_t = prefix[t+1].
template <PrefixSpecType Spec, Environment Env>
StatusOr<StepRewardFn> PrefixStepRewards(const Env& env, bool differences) {
  if (Status s = CheckWidth<Spec>(env); !s.ok()) return s;
  return StepRewardFn([differences](const Trajectory& trajectory, std::span<double> rewards) {
    const std::vector<double> prefix = PrefixValues<Spec>(trajectory);
    for (std::size_t t = 0; t < rewards.size() && t + 1 < prefix.size(); ++t) {
      rewards[t] = differences && t > 0 ? prefix[t + 1] - prefix[t] : prefix[t + 1];
    }
  });
}

}  // namespace detail

/// Step rewards r_t = rho(0..t+1) - rho(0..t) for the step from s_t to s_{t+1}, with the first
/// one r_0 = rho(0..1) (it absorbs rho(0..0)), so that r_0 + ... + r_{N-1} = rho(0..N), the
/// terminal robustness (up to the rounding of the differences). Fails when env's state width
/// differs from the spec's. The prefix values must be finite: with the default rho_max = inf,
/// `X p` or an empty window gives -inf on short prefixes, and the trainer stops with an error
/// naming `option rho_max`.
template <PrefixSpecType Spec, Environment Env>
StatusOr<StepRewardFn> PrefixDifferenceReward(const Env& env) {
  return detail::PrefixStepRewards<Spec>(env, /*differences=*/true);
}

/// Step rewards r_t = rho(0..t+1): the robustness if the episode ended after step t.
template <PrefixSpecType Spec, Environment Env>
StatusOr<StepRewardFn> PrefixRobustnessReward(const Env& env) {
  return detail::PrefixStepRewards<Spec>(env, /*differences=*/false);
}

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_DENSE_REWARD_H_
