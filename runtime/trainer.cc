// The training loop: sampling, return evaluation, REPS update, logging and progress.
#include "runtime/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <new>
#include <ostream>

#include <fmt/format.h>

#include "runtime/reps_weights.h"

namespace tltl::rt {
namespace {

Status CheckOptions(const Objective& objective, const TrainerOptions& options) {
  if (options.num_samples < 2 || options.num_samples > kMaxSamples) {
    return Status::Error(fmt::format("samples per iteration must be in [2, {}], got {}",
                                     kMaxSamples, options.num_samples));
  }
  if (options.iterations > kMaxIterations) {
    return Status::Error(
        fmt::format("iterations must be at most {}, got {}", kMaxIterations, options.iterations));
  }
  if (!objective.reward && !objective.use_step_rewards) {
    return Status::Error("objective has no reward: set a reward, use_step_rewards, or both");
  }
  if (!std::isfinite(options.reps.epsilon) || options.reps.epsilon < kMinEpsilon) {
    return Status::Error(fmt::format("KL bound epsilon must be finite and >= {}, got {}",
                                     kMinEpsilon, options.reps.epsilon));
  }
  if (!(options.reps.covariance_floor > 0.0) || !std::isfinite(options.reps.covariance_floor)) {
    return Status::Error(fmt::format("covariance floor must be positive and finite, got {}",
                                     options.reps.covariance_floor));
  }
  return Status::Ok();
}

// Calls `fn` on the trajectory, naming the callable in the error of a non-finite value.
Status Evaluate(const RewardFn& fn, const char* what, const Trajectory& trajectory, double* out) {
  const double value = fn(trajectory);
  if (std::isinf(value)) {
    // A TLTL robustness is +-rho_max for `true`, an empty window or a strong next at the
    // end of the trajectory, and rho_max defaults to +inf (docs/language.md).
    return Status::Error(fmt::format(
        "non-finite {} ({}); if it is a TLTL robustness, set `option rho_max = C` (a finite C) "
        "in the spec to bound `true`, empty windows and `X` at the end",
        what, value));
  }
  if (!std::isfinite(value)) return Status::Error(fmt::format("non-finite {} ({})", what, value));
  *out = value;
  return Status::Ok();
}

// Replaces every rollout's step rewards by objective.step_reward's (when it is set).
Status ReplaceStepRewards(const Objective& objective, std::size_t iteration,
                          std::vector<Rollout>& rollouts) {
  if (!objective.step_reward) return Status::Ok();
  std::vector<double> rewards;
  for (std::size_t i = 0; i < rollouts.size(); ++i) {
    Trajectory& trajectory = rollouts[i].trajectory;
    rewards.assign(trajectory.num_steps(), 0.0);
    objective.step_reward(trajectory, rewards);
    for (std::size_t t = 0; t < rewards.size(); ++t) {
      if (std::isfinite(rewards[t])) continue;
      return Status::Error(fmt::format(
          "iteration {}, sample {}: non-finite step reward ({}) at step {}; a dense TLTL reward "
          "needs finite prefix values: set `option rho_max = C` (a finite C) in the spec",
          iteration, i, rewards[t], t));
    }
    trajectory.SetStepRewards(rewards);
  }
  return Status::Ok();
}

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// The loop of TrainWithSampler on valid options; `result` holds the initial policy.
void TrainLoop(const BatchSampler& sampler, const Objective& objective,
               const TrainerOptions& options, const IterationCallback& callback,
               TrainResult& result) {
  const std::size_t n = options.num_samples;
  std::vector<double> terminal(n, 0.0);
  std::vector<double> robustness(n, 0.0);
  const SampleHook hook = [&](std::size_t i, const Rollout& rollout) -> Status {
    if (objective.reward) {
      if (Status s = Evaluate(objective.reward, "reward", rollout.trajectory, &terminal[i]);
          !s.ok()) {
        return s;
      }
    }
    if (objective.robustness) {
      return Evaluate(objective.robustness, "robustness", rollout.trajectory, &robustness[i]);
    }
    return Status::Ok();
  };

  if (options.csv != nullptr) *options.csv << CsvHeader() << std::flush;
  ProgressReporter progress(options.progress, options.iterations);
  std::vector<Rollout> rollouts;
  std::vector<double> returns(n);
  double best = -std::numeric_limits<double>::infinity();
  const auto run_start = std::chrono::steady_clock::now();
  // No reserve by options.iterations: a huge count must not allocate up front.

  for (std::size_t it = 0; it < options.iterations; ++it) {
    const auto start = std::chrono::steady_clock::now();
    const RolloutRequest request{options.seed, it, n, options.num_threads};
    if (Status s = sampler(result.policy, request, &rollouts, hook); !s.ok()) {
      result.status = std::move(s);
      break;
    }
    if (Status s = ReplaceStepRewards(objective, it, rollouts); !s.ok()) {
      result.status = std::move(s);
      break;
    }
    const RowMatrix to_go =
        ReturnsToGo(rollouts, terminal, objective.use_step_rewards, result.policy.horizon());
    Status bad_return;
    for (std::size_t i = 0; i < n; ++i) {
      returns[i] = rollouts[i].trajectory.num_steps() > 0 ? to_go(static_cast<Eigen::Index>(i), 0)
                                                          : terminal[i];
      // A non-finite sum is absorbing, so a finite R_i implies finite returns-to-go.
      if (!std::isfinite(returns[i])) {
        bad_return = Status::Error(
            fmt::format("iteration {}, sample {}: non-finite return ({})", it, i, returns[i]));
        break;
      }
    }
    if (!bad_return.ok()) {
      result.status = std::move(bad_return);
      break;
    }

    StatusOr<UpdateStats> update =
        options.variant == RepsVariant::kEpisodic
            ? EpisodicRepsUpdate(rollouts, returns, options.reps, &result.policy)
            : StepRepsUpdate(rollouts, to_go, options.reps, &result.policy);
    if (!update.ok()) {
      result.status =
          Status::Error(fmt::format("iteration {}: {} REPS update failed: {}", it,
                                    RepsVariantName(options.variant), update.status().message()));
      break;
    }

    IterationStats stats;
    stats.iteration = it;
    stats.returns = Summarize(returns);
    if (objective.robustness) {
      stats.mean_robustness = Summarize(robustness).mean;
      const auto satisfied =
          std::count_if(robustness.begin(), robustness.end(), [](double rho) { return rho > 0.0; });
      stats.satisfied_fraction = static_cast<double>(satisfied) / static_cast<double>(n);
    }
    stats.eta = update->eta;
    stats.kl = update->kl;
    const auto end = std::chrono::steady_clock::now();
    stats.seconds = Seconds(end - start);
    result.history.push_back(stats);
    best = std::max(best, stats.returns.max);

    if (options.csv != nullptr) *options.csv << CsvRow(stats) << std::flush;
    progress.Update(it, best, stats.returns.mean, Seconds(end - run_start));
    if (callback) {
      bool keep_going = false;
      try {
        keep_going = callback(stats, result.policy, rollouts);
      } catch (const std::exception& e) {
        result.status =
            Status::Error(fmt::format("iteration {}: callback threw: {}", it, e.what()));
      }
      if (!keep_going) break;
    }
  }
  progress.Finish();
}

}  // namespace

TrainResult TrainWithSampler(const BatchSampler& sampler, LinearGaussianPolicy policy,
                             const Objective& objective, const TrainerOptions& options,
                             const IterationCallback& callback) {
  TrainResult result{Status::Ok(), std::move(policy), {}};
  if (Status s = CheckOptions(objective, options); !s.ok()) {
    result.status = std::move(s);
    return result;
  }
  try {
    TrainLoop(sampler, objective, options, callback, result);
  } catch (const std::bad_alloc&) {
    result.status =
        Status::Error(fmt::format("out of memory after {} iterations ({} samples per iteration)",
                                  result.history.size(), options.num_samples));
  } catch (const std::exception& e) {
    result.status =
        Status::Error(fmt::format("after {} iterations: {}", result.history.size(), e.what()));
  }
  return result;
}

}  // namespace tltl::rt
