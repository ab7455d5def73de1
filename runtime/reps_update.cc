// Episode-based and step-based REPS updates: per-step weighted fits applied to the policy.
#include "runtime/reps_update.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "runtime/gaussian_update.h"
#include "runtime/reps_weights.h"

namespace tltl::rt {
namespace {

Status CheckBatch(std::span<const Rollout> samples, const RepsOptions& options,
                  const LinearGaussianPolicy& policy) {
  if (samples.empty()) return Status::Error("REPS update needs at least one sample");
  if (!(options.covariance_floor > 0.0) || !std::isfinite(options.covariance_floor)) {
    return Status::Error(fmt::format("covariance floor must be positive and finite, got {}",
                                     options.covariance_floor));
  }
  const auto horizon = static_cast<Eigen::Index>(policy.horizon());
  const auto m = static_cast<Eigen::Index>(policy.action_dim());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const RowMatrix& ff = samples[i].feed_forward;
    if (ff.rows() != horizon || ff.cols() != m) {
      return Status::Error(fmt::format("sample {}: feed-forward is {}x{}, expected {}x{}", i,
                                       ff.rows(), ff.cols(), horizon, m));
    }
    if (samples[i].trajectory.num_steps() > policy.horizon()) {
      return Status::Error(fmt::format("sample {}: {} steps exceed the horizon {}", i,
                                       samples[i].trajectory.num_steps(), policy.horizon()));
    }
  }
  return Status::Ok();
}

// The samples whose trajectory executed step t, into `reached`.
void ReachedSamples(std::span<const Rollout> samples, std::size_t t,
                    std::vector<std::size_t>* reached) {
  reached->clear();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].trajectory.num_steps() > t) reached->push_back(i);
  }
}

struct StagedStep {
  std::size_t t = 0;
  WeightedGaussian fit;
};

// Fits step t to the feed-forward terms of `reached` with `weights` (one per reached
// sample); `x` is a reused buffer.
StatusOr<WeightedGaussian> FitStep(std::span<const Rollout> samples,
                                   const std::vector<std::size_t>& reached,
                                   std::span<const double> weights, std::size_t t,
                                   const RepsOptions& options, Eigen::MatrixXd* x) {
  const auto m = samples.front().feed_forward.cols();
  const auto k = static_cast<Eigen::Index>(reached.size());
  x->resize(k, m);
  for (Eigen::Index j = 0; j < k; ++j) {
    x->row(j) = samples[reached[static_cast<std::size_t>(j)]].feed_forward.row(
        static_cast<Eigen::Index>(t));
  }
  StatusOr<WeightedGaussian> fit = FitWeightedGaussian(*x, weights, options.covariance_floor);
  if (!fit.ok()) return Status::Error(fmt::format("time step {}: {}", t, fit.status().message()));
  return fit;
}

// Checks every staged fit, then writes them all, so a failure leaves the policy unchanged.
Status Apply(const std::vector<StagedStep>& staged, LinearGaussianPolicy* policy) {
  for (const StagedStep& s : staged) {
    if (!s.fit.mean.allFinite()) {
      return Status::Error(fmt::format("time step {}: updated mean is not finite", s.t));
    }
    if (Status c = CheckCovariance(s.fit.covariance, policy->action_dim()); !c.ok()) {
      return Status::Error(fmt::format("time step {}: updated {}", s.t, c.message()));
    }
  }
  for (const StagedStep& s : staged) {
    if (Status c = policy->SetMean(s.t, s.fit.mean); !c.ok()) return c;
    if (Status c = policy->SetCovariance(s.t, s.fit.covariance); !c.ok()) return c;
  }
  return Status::Ok();
}

}  // namespace

std::string_view RepsVariantName(RepsVariant variant) {
  return variant == RepsVariant::kEpisodic ? "episodic" : "step";
}

RowMatrix ReturnsToGo(std::span<const Rollout> samples, std::span<const double> terminal,
                      bool use_step_rewards, std::size_t horizon) {
  RowMatrix q = RowMatrix::Zero(static_cast<Eigen::Index>(samples.size()),
                                static_cast<Eigen::Index>(horizon));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::span<const double> rewards = samples[i].trajectory.step_rewards();
    const std::size_t steps = std::min(rewards.size(), horizon);
    double to_go = terminal[i];
    for (std::size_t t = steps; t-- > 0;) {
      if (use_step_rewards) to_go = rewards[t] + to_go;
      q(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(t)) = to_go;
    }
  }
  return q;
}

StatusOr<UpdateStats> EpisodicRepsUpdate(std::span<const Rollout> samples,
                                         std::span<const double> returns,
                                         const RepsOptions& options, LinearGaussianPolicy* policy) {
  if (Status s = CheckBatch(samples, options, *policy); !s.ok()) return s;
  if (returns.size() != samples.size()) {
    return Status::Error(fmt::format("{} returns for {} samples", returns.size(), samples.size()));
  }
  StatusOr<RepsWeights> solved = SolveRepsWeights(returns, options.epsilon);
  if (!solved.ok()) return solved.status();
  const std::vector<double>& p = solved->weights;

  std::vector<StagedStep> staged;
  staged.reserve(policy->horizon());
  std::vector<double> w;
  std::vector<std::size_t> reached;
  Eigen::MatrixXd x;
  for (std::size_t t = 0; t < policy->horizon(); ++t) {
    ReachedSamples(samples, t, &reached);
    if (reached.size() < 2) continue;
    w.clear();
    double total = 0.0;
    for (std::size_t i : reached) {
      w.push_back(p[i]);
      total += p[i];
    }
    if (!(total > 0.0)) continue;
    if (reached.size() != samples.size()) {
      for (double& wi : w) wi /= total;
    }
    StatusOr<WeightedGaussian> fit = FitStep(samples, reached, w, t, options, &x);
    if (!fit.ok()) return fit.status();
    staged.push_back({t, std::move(fit).value()});
  }
  if (Status s = Apply(staged, policy); !s.ok()) return s;
  UpdateStats stats;
  stats.eta = solved->eta;
  stats.kl = solved->kl;
  stats.updated_steps = staged.size();
  return stats;
}

StatusOr<UpdateStats> StepRepsUpdate(std::span<const Rollout> samples,
                                     const RowMatrix& returns_to_go, const RepsOptions& options,
                                     LinearGaussianPolicy* policy) {
  if (Status s = CheckBatch(samples, options, *policy); !s.ok()) return s;
  if (static_cast<std::size_t>(returns_to_go.rows()) != samples.size() ||
      static_cast<std::size_t>(returns_to_go.cols()) != policy->horizon()) {
    return Status::Error(fmt::format("returns-to-go are {}x{}, expected {}x{}",
                                     returns_to_go.rows(), returns_to_go.cols(), samples.size(),
                                     policy->horizon()));
  }
  std::vector<StagedStep> staged;
  staged.reserve(policy->horizon());
  std::vector<double> q;
  std::vector<std::size_t> reached;
  Eigen::MatrixXd x;
  double eta_mean = 0.0;  // running means: no overflow, and exact when all terms are equal
  double kl_mean = 0.0;
  for (std::size_t t = 0; t < policy->horizon(); ++t) {
    ReachedSamples(samples, t, &reached);
    if (reached.size() < 2) continue;
    q.clear();
    for (std::size_t i : reached) {
      q.push_back(returns_to_go(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(t)));
    }
    StatusOr<RepsWeights> solved = SolveRepsWeights(q, options.epsilon);
    if (!solved.ok()) {
      return Status::Error(fmt::format("time step {}: {}", t, solved.status().message()));
    }
    StatusOr<WeightedGaussian> fit = FitStep(samples, reached, solved->weights, t, options, &x);
    if (!fit.ok()) return fit.status();
    staged.push_back({t, std::move(fit).value()});
    const auto count = static_cast<double>(staged.size());
    eta_mean += (solved->eta - eta_mean) / count;
    kl_mean += (solved->kl - kl_mean) / count;
  }
  if (Status s = Apply(staged, policy); !s.ok()) return s;
  UpdateStats stats;
  stats.updated_steps = staged.size();
  stats.eta = eta_mean;
  stats.kl = kl_mean;
  return stats;
}

}  // namespace tltl::rt
