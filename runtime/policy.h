// Time-varying linear-Gaussian policy a_t = K_t s_t + k_t with per-rollout feed-forward noise.
#ifndef TLTL_RUNTIME_POLICY_H_
#define TLTL_RUNTIME_POLICY_H_

#include <cstddef>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "runtime/rng.h"
#include "runtime/status.h"
#include "runtime/types.h"

namespace tltl::rt {

/// The policy pi_t = N(K_t s_t + k_t, Sigma_t), t = 0 .. horizon-1 (Li, Vasile, Belta, II.B).
/// Exploration samples one feed-forward sequence k_{i,t} ~ N(k_t, Sigma_t) per rollout i and
/// then acts deterministically: a_t = K_t s_t + k_{i,t}. The gains K_t are fixed (zero unless
/// set); REPS updates k_t and Sigma_t.
class LinearGaussianPolicy {
 public:
  /// Returns a policy with K_t = 0, k_t = `mean` and Sigma_t = `covariance` for every t.
  /// Fails when a dimension is zero, `mean` is not action_dim long, `covariance` is not
  /// action_dim x action_dim, or `covariance` is not symmetric positive definite and finite.
  static StatusOr<LinearGaussianPolicy> Create(std::size_t horizon, std::size_t state_dim,
                                               std::size_t action_dim, const Eigen::VectorXd& mean,
                                               const Eigen::MatrixXd& covariance);

  /// Returns the number of time steps T.
  std::size_t horizon() const { return means_.size(); }
  /// Returns the state dimension n.
  std::size_t state_dim() const { return state_dim_; }
  /// Returns the action dimension m.
  std::size_t action_dim() const { return action_dim_; }

  /// Returns K_t (action_dim x state_dim).
  const Eigen::MatrixXd& gain(std::size_t t) const { return gains_[t]; }
  /// Returns k_t.
  const Eigen::VectorXd& mean(std::size_t t) const { return means_[t]; }
  /// Returns Sigma_t.
  const Eigen::MatrixXd& covariance(std::size_t t) const { return covariances_[t]; }

  /// Sets K_t. Fails when t >= horizon() or `gain` is not action_dim x state_dim or not finite.
  Status SetGain(std::size_t t, const Eigen::MatrixXd& gain);
  /// Sets k_t. Fails when t >= horizon() or `mean` has the wrong size or is not finite.
  Status SetMean(std::size_t t, const Eigen::VectorXd& mean);
  /// Sets Sigma_t. Fails when t >= horizon(), the size is wrong, or `covariance` is not
  /// finite, exactly symmetric up to 1e-12 relative, and positive definite (Cholesky).
  Status SetCovariance(std::size_t t, const Eigen::MatrixXd& covariance);

  /// Sets the spacing of the exploration noise's knots (time steps; 1, the default, is the
  /// paper's independent noise per step). With spacing L > 1 the standard normals z_t of
  /// SampleFeedForward are drawn at the knots t = 0, L, 2L, ... and interpolated linearly in
  /// between, rescaled so that every z_t is still exactly N(0, I): k_{i,t} ~ N(k_t, Sigma_t)
  /// per step as before, but neighbouring steps are correlated (smooth perturbations). Fails
  /// when `interval` is 0 or exceeds horizon().
  Status SetNoiseKnotInterval(std::size_t interval);
  /// Returns the knot spacing of the exploration noise (1: independent per step).
  std::size_t noise_knot_interval() const { return noise_knot_interval_; }
  /// Returns the number of standard normals one SampleFeedForward draws:
  /// (ceil((horizon() - 1) / L) + 1) * action_dim(), i.e. horizon() * action_dim() for L = 1.
  std::size_t NoiseDraws() const;

  /// Writes one feed-forward sequence k_{i,t} ~ N(k_t, Sigma_t) into `feed_forward`
  /// (resized to horizon() x action_dim(), row t = k_{i,t}). Draws exactly NoiseDraws()
  /// normals from `rng` (knot by knot, in row order); with the default knot spacing 1 these
  /// are horizon() * action_dim() normals, one row per step.
  void SampleFeedForward(Rng& rng, RowMatrix* feed_forward) const;
  /// Writes a_t = K_t s + k into `action` (action_dim entries). `state` has state_dim entries.
  void Act(std::size_t t, ConstVectorRef state, ConstVectorRef feed_forward,
           VectorRef action) const;
  /// Writes the mean action a_t = K_t s + k_t into `action`.
  void MeanAction(std::size_t t, ConstVectorRef state, VectorRef action) const {
    Act(t, state, means_[t], action);
  }

 private:
  LinearGaussianPolicy() = default;

  std::size_t state_dim_ = 0;
  std::size_t action_dim_ = 0;
  std::size_t noise_knot_interval_ = 1;
  std::vector<Eigen::MatrixXd> gains_;
  std::vector<bool> gain_is_zero_;
  std::vector<Eigen::VectorXd> means_;
  std::vector<Eigen::MatrixXd> covariances_;
  std::vector<Eigen::MatrixXd> cholesky_factors_;  // lower L_t with L_t L_t^T = Sigma_t
};

/// Returns ok when `covariance` is square of size `dim`, finite, symmetric to 1e-12 (relative
/// to its largest entry) and has a Cholesky factorisation; otherwise an error saying which.
Status CheckCovariance(const Eigen::MatrixXd& covariance, std::size_t dim);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_POLICY_H_
