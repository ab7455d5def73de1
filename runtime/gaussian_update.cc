// Weighted maximum-likelihood Gaussian fit and the eigenvalue floor that keeps it SPD.
#include "runtime/gaussian_update.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace tltl::rt {
namespace {

Eigen::MatrixXd Symmetrize(const Eigen::MatrixXd& a) {
  // (a + a^T) / 2 is exactly symmetric: floating-point addition commutes.
  return 0.5 * (a + a.transpose());
}

}  // namespace

Eigen::MatrixXd FloorEigenvalues(const Eigen::MatrixXd& covariance, double min_eigenvalue) {
  const Eigen::MatrixXd symmetric = Symmetrize(covariance);
  const auto m = symmetric.rows();
  // Fast path: if symmetric - floor*I has a Cholesky factor, every eigenvalue exceeds the
  // floor and nothing needs to change.
  Eigen::MatrixXd shifted = symmetric;
  shifted.diagonal().array() -= min_eigenvalue;
  if (Eigen::LLT<Eigen::MatrixXd>(shifted).info() == Eigen::Success) return symmetric;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric);
  if (eigen.info() != Eigen::Success) {
    return Eigen::MatrixXd::Identity(m, m) * min_eigenvalue;
  }
  // The relative part bounds the condition number, so V diag(floored) V^T, rounded, still
  // has a Cholesky factor.
  const double floor =
      std::max(min_eigenvalue, kRelativeEigenvalueFloor * eigen.eigenvalues().maxCoeff());
  const Eigen::VectorXd floored = eigen.eigenvalues().cwiseMax(floor);
  return Symmetrize(eigen.eigenvectors() * floored.asDiagonal() * eigen.eigenvectors().transpose());
}

StatusOr<WeightedGaussian> FitWeightedGaussian(Eigen::Ref<const Eigen::MatrixXd> samples,
                                               std::span<const double> weights,
                                               double min_eigenvalue) {
  if (static_cast<std::size_t>(samples.rows()) != weights.size() || weights.empty() ||
      samples.cols() == 0) {
    return Status::Error(fmt::format("cannot fit {} weights to {}x{} samples", weights.size(),
                                     samples.rows(), samples.cols()));
  }
  if (!(min_eigenvalue > 0.0) || !std::isfinite(min_eigenvalue)) {
    return Status::Error(
        fmt::format("covariance floor must be positive and finite, got {}", min_eigenvalue));
  }
  if (!samples.allFinite()) return Status::Error("a sample is not finite");
  const Eigen::Map<const Eigen::VectorXd> p(weights.data(),
                                            static_cast<Eigen::Index>(weights.size()));
  if (!p.allFinite()) return Status::Error("a weight is not finite");
  // Written out for the small dimensions of actions: Eigen's general products are slower
  // here, and filling both triangles from one sum makes the raw estimate exactly symmetric.
  const Eigen::Index n = samples.rows(), m = samples.cols();
  WeightedGaussian fit;
  fit.mean = Eigen::VectorXd::Zero(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) sum += p[i] * samples(i, j);
    fit.mean[j] = sum;
  }
  Eigen::MatrixXd raw = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index k = 0; k <= j; ++k) {
      double sum = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        sum += p[i] * (samples(i, j) - fit.mean[j]) * (samples(i, k) - fit.mean[k]);
      }
      raw(j, k) = sum;
      raw(k, j) = sum;
    }
  }
  fit.covariance = FloorEigenvalues(raw, min_eigenvalue);
  return fit;
}

}  // namespace tltl::rt
