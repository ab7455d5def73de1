// Time-varying linear-Gaussian policy: construction, validation, sampling and acting.
#include "runtime/policy.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tltl::rt {

namespace {

// Checks `covariance` like CheckCovariance and, when it is valid, stores its lower Cholesky
// factor in `factor` (one factorisation for both).
Status CheckAndFactor(const Eigen::MatrixXd& covariance, std::size_t dim, Eigen::MatrixXd* factor) {
  const auto n = static_cast<Eigen::Index>(dim);
  if (covariance.rows() != n || covariance.cols() != n) {
    return Status::Error(fmt::format("covariance is {}x{}, expected {}x{}", covariance.rows(),
                                     covariance.cols(), dim, dim));
  }
  if (!covariance.allFinite()) return Status::Error("covariance has a non-finite entry");
  double scale = 0.0;
  double asymmetry = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      scale = std::max(scale, std::abs(covariance(i, j)));
      asymmetry = std::max(asymmetry, std::abs(covariance(i, j) - covariance(j, i)));
    }
  }
  if (asymmetry > 1e-12 * scale) return Status::Error("covariance is not symmetric");
  Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() != Eigen::Success || scale == 0.0) {
    return Status::Error("covariance is not positive definite");
  }
  if (factor != nullptr) *factor = llt.matrixL();
  return Status::Ok();
}

}  // namespace

Status CheckCovariance(const Eigen::MatrixXd& covariance, std::size_t dim) {
  return CheckAndFactor(covariance, dim, nullptr);
}

StatusOr<LinearGaussianPolicy> LinearGaussianPolicy::Create(std::size_t horizon,
                                                            std::size_t state_dim,
                                                            std::size_t action_dim,
                                                            const Eigen::VectorXd& mean,
                                                            const Eigen::MatrixXd& covariance) {
  if (horizon == 0 || state_dim == 0 || action_dim == 0) {
    return Status::Error(
        fmt::format("policy dimensions must be positive (horizon {}, state_dim {}, action_dim {})",
                    horizon, state_dim, action_dim));
  }
  if (static_cast<std::size_t>(mean.size()) != action_dim) {
    return Status::Error(fmt::format("initial mean has {} entries, expected action_dim {}",
                                     mean.size(), action_dim));
  }
  if (!mean.allFinite()) return Status::Error("initial mean has a non-finite entry");
  if (Status s = CheckCovariance(covariance, action_dim); !s.ok()) {
    return Status::Error("initial " + s.message());
  }
  LinearGaussianPolicy policy;
  policy.state_dim_ = state_dim;
  policy.action_dim_ = action_dim;
  const auto m = static_cast<Eigen::Index>(action_dim);
  const auto n = static_cast<Eigen::Index>(state_dim);
  const Eigen::MatrixXd factor = covariance.llt().matrixL();
  policy.gains_.assign(horizon, Eigen::MatrixXd::Zero(m, n));
  policy.gain_is_zero_.assign(horizon, true);
  policy.means_.assign(horizon, mean);
  policy.covariances_.assign(horizon, covariance);
  policy.cholesky_factors_.assign(horizon, factor);
  return policy;
}

Status LinearGaussianPolicy::SetGain(std::size_t t, const Eigen::MatrixXd& gain) {
  if (t >= horizon()) return Status::Error(fmt::format("time step {} >= horizon {}", t, horizon()));
  if (static_cast<std::size_t>(gain.rows()) != action_dim_ ||
      static_cast<std::size_t>(gain.cols()) != state_dim_) {
    return Status::Error(fmt::format("gain is {}x{}, expected {}x{}", gain.rows(), gain.cols(),
                                     action_dim_, state_dim_));
  }
  if (!gain.allFinite()) return Status::Error("gain has a non-finite entry");
  gains_[t] = gain;
  gain_is_zero_[t] = gain.isZero(0.0);
  return Status::Ok();
}

Status LinearGaussianPolicy::SetMean(std::size_t t, const Eigen::VectorXd& mean) {
  if (t >= horizon()) return Status::Error(fmt::format("time step {} >= horizon {}", t, horizon()));
  if (static_cast<std::size_t>(mean.size()) != action_dim_) {
    return Status::Error(fmt::format("mean has {} entries, expected {}", mean.size(), action_dim_));
  }
  if (!mean.allFinite()) return Status::Error("mean has a non-finite entry");
  means_[t] = mean;
  return Status::Ok();
}

Status LinearGaussianPolicy::SetCovariance(std::size_t t, const Eigen::MatrixXd& covariance) {
  if (t >= horizon()) return Status::Error(fmt::format("time step {} >= horizon {}", t, horizon()));
  if (Status s = CheckAndFactor(covariance, action_dim_, &cholesky_factors_[t]); !s.ok()) {
    return s;
  }
  covariances_[t] = covariance;
  return Status::Ok();
}

Status LinearGaussianPolicy::SetNoiseKnotInterval(std::size_t interval) {
  if (interval == 0 || interval > horizon()) {
    return Status::Error(
        fmt::format("noise knot interval must be in [1, horizon {}], got {}", horizon(), interval));
  }
  noise_knot_interval_ = interval;
  return Status::Ok();
}

std::size_t LinearGaussianPolicy::NoiseDraws() const {
  const std::size_t l = noise_knot_interval_;
  return ((horizon() - 1 + l - 1) / l + 1) * action_dim_;
}

void LinearGaussianPolicy::SampleFeedForward(Rng& rng, RowMatrix* feed_forward) const {
  const auto m = static_cast<Eigen::Index>(action_dim_);
  feed_forward->resize(static_cast<Eigen::Index>(horizon()), m);
  const std::size_t l = noise_knot_interval_;
  // k_{i,t} = k_t + L_t z_t with z_t ~ N(0, I), written out so no temporaries are allocated.
  // z_t interpolates the knots left (at t0 = l floor(t / l)) and right (t0 + l): with
  // a = (t - t0) / l, z_t = ((1 - a) left + a right) / sqrt((1 - a)^2 + a^2), exactly N(0, I).
  Eigen::VectorXd left(m), right(m), z(m);
  for (Eigen::Index j = 0; j < m; ++j) right[j] = rng.Normal();
  for (std::size_t t = 0; t < horizon(); ++t) {
    const std::size_t offset = t % l;
    if (offset == 0) {
      left.swap(right);
      // The next knot, if a step of this segment (or the last step) needs it.
      if (l > 1 && t + 1 < horizon()) {
        for (Eigen::Index j = 0; j < m; ++j) right[j] = rng.Normal();
      }
      z = left;
    } else {
      const double a = static_cast<double>(offset) / static_cast<double>(l);
      const double scale = 1.0 / std::sqrt((1 - a) * (1 - a) + a * a);
      for (Eigen::Index j = 0; j < m; ++j) z[j] = scale * ((1 - a) * left[j] + a * right[j]);
    }
    if (l == 1 && t + 1 < horizon()) {
      for (Eigen::Index j = 0; j < m; ++j) right[j] = rng.Normal();
    }
    const Eigen::MatrixXd& factor = cholesky_factors_[t];
    const Eigen::VectorXd& mean = means_[t];
    double* row = feed_forward->row(static_cast<Eigen::Index>(t)).data();
    for (Eigen::Index j = 0; j < m; ++j) {
      double v = mean[j];
      for (Eigen::Index k = 0; k <= j; ++k) v += factor(j, k) * z[k];
      row[j] = v;
    }
  }
}

void LinearGaussianPolicy::Act(std::size_t t, ConstVectorRef state, ConstVectorRef feed_forward,
                               VectorRef action) const {
  if (gain_is_zero_[t]) {
    action = feed_forward;
  } else {
    action.noalias() = gains_[t] * state;
    action += feed_forward;
  }
}

}  // namespace tltl::rt
