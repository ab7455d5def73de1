// The Environment concept: what a simulator must provide to be trained on by the runtime.
#ifndef TLTL_RUNTIME_ENVIRONMENT_H_
#define TLTL_RUNTIME_ENVIRONMENT_H_

#include <concepts>
#include <cstddef>

#include "runtime/rng.h"
#include "runtime/types.h"

namespace tltl::rt {

/// What one environment step reports besides the next state.
struct StepOutcome {
  /// The per-step reward r_t (0 for environments that have none).
  double reward = 0.0;
  /// True when the episode ends after this step (e.g. a collision); the rollout stops.
  bool done = false;
};

/// An environment with fixed dimensions and horizon. Reset and Step are const and are called
/// concurrently from several rollout threads on one shared object, so they must not mutate
/// shared state; all randomness must come from the Rng they are given (each rollout has its
/// own stream), which makes rollouts reproducible.
///
///   env.state_dim(), env.action_dim(), env.horizon()  -> std::size_t
///   env.Reset(rng, state)                   writes s_0 into `state` (state_dim() entries)
///   env.Step(state, action, rng, next)      writes s_{t+1} into `next`, returns a StepOutcome
template <class E>
concept Environment = requires(const E& env, Rng& rng, ConstVectorRef state, ConstVectorRef action,
                               VectorRef out) {
  { env.state_dim() } -> std::convertible_to<std::size_t>;
  { env.action_dim() } -> std::convertible_to<std::size_t>;
  { env.horizon() } -> std::convertible_to<std::size_t>;
  {env.Reset(rng, out)};
  { env.Step(state, action, rng, out) } -> std::convertible_to<StepOutcome>;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_ENVIRONMENT_H_
