// Tests of LinearGaussianPolicy: validation, feed-forward sampling statistics and acting.
#include "runtime/policy.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

namespace tltl::rt {
namespace {

Eigen::MatrixXd Cov2(double a, double b, double c) {
  Eigen::MatrixXd m(2, 2);
  m << a, b, b, c;
  return m;
}

TEST(PolicyTest, CreateSetsEveryStep) {
  auto p = LinearGaussianPolicy::Create(5, 3, 2, Eigen::Vector2d(1, -1), Cov2(2, 0.5, 1));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->horizon(), 5u);
  EXPECT_EQ(p->state_dim(), 3u);
  EXPECT_EQ(p->action_dim(), 2u);
  for (std::size_t t = 0; t < 5; ++t) {
    EXPECT_EQ(p->mean(t), Eigen::Vector2d(1, -1));
    EXPECT_EQ(p->covariance(t), Cov2(2, 0.5, 1));
    EXPECT_TRUE(p->gain(t).isZero(0.0));
    EXPECT_EQ(p->gain(t).rows(), 2);
    EXPECT_EQ(p->gain(t).cols(), 3);
  }
}

TEST(PolicyTest, CreateRejectsBadInputs) {
  const Eigen::Vector2d mean(0, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(LinearGaussianPolicy::Create(0, 3, 2, mean, Cov2(1, 0, 1)).ok());
  EXPECT_FALSE(LinearGaussianPolicy::Create(5, 0, 2, mean, Cov2(1, 0, 1)).ok());
  EXPECT_EQ(LinearGaussianPolicy::Create(5, 3, 3, mean, Cov2(1, 0, 1)).status().message(),
            "initial mean has 2 entries, expected action_dim 3");
  EXPECT_EQ(LinearGaussianPolicy::Create(5, 3, 2, mean, Cov2(1, 2, 1)).status().message(),
            "initial covariance is not positive definite");
  Eigen::MatrixXd asymmetric = Cov2(1, 0.1, 1);
  asymmetric(0, 1) = 0.2;
  EXPECT_EQ(LinearGaussianPolicy::Create(5, 3, 2, mean, asymmetric).status().message(),
            "initial covariance is not symmetric");
  EXPECT_FALSE(LinearGaussianPolicy::Create(5, 3, 2, mean, Cov2(nan, 0, 1)).ok());
  EXPECT_FALSE(LinearGaussianPolicy::Create(5, 3, 2, Eigen::Vector2d(nan, 0), Cov2(1, 0, 1)).ok());
  EXPECT_FALSE(LinearGaussianPolicy::Create(5, 3, 2, mean, Eigen::MatrixXd::Identity(3, 3)).ok());
}

TEST(PolicyTest, SettersValidate) {
  auto p = LinearGaussianPolicy::Create(2, 3, 2, Eigen::Vector2d(0, 0), Cov2(1, 0, 1));
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p->SetGain(0, Eigen::MatrixXd::Zero(3, 2)).ok());
  EXPECT_FALSE(p->SetGain(2, Eigen::MatrixXd::Zero(2, 3)).ok());
  EXPECT_FALSE(p->SetMean(0, Eigen::Vector3d(0, 0, 0)).ok());
  EXPECT_FALSE(p->SetCovariance(1, Cov2(-1, 0, 1)).ok());
  EXPECT_TRUE(p->SetCovariance(1, Cov2(3, 1, 2)).ok());
  EXPECT_EQ(p->covariance(1), Cov2(3, 1, 2));
}

TEST(PolicyTest, ActIsGainTimesStatePlusFeedForward) {
  auto p = LinearGaussianPolicy::Create(2, 3, 2, Eigen::Vector2d(0.5, -0.5), Cov2(1, 0, 1));
  ASSERT_TRUE(p.ok());
  Eigen::MatrixXd gain(2, 3);
  gain << 1, 2, 3, 4, 5, 6;
  ASSERT_TRUE(p->SetGain(1, gain).ok());
  const Eigen::Vector3d s(1, 0, -1);
  Eigen::VectorXd a(2);
  p->Act(1, s, Eigen::Vector2d(10, 20), a);
  EXPECT_EQ(a, Eigen::Vector2d(1 - 3 + 10, 4 - 6 + 20));
  p->MeanAction(0, s, a);  // K_0 = 0
  EXPECT_EQ(a, Eigen::Vector2d(0.5, -0.5));
  p->MeanAction(1, s, a);
  EXPECT_EQ(a, Eigen::Vector2d(-2 + 0.5, -2 - 0.5));
}

TEST(PolicyTest, FeedForwardSamplesHaveThePolicyMeanAndCovariance) {
  const Eigen::MatrixXd cov = Cov2(2.0, -0.8, 0.5);
  auto p = LinearGaussianPolicy::Create(2, 1, 2, Eigen::Vector2d(1, -3), cov);
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(p->SetMean(1, Eigen::Vector2d(5, 5)).ok());
  Rng rng(11);
  RowMatrix ff;
  const int n = 40000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum_second_step = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum_outer = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    p->SampleFeedForward(rng, &ff);
    ASSERT_EQ(ff.rows(), 2);
    ASSERT_EQ(ff.cols(), 2);
    const Eigen::Vector2d x = ff.row(0).transpose();
    sum += x;
    sum_outer += x * x.transpose();
    sum_second_step += ff.row(1).transpose();
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Matrix2d sample_cov = sum_outer / n - mean * mean.transpose();
  EXPECT_NEAR(mean[0], 1.0, 0.03);
  EXPECT_NEAR(mean[1], -3.0, 0.02);
  EXPECT_NEAR(sample_cov(0, 0), 2.0, 0.06);
  EXPECT_NEAR(sample_cov(0, 1), -0.8, 0.03);
  EXPECT_NEAR(sample_cov(1, 1), 0.5, 0.015);
  EXPECT_NEAR(sum_second_step[0] / n, 5.0, 0.03);  // step 1 has its own mean
  EXPECT_NEAR(sum_second_step[1] / n, 5.0, 0.02);
}

TEST(PolicyTest, SamplingIsAFunctionOfTheStream) {
  auto p = LinearGaussianPolicy::Create(4, 1, 2, Eigen::Vector2d(0, 0), Cov2(1, 0, 1));
  ASSERT_TRUE(p.ok());
  RowMatrix a, b;
  Rng r1(9), r2(9);
  p->SampleFeedForward(r1, &a);
  p->SampleFeedForward(r2, &b);
  EXPECT_EQ(a, b);
  // Exactly horizon * action_dim = 8 normals were drawn.
  Rng r3(9);
  for (int i = 0; i < 8; ++i) r3.Normal();
  EXPECT_EQ(r1.Normal(), r3.Normal());
}

TEST(PolicyTest, NoiseKnotIntervalValidates) {
  auto p = LinearGaussianPolicy::Create(10, 1, 2, Eigen::Vector2d(0, 0), Cov2(1, 0, 1));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->noise_knot_interval(), 1u);
  EXPECT_EQ(p->NoiseDraws(), 20u);
  EXPECT_EQ(p->SetNoiseKnotInterval(0).message(),
            "noise knot interval must be in [1, horizon 10], got 0");
  EXPECT_FALSE(p->SetNoiseKnotInterval(11).ok());
  EXPECT_EQ(p->noise_knot_interval(), 1u);  // unchanged by a failed set
  ASSERT_TRUE(p->SetNoiseKnotInterval(4).ok());
  EXPECT_EQ(p->NoiseDraws(), 8u);  // knots at t = 0, 4, 8, 12
  ASSERT_TRUE(p->SetNoiseKnotInterval(3).ok());
  EXPECT_EQ(p->NoiseDraws(), 8u);  // knots at t = 0, 3, 6, 9: the last step is a knot
  ASSERT_TRUE(p->SetNoiseKnotInterval(10).ok());
  EXPECT_EQ(p->NoiseDraws(), 4u);  // t = 0 and 10
}

// With knots every L steps the sample is k_t + L_t z_t, z_t interpolating the knots' normals
// (drawn in order from the stream), and exactly NoiseDraws() normals are drawn.
TEST(PolicyTest, KnotNoiseInterpolatesTheKnotsNormals) {
  const Eigen::MatrixXd cov = Cov2(2.0, -0.8, 0.5);
  auto p = LinearGaussianPolicy::Create(7, 1, 2, Eigen::Vector2d(1, -3), cov);
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(p->SetNoiseKnotInterval(4).ok());  // knots at 0, 4, 8
  Rng rng(5), reference(5);
  RowMatrix ff;
  p->SampleFeedForward(rng, &ff);
  std::vector<Eigen::Vector2d> knots;
  for (int k = 0; k < 3; ++k) {
    const double a = reference.Normal();
    knots.emplace_back(a, reference.Normal());
  }
  EXPECT_EQ(rng.Normal(), reference.Normal());  // 6 normals drawn, no more
  const Eigen::Matrix2d factor = cov.llt().matrixL();
  for (int t = 0; t < 7; ++t) {
    const int k = t / 4;
    const double a = (t % 4) / 4.0;
    const Eigen::Vector2d z =
        ((1 - a) * knots[k] + a * knots[k + 1]) / std::sqrt((1 - a) * (1 - a) + a * a);
    const Eigen::Vector2d expected = Eigen::Vector2d(1, -3) + factor * z;
    EXPECT_NEAR(ff(t, 0), expected[0], 1e-14) << "t " << t;
    EXPECT_NEAR(ff(t, 1), expected[1], 1e-14) << "t " << t;
  }
  EXPECT_EQ(ff(0, 0), 1 + factor(0, 0) * knots[0][0]);  // a knot step is the knot itself
}

// Every step keeps the marginal N(k_t, Sigma_t); neighbouring steps are correlated only with
// knots (the REPS update's per-step fit stays the maximum-likelihood fit of the marginals).
TEST(PolicyTest, KnotNoiseKeepsTheMarginalsAndCorrelatesNeighbours) {
  for (std::size_t interval : {1u, 5u}) {
    auto p = LinearGaussianPolicy::Create(6, 1, 1, Eigen::VectorXd::Constant(1, 2.0),
                                          Eigen::MatrixXd::Constant(1, 1, 0.25));
    ASSERT_TRUE(p.ok());
    ASSERT_TRUE(p->SetNoiseKnotInterval(interval).ok());
    Rng rng(17);
    RowMatrix ff;
    const int n = 40000;
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(6), sum_sq = Eigen::VectorXd::Zero(6);
    double sum_cross = 0;  // steps 2 and 3 (inside the first segment for interval 5)
    for (int i = 0; i < n; ++i) {
      p->SampleFeedForward(rng, &ff);
      for (Eigen::Index t = 0; t < 6; ++t) {
        sum[t] += ff(t, 0);
        sum_sq[t] += ff(t, 0) * ff(t, 0);
      }
      sum_cross += (ff(2, 0) - 2.0) * (ff(3, 0) - 2.0);
    }
    for (Eigen::Index t = 0; t < 6; ++t) {
      const double mean = sum[t] / n;
      EXPECT_NEAR(mean, 2.0, 0.01) << "t " << t;
      EXPECT_NEAR(sum_sq[t] / n - mean * mean, 0.25, 0.01) << "t " << t;
    }
    const double correlation = sum_cross / n / 0.25;
    if (interval == 1) {
      EXPECT_NEAR(correlation, 0.0, 0.02);
    } else {
      // (0.6 * 0.4 + 0.4 * 0.6) / sqrt((0.36 + 0.16) (0.16 + 0.36)) = 0.923
      EXPECT_NEAR(correlation, 0.48 / 0.52, 0.02);
    }
  }
}

}  // namespace
}  // namespace tltl::rt
