// Rollout engine: samples the rollouts of one iteration in parallel, deterministically.
#ifndef TLTL_RUNTIME_ROLLOUT_ENGINE_H_
#define TLTL_RUNTIME_ROLLOUT_ENGINE_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "runtime/environment.h"
#include "runtime/parallel_for.h"
#include "runtime/policy.h"
#include "runtime/rng.h"
#include "runtime/rollout.h"
#include "runtime/status.h"

namespace tltl::rt {

/// Which rollouts to run.
struct RolloutRequest {
  /// The run's seed; sample i of iteration j uses the stream Rng::ForSample(seed, j, i).
  std::uint64_t seed = 0;
  std::uint64_t iteration = 0;
  std::size_t num_samples = 0;
  /// Worker threads, the calling thread included; 0 means the hardware concurrency.
  unsigned num_threads = 1;
};

/// Work run on the worker thread right after sample `sample` was rolled out (the trainer
/// evaluates rewards here). It may run concurrently for different samples.
using SampleHook = std::function<Status(std::size_t sample, const Rollout& rollout)>;

/// Returns ok when `env` and `policy` agree on state and action dimensions and the horizon;
/// otherwise an error naming the mismatch.
template <Environment Env>
Status CheckCompatible(const Env& env, const LinearGaussianPolicy& policy) {
  const std::size_t n = env.state_dim(), m = env.action_dim(), horizon = env.horizon();
  if (n == 0 || m == 0 || horizon == 0) {
    return Status::Error(fmt::format(
        "environment dimensions must be positive (state_dim {}, action_dim {}, horizon {})", n, m,
        horizon));
  }
  if (n != policy.state_dim()) {
    return Status::Error(
        fmt::format("environment state_dim {} != policy state_dim {}", n, policy.state_dim()));
  }
  if (m != policy.action_dim()) {
    return Status::Error(
        fmt::format("environment action_dim {} != policy action_dim {}", m, policy.action_dim()));
  }
  if (horizon != policy.horizon()) {
    return Status::Error(
        fmt::format("environment horizon {} != policy horizon {}", horizon, policy.horizon()));
  }
  return Status::Ok();
}

namespace internal {

// Returns the index of the first non-finite entry of `v`, or -1.
inline Eigen::Index FirstNonFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    if (!std::isfinite(v[j])) return j;
  }
  return -1;
}

// The error for state `v` whose entry `j` is not finite; `what` names the state.
inline Status NonFiniteState(const Eigen::VectorXd& v, Eigen::Index j, const std::string& what) {
  return Status::Error(fmt::format("{} (entry {} = {})", what, j, v[j]));
}

}  // namespace internal

/// Resets `env` and steps it with a_t = K_t s_t + feed_forward.row(t) until the horizon or
/// the done signal, recording into `trajectory` (its buffers are reused). Fails on a
/// non-finite state or step reward, naming the step; `env` and `policy` must be compatible
/// (CheckCompatible) and `feed_forward` must be horizon x action_dim.
template <Environment Env>
Status RolloutFeedForward(const Env& env, const LinearGaussianPolicy& policy,
                          const RowMatrix& feed_forward, Rng& rng, Trajectory* trajectory) {
  const auto n = static_cast<Eigen::Index>(policy.state_dim());
  const auto m = static_cast<Eigen::Index>(policy.action_dim());
  const std::size_t horizon = policy.horizon();
  if (trajectory->state_dim() != policy.state_dim() ||
      trajectory->action_dim() != policy.action_dim()) {
    *trajectory = Trajectory(policy.state_dim(), policy.action_dim(), horizon);
  }
  Eigen::VectorXd state = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd next = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd action = Eigen::VectorXd::Zero(m);
  env.Reset(rng, state);
  if (const Eigen::Index j = internal::FirstNonFinite(state); j >= 0) {
    return internal::NonFiniteState(state, j, "non-finite initial state");
  }
  trajectory->Reset(state);
  for (std::size_t t = 0; t < horizon; ++t) {
    policy.Act(t, state, feed_forward.row(static_cast<Eigen::Index>(t)).transpose(), action);
    const StepOutcome outcome = env.Step(state, action, rng, next);
    if (const Eigen::Index j = internal::FirstNonFinite(next); j >= 0) {
      return internal::NonFiniteState(next, j, fmt::format("non-finite state at step {}", t + 1));
    }
    if (!std::isfinite(outcome.reward)) {
      return Status::Error(
          fmt::format("non-finite step reward at step {} ({})", t, outcome.reward));
    }
    trajectory->Append(action, next, outcome.reward);
    std::swap(state, next);
    if (outcome.done) {
      trajectory->MarkDone();
      break;
    }
  }
  return Status::Ok();
}

/// Rolls out one sample: draws its feed-forward sequence from `rng`, then runs it with
/// RolloutFeedForward (same stream), recording into out->trajectory. Fails like
/// RolloutFeedForward.
template <Environment Env>
Status RolloutOne(const Env& env, const LinearGaussianPolicy& policy, Rng& rng, Rollout* out) {
  policy.SampleFeedForward(rng, &out->feed_forward);
  return RolloutFeedForward(env, policy, out->feed_forward, rng, &out->trajectory);
}

/// Runs request.num_samples rollouts of `policy` on `env` into `rollouts` (resized; buffers
/// reused across calls), in parallel. Sample i uses only its own stream
/// Rng::ForSample(seed, iteration, i) and writes only (*rollouts)[i], so the rollouts are
/// bit-identical for any thread count. `hook`, if set, runs after each sample on its worker.
/// Fails when `env` and `policy` are incompatible, or with the error of the lowest failing
/// sample, as "iteration I, sample S: ..." (exceptions from `env` or `hook` included).
template <Environment Env>
Status RunRollouts(const Env& env, const LinearGaussianPolicy& policy,
                   const RolloutRequest& request, std::vector<Rollout>* rollouts,
                   const SampleHook& hook = nullptr) {
  if (Status s = CheckCompatible(env, policy); !s.ok()) return s;
  rollouts->resize(request.num_samples);
  return ParallelFor(request.num_samples, request.num_threads, [&](std::size_t i) -> Status {
    Status status;
    try {
      Rng rng = Rng::ForSample(request.seed, request.iteration, i);
      status = RolloutOne(env, policy, rng, &(*rollouts)[i]);
      if (status.ok() && hook) status = hook(i, (*rollouts)[i]);
    } catch (const std::exception& e) {
      status = Status::Error(std::string("exception: ") + e.what());
    } catch (...) {
      status = Status::Error("unknown exception");
    }
    if (status.ok()) return status;
    return Status::Error(
        fmt::format("iteration {}, sample {}: {}", request.iteration, i, status.message()));
  });
}

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_ROLLOUT_ENGINE_H_
