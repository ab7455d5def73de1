// Episode-based and step-based REPS updates of a linear-Gaussian policy from one batch.
#ifndef TLTL_RUNTIME_REPS_UPDATE_H_
#define TLTL_RUNTIME_REPS_UPDATE_H_

#include <cstddef>
#include <span>
#include <string_view>

#include "runtime/policy.h"
#include "runtime/rollout.h"
#include "runtime/status.h"
#include "runtime/types.h"

namespace tltl::rt {

/// Which REPS update to run.
enum class RepsVariant {
  /// One set of weights p_i from the episode returns R_i, used for every time step (the
  /// paper's method; the only choice for a terminal TLTL reward).
  kEpisodic,
  /// Weights p_{i,t} from the returns-to-go Q_{i,t} with their own eta_t per time step
  /// (path-integral GPS, Chebotar et al. 2016; the paper's comparison).
  kStepBased,
};

/// Returns "episodic" or "step".
std::string_view RepsVariantName(RepsVariant variant);

/// Options of a REPS update.
struct RepsOptions {
  /// The KL bound epsilon between the weights and the uniform distribution over samples.
  double epsilon = 0.5;
  /// Every eigenvalue of an updated Sigma_t is at least this (in squared action units), so
  /// Sigma_t never collapses when one sample dominates.
  double covariance_floor = 1e-6;
};

/// What an update did.
struct UpdateStats {
  /// Episodic: the eta of the weights. Step-based: the mean of eta_t over updated steps.
  double eta = 0.0;
  /// Episodic: KL(p || uniform). Step-based: the mean of the per-step KLs.
  double kl = 0.0;
  /// The number of time steps whose k_t, Sigma_t were updated.
  std::size_t updated_steps = 0;
};

/// Returns the N x horizon matrix of returns-to-go Q_{i,t} = sum_{t' >= t} r_{i,t'} +
/// terminal_i for t < num_steps_i (0 elsewhere), summed backwards from the end so Q_{i,0}
/// is the episode return R_i. `terminal` has one entry per sample; the step rewards of the
/// trajectories are included only when `use_step_rewards`.
RowMatrix ReturnsToGo(std::span<const Rollout> samples, std::span<const double> terminal,
                      bool use_step_rewards, std::size_t horizon);

/// Episode-based REPS: solves the weights p_i of `returns` (one per sample, see
/// SolveRepsWeights), then for every t sets k_t = sum_i p_i k_{i,t} and Sigma_t = sum_i p_i
/// (k_{i,t} - k_t)(k_{i,t} - k_t)^T with the covariance floor. Only samples whose trajectory
/// reached t inform step t (their weights renormalised); a step reached by fewer than two
/// samples, or whose reached samples all have weight 0, keeps its parameters. With
/// full-length trajectories this is exactly the paper's update. Fails on mismatched sizes,
/// a non-finite return, or a bad option; `policy` is then unchanged.
StatusOr<UpdateStats> EpisodicRepsUpdate(std::span<const Rollout> samples,
                                         std::span<const double> returns,
                                         const RepsOptions& options, LinearGaussianPolicy* policy);

/// Step-based REPS: for every t solves weights p_{i,t} of the column Q_{., t} of
/// `returns_to_go` (N x horizon) over the samples that reached t, with its own eta_t and the
/// same epsilon, then updates k_t, Sigma_t as in the episodic update. With a terminal-only
/// reward every column equals the returns, so the result is identical to EpisodicRepsUpdate.
/// Fails like EpisodicRepsUpdate; `policy` is then unchanged.
StatusOr<UpdateStats> StepRepsUpdate(std::span<const Rollout> samples,
                                     const RowMatrix& returns_to_go, const RepsOptions& options,
                                     LinearGaussianPolicy* policy);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_REPS_UPDATE_H_
