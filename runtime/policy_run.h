// RunPolicy: runs a learned policy (its mean, or sampled as in training) for k episodes and
// scores them; WritePolicyRuns saves them as CSV files that `tltlc eval` reads.
#ifndef TLTL_RUNTIME_POLICY_RUN_H_
#define TLTL_RUNTIME_POLICY_RUN_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/parallel_for.h"
#include "runtime/policy.h"
#include "runtime/rng.h"
#include "runtime/rollout_engine.h"
#include "runtime/status.h"
#include "runtime/trajectory.h"

namespace tltl::rt {

/// The stream index of evaluation episodes: episode r uses Rng::ForSample(seed,
/// kEvaluationStream, r), apart from the streams of training iterations 0, 1, ...
inline constexpr std::uint64_t kEvaluationStream = 1000000;
/// The most episodes RunPolicy accepts (their trajectories are all held at once).
inline constexpr std::size_t kMaxEpisodes = 100'000;

/// Which actions RunPolicy takes.
enum class PolicyActions {
  /// The mean a_t = K_t s_t + k_t (the environment's own noise stays on).
  kMean,
  /// As in training: one feed-forward sequence k_{r,t} ~ N(k_t, Sigma_t) per episode.
  kSampled,
};

/// How RunPolicy runs.
struct PolicyRunOptions {
  /// Number of episodes k; 1 .. kMaxEpisodes.
  std::size_t episodes = 10;
  PolicyActions actions = PolicyActions::kMean;
  /// Episode r draws from Rng::ForSample(seed, stream, r).
  std::uint64_t seed = 0;
  std::uint64_t stream = kEvaluationStream;
  /// Threads, the calling thread included (0: the hardware concurrency); the results do not
  /// depend on it.
  unsigned num_threads = 1;
};

/// The episodes of a policy and their robustness.
struct PolicyRuns {
  /// One trajectory per episode, s_0 .. s_N.
  std::vector<Trajectory> trajectories;
  /// robustness[r] of trajectories[r]; empty when no robustness was given.
  std::vector<double> robustness;
  /// The mean of `robustness` (0 when empty).
  double mean_robustness = 0.0;
  /// The fraction of episodes with robustness > 0 (satisfying the spec).
  double satisfied_fraction = 0.0;
  /// The number of episodes with robustness > 0.
  std::size_t satisfied = 0;
};

/// Runs `policy` on `env` for options.episodes episodes and scores each with `robustness`
/// (may be empty). Deterministic for any thread count. Fails when the episode count is 0 or
/// above kMaxEpisodes, when `env` and `policy` are incompatible, on a non-finite state or
/// step reward, on a NaN robustness (+-inf are kept: they are values of the semantics), or
/// when `env` or `robustness` throws, naming the episode ("episode 3: ...").
template <Environment Env>
StatusOr<PolicyRuns> RunPolicy(const Env& env, const LinearGaussianPolicy& policy,
                               const RewardFn& robustness, const PolicyRunOptions& options) {
  if (options.episodes == 0 || options.episodes > kMaxEpisodes) {
    return Status::Error(
        fmt::format("episodes must be in [1, {}], got {}", kMaxEpisodes, options.episodes));
  }
  if (Status s = CheckCompatible(env, policy); !s.ok()) return s;
  PolicyRuns runs;
  try {
    runs.trajectories.resize(options.episodes);
    if (robustness) runs.robustness.resize(options.episodes);
    RowMatrix mean(static_cast<Eigen::Index>(policy.horizon()),
                   static_cast<Eigen::Index>(policy.action_dim()));
    for (std::size_t t = 0; t < policy.horizon(); ++t) {
      mean.row(static_cast<Eigen::Index>(t)) = policy.mean(t).transpose();
    }
    Status status = ParallelFor(options.episodes, options.num_threads, [&](std::size_t r) {
      Status s;
      try {
        Rng rng = Rng::ForSample(options.seed, options.stream, r);
        if (options.actions == PolicyActions::kMean) {
          s = RolloutFeedForward(env, policy, mean, rng, &runs.trajectories[r]);
        } else {
          RowMatrix feed_forward;
          policy.SampleFeedForward(rng, &feed_forward);
          s = RolloutFeedForward(env, policy, feed_forward, rng, &runs.trajectories[r]);
        }
        if (s.ok() && robustness) {
          runs.robustness[r] = robustness(runs.trajectories[r]);
          if (std::isnan(runs.robustness[r])) s = Status::Error("robustness is NaN");
        }
      } catch (const std::exception& e) {
        s = Status::Error(std::string("exception: ") + e.what());
      }
      if (s.ok()) return s;
      return Status::Error(fmt::format("episode {}: {}", r, s.message()));
    });
    if (!status.ok()) return status;
  } catch (const std::bad_alloc&) {
    return Status::Error(fmt::format("out of memory for {} episodes", options.episodes));
  }
  for (const double rho : runs.robustness) {
    runs.mean_robustness += rho;
    runs.satisfied += rho > 0 ? 1 : 0;
  }
  if (!runs.robustness.empty()) {
    const auto k = static_cast<double>(runs.robustness.size());
    runs.mean_robustness /= k;
    runs.satisfied_fraction = static_cast<double>(runs.satisfied) / k;
  }
  return runs;
}

/// Writes the episodes of `runs` into the directory `dir` (created if missing; its parent
/// must exist): `episode_R.csv` for each episode R = 0, 1, ... (TrajectoryCsv with
/// `columns`, readable by `tltlc eval SPEC dir/episode_R.csv`) and, when robustness was
/// computed, `robustness.csv` with the header `episode,robustness` and one row per episode
/// (shortest round-trip values, as `tltlc eval` prints them). Each file is written through a
/// temporary and renamed. Fails naming the file.
Status WritePolicyRuns(const std::string& dir, const PolicyRuns& runs,
                       std::span<const std::string> columns);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_POLICY_RUN_H_
