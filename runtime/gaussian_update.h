// Weighted maximum-likelihood fit of a Gaussian, with the covariance eigenvalue floor.
#ifndef TLTL_RUNTIME_GAUSSIAN_UPDATE_H_
#define TLTL_RUNTIME_GAUSSIAN_UPDATE_H_

#include <span>

#include <Eigen/Core>

#include "runtime/status.h"

namespace tltl::rt {

/// A Gaussian fitted to weighted samples.
struct WeightedGaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

/// Eigenvalues below the floor are raised to max(floor, kRelativeEigenvalueFloor * the
/// largest eigenvalue): the relative part caps the condition number at 1e12, so the rebuilt
/// matrix still has a Cholesky factor in floating point.
inline constexpr double kRelativeEigenvalueFloor = 1e-12;

/// Returns mean = sum_i p_i x_i and covariance = sum_i p_i (x_i - mean)(x_i - mean)^T of the
/// rows x_i of `samples` (N x m) under `weights` (N entries summing to 1), with every
/// eigenvalue of the covariance below `min_eigenvalue` > 0 raised (see FloorEigenvalues), so
/// it always has a Cholesky factor, also when one weight dominates (the raw estimate is then
/// ~0) or N < m. The result is exactly symmetric; when all eigenvalues are above the floor it
/// is the weighted estimate unchanged. Fails when the sizes disagree, `min_eigenvalue` is not
/// positive and finite, or an input is not finite.
StatusOr<WeightedGaussian> FitWeightedGaussian(Eigen::Ref<const Eigen::MatrixXd> samples,
                                               std::span<const double> weights,
                                               double min_eigenvalue);

/// Returns `covariance` (symmetric) made exactly symmetric, unchanged when its smallest
/// eigenvalue exceeds `min_eigenvalue`; otherwise rebuilt as V max(L, f) V^T from its
/// eigen-decomposition with f = max(min_eigenvalue, kRelativeEigenvalueFloor * max(L)).
Eigen::MatrixXd FloorEigenvalues(const Eigen::MatrixXd& covariance, double min_eigenvalue);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_GAUSSIAN_UPDATE_H_
