// Tests of the weighted Gaussian fit: exact moments, the eigenvalue floor, symmetry and SPD
// when one weight dominates or there are fewer samples than dimensions.
#include "runtime/gaussian_update.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "runtime/reps_weights.h"

namespace tltl::rt {
namespace {

void ExpectSymmetricPositiveDefinite(const Eigen::MatrixXd& c) {
  EXPECT_LE((c - c.transpose()).cwiseAbs().maxCoeff(), 1e-12 * c.cwiseAbs().maxCoeff());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(c).info(), Eigen::Success);
}

TEST(FitWeightedGaussianTest, WeightedMomentsAboveTheFloorAreExact) {
  Eigen::MatrixXd x(4, 2);
  x << 0, 0, 2, 0, 0, 2, 2, 2;
  const std::vector<double> p = {0.1, 0.2, 0.3, 0.4};
  auto fit = FitWeightedGaussian(x, p, 1e-9);
  ASSERT_TRUE(fit.ok());
  const Eigen::Vector2d mean(0.2 * 2 + 0.4 * 2, 0.3 * 2 + 0.4 * 2);
  EXPECT_NEAR((fit->mean - mean).norm(), 0.0, 1e-15);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = x.row(i).transpose() - mean;
    cov += p[static_cast<std::size_t>(i)] * d * d.transpose();
  }
  EXPECT_NEAR((fit->covariance - cov).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  ExpectSymmetricPositiveDefinite(fit->covariance);
}

TEST(FitWeightedGaussianTest, OneDominatingWeightHitsTheFloorNotZero) {
  Eigen::MatrixXd x(3, 2);
  x << 1, 2, -5, 7, 30, -40;
  for (const std::vector<double>& p :
       {std::vector<double>{1.0, 0.0, 0.0}, std::vector<double>{1.0 - 1e-300, 1e-300, 0.0},
        std::vector<double>{1.0 - 2e-17, 1e-17, 1e-17}}) {
    auto fit = FitWeightedGaussian(x, p, 1e-6);
    ASSERT_TRUE(fit.ok());
    EXPECT_NEAR((fit->mean - Eigen::Vector2d(1, 2)).norm(), 0.0, 1e-12);
    ExpectSymmetricPositiveDefinite(fit->covariance);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(fit->covariance);
    EXPECT_GE(eig.eigenvalues().minCoeff(), 1e-6 * (1 - 1e-9));
    EXPECT_LE(eig.eigenvalues().maxCoeff(), 1e-6 * (1 + 1e-6) + 1e-13);
  }
}

TEST(FitWeightedGaussianTest, FewerSamplesThanDimensionsIsFloored) {
  Eigen::MatrixXd x(2, 3);
  x << 1, 2, 3, -1, 0, 4;
  auto fit = FitWeightedGaussian(x, std::vector<double>{0.5, 0.5}, 1e-4);
  ASSERT_TRUE(fit.ok());
  ExpectSymmetricPositiveDefinite(fit->covariance);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(fit->covariance);
  EXPECT_NEAR(eig.eigenvalues()[0], 1e-4, 1e-12);
  EXPECT_NEAR(eig.eigenvalues()[1], 1e-4, 1e-12);
  // The one direction with spread keeps its variance: |d|^2 / 4 with d = (2, 2, -1).
  EXPECT_NEAR(eig.eigenvalues()[2], 9.0 / 4.0, 1e-12);
}

TEST(FitWeightedGaussianTest, RandomSharpWeightsAlwaysGiveSymmetricPositiveDefinite) {
  std::mt19937_64 gen(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 20, m = 1 + trial % 4;
    Eigen::MatrixXd x(n, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) x(i, j) = 100.0 * normal(gen);
    }
    std::vector<double> r(static_cast<std::size_t>(n));
    for (double& v : r) v = normal(gen);
    // A bound near log N makes the weights as sharp as allowed.
    auto w = SolveRepsWeights(r, std::log(static_cast<double>(n)) * (trial % 2 ? 0.999 : 2.0));
    ASSERT_TRUE(w.ok());
    auto fit = FitWeightedGaussian(x, w->weights, 1e-8);
    ASSERT_TRUE(fit.ok());
    ASSERT_TRUE(fit->covariance.allFinite());
    ExpectSymmetricPositiveDefinite(fit->covariance);
  }
}

TEST(FloorEigenvaluesTest, LeavesWellConditionedMatricesAlone) {
  Eigen::MatrixXd c(2, 2);
  c << 2, 0.5, 0.5, 1;
  EXPECT_EQ(FloorEigenvalues(c, 1e-3), c);
  Eigen::MatrixXd singular(2, 2);
  singular << 1, 1, 1, 1;
  const Eigen::MatrixXd floored = FloorEigenvalues(singular, 0.5);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(floored);
  EXPECT_NEAR(eig.eigenvalues()[0], 0.5, 1e-12);
  EXPECT_NEAR(eig.eigenvalues()[1], 2.0, 1e-12);
  EXPECT_EQ(floored, floored.transpose());
}

TEST(FloorEigenvaluesTest, IllConditionedInputStillFactorises) {
  // Eigenvalues 1e12 and 0 along rotated axes: an absolute floor of 1e-6 alone would be lost
  // in the rounding of the rebuilt matrix; the relative floor (1e-12 * 1e12 = 1) is not.
  const double angle = 0.5;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::MatrixXd c =
      rotation * Eigen::Vector2d(1e12, 0.0).asDiagonal() * rotation.transpose();
  const Eigen::MatrixXd floored = FloorEigenvalues(c, 1e-6);
  ExpectSymmetricPositiveDefinite(floored);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(floored);
  EXPECT_NEAR(eig.eigenvalues()[0], 1.0, 1e-3);
  EXPECT_NEAR(eig.eigenvalues()[1], 1e12, 1e-3);
}

TEST(FitWeightedGaussianTest, RejectsBadInputs) {
  Eigen::MatrixXd x(2, 2);
  x << 1, 2, 3, 4;
  EXPECT_FALSE(FitWeightedGaussian(x, std::vector<double>{1.0}, 1e-6).ok());
  EXPECT_FALSE(FitWeightedGaussian(x, std::vector<double>{0.5, 0.5}, 0.0).ok());
  EXPECT_FALSE(FitWeightedGaussian(x, std::vector<double>{0.5, NAN}, 1e-6).ok());
  x(1, 1) = INFINITY;
  EXPECT_EQ(FitWeightedGaussian(x, std::vector<double>{0.5, 0.5}, 1e-6).status().message(),
            "a sample is not finite");
}

}  // namespace
}  // namespace tltl::rt
