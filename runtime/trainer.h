// Trainer: iterations of sample -> reward -> REPS update, with a callback, CSV log and progress.
#ifndef TLTL_RUNTIME_TRAINER_H_
#define TLTL_RUNTIME_TRAINER_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <utility>
#include <vector>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/policy.h"
#include "runtime/progress.h"
#include "runtime/reps_update.h"
#include "runtime/rollout.h"
#include "runtime/rollout_engine.h"
#include "runtime/status.h"
#include "runtime/training_log.h"

namespace tltl::rt {

/// The most iterations Train() accepts (a larger count is an error, not a run of years).
inline constexpr std::size_t kMaxIterations = 10'000'000;
/// The most rollouts per iteration Train() accepts (their trajectories are all held at once).
inline constexpr std::size_t kMaxSamples = 100'000;

/// How to train.
struct TrainerOptions {
  /// Number of iterations (each: num_samples rollouts, then one update); at most
  /// kMaxIterations.
  std::size_t iterations = 100;
  /// Rollouts per iteration; at least 2 and at most kMaxSamples.
  std::size_t num_samples = 30;
  /// Seed of all random streams (see Rng::ForSample).
  std::uint64_t seed = 0;
  /// Rollout threads, the calling thread included; 0 means the hardware concurrency. The
  /// results do not depend on it.
  unsigned num_threads = 1;
  RepsVariant variant = RepsVariant::kEpisodic;
  RepsOptions reps;
  /// If set, receives CsvHeader() and one CsvRow() per iteration.
  std::ostream* csv = nullptr;
  ProgressOptions progress;
};

/// Called after every iteration with its statistics, the updated policy and the iteration's
/// rollouts (sampled from the policy before the update). Return false to stop training.
using IterationCallback = std::function<bool(const IterationStats&, const LinearGaussianPolicy&,
                                             std::span<const Rollout>)>;

/// The outcome of a training run.
struct TrainResult {
  /// Ok, or the error that stopped training (e.g. "iteration 3, sample 7: non-finite return
  /// (nan)"); iterations before it are kept in `history`.
  Status status;
  /// The policy after the last successful update.
  LinearGaussianPolicy policy;
  /// One entry per completed iteration.
  std::vector<IterationStats> history;
};

/// Draws the rollouts of one iteration (the type-erased RunRollouts of a given environment).
using BatchSampler = std::function<Status(const LinearGaussianPolicy&, const RolloutRequest&,
                                          std::vector<Rollout>*, const SampleHook&)>;

/// The training loop behind Train(), for any sampler. Fails (in TrainResult::status) on bad
/// options: fewer than 2 or more than kMaxSamples samples, more than kMaxIterations
/// iterations, no reward at all, an epsilon below kMinEpsilon or a bad covariance floor; on a
/// sampler error; on a non-finite reward, robustness or return (naming the iteration and
/// sample; an infinite one also names the spec's `option rho_max`, which bounds the
/// robustness of an empty window or a strong next at the end); when the REPS update fails
/// (naming the iteration); or when memory runs out. It throws nothing.
TrainResult TrainWithSampler(const BatchSampler& sampler, LinearGaussianPolicy policy,
                             const Objective& objective, const TrainerOptions& options,
                             const IterationCallback& callback = nullptr);

/// Trains `policy` on `env` for `objective` with episodic or step-based REPS. Deterministic:
/// for a given seed the policy and every logged value except `seconds` are bit-identical
/// for any num_threads. Fails like TrainWithSampler, and when `env` and `policy` disagree
/// on dimensions or horizon; `env` must outlive the call.
template <Environment Env>
TrainResult Train(const Env& env, LinearGaussianPolicy policy, const Objective& objective,
                  const TrainerOptions& options, const IterationCallback& callback = nullptr) {
  if (Status s = CheckCompatible(env, policy); !s.ok()) {
    return TrainResult{std::move(s), std::move(policy), {}};
  }
  const BatchSampler sampler = [&env](const LinearGaussianPolicy& p, const RolloutRequest& r,
                                      std::vector<Rollout>* out, const SampleHook& hook) {
    return RunRollouts(env, p, r, out, hook);
  };
  return TrainWithSampler(sampler, std::move(policy), objective, options, callback);
}

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_TRAINER_H_
