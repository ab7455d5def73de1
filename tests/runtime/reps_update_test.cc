// Tests of the episodic and step-based REPS updates on hand-made batches: the paper's update
// equations, returns-to-go, the terminal-only reduction, variable lengths and errors.
#include "runtime/reps_update.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "runtime/reps_weights.h"

namespace tltl::rt {
namespace {

constexpr std::size_t kHorizon = 4;

LinearGaussianPolicy MakePolicy() {
  auto p = LinearGaussianPolicy::Create(kHorizon, 1, 2, Eigen::Vector2d(0, 0),
                                        Eigen::MatrixXd::Identity(2, 2));
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

// A batch of n samples with random feed-forward terms, random step rewards and the given
// lengths (full horizon by default).
std::vector<Rollout> MakeBatch(std::size_t n, std::uint64_t seed,
                               const std::vector<std::size_t>& lengths = {}) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  std::vector<Rollout> batch(n);
  for (std::size_t i = 0; i < n; ++i) {
    Rollout& r = batch[i];
    r.feed_forward.resize(kHorizon, 2);
    for (Eigen::Index t = 0; t < static_cast<Eigen::Index>(kHorizon); ++t) {
      r.feed_forward(t, 0) = normal(gen);
      r.feed_forward(t, 1) = normal(gen);
    }
    const std::size_t length = lengths.empty() ? kHorizon : lengths[i];
    r.trajectory = Trajectory(1, 2, kHorizon);
    r.trajectory.Reset(Eigen::VectorXd::Zero(1));
    for (std::size_t t = 0; t < length; ++t) {
      r.trajectory.Append(r.feed_forward.row(static_cast<Eigen::Index>(t)).transpose(),
                          Eigen::VectorXd::Constant(1, normal(gen)), normal(gen));
    }
  }
  return batch;
}

std::vector<double> RandomValues(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  std::vector<double> v(n);
  for (double& x : v) x = normal(gen);
  return v;
}

void ExpectSamePolicy(const LinearGaussianPolicy& a, const LinearGaussianPolicy& b) {
  for (std::size_t t = 0; t < a.horizon(); ++t) {
    EXPECT_EQ(a.mean(t), b.mean(t)) << t;
    EXPECT_EQ(a.covariance(t), b.covariance(t)) << t;
  }
}

TEST(ReturnsToGoTest, SumsBackwardsFromTheTerminalReward) {
  std::vector<Rollout> batch = MakeBatch(2, 1, {4, 2});
  const std::vector<double> terminal = {10.0, -1.0};
  const RowMatrix q = ReturnsToGo(batch, terminal, true, kHorizon);
  const auto r0 = batch[0].trajectory.step_rewards();
  EXPECT_DOUBLE_EQ(q(0, 3), r0[3] + 10.0);
  EXPECT_DOUBLE_EQ(q(0, 0), r0[0] + (r0[1] + (r0[2] + (r0[3] + 10.0))));
  const auto r1 = batch[1].trajectory.step_rewards();
  EXPECT_DOUBLE_EQ(q(1, 1), r1[1] - 1.0);
  EXPECT_EQ(q(1, 2), 0.0);
  EXPECT_EQ(q(1, 3), 0.0);
  const RowMatrix terminal_only = ReturnsToGo(batch, terminal, false, kHorizon);
  EXPECT_EQ(terminal_only(0, 0), 10.0);
  EXPECT_EQ(terminal_only(0, 3), 10.0);
  EXPECT_EQ(terminal_only(1, 1), -1.0);
}

TEST(EpisodicRepsUpdateTest, ImplementsTheWeightedMaximumLikelihoodEquations) {
  const std::vector<Rollout> batch = MakeBatch(6, 2);
  const std::vector<double> returns = RandomValues(6, 3);
  LinearGaussianPolicy policy = MakePolicy();
  RepsOptions options;
  options.epsilon = 0.4;
  options.covariance_floor = 1e-12;
  auto stats = EpisodicRepsUpdate(batch, returns, options, &policy);
  ASSERT_TRUE(stats.ok()) << stats.status().message();
  auto w = SolveRepsWeights(returns, 0.4);
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(stats->eta, w->eta);
  EXPECT_EQ(stats->kl, w->kl);
  EXPECT_EQ(stats->updated_steps, kHorizon);
  for (std::size_t t = 0; t < kHorizon; ++t) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < 6; ++i) {
      mean += w->weights[i] * batch[i].feed_forward.row(static_cast<Eigen::Index>(t)).transpose();
    }
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < 6; ++i) {
      const Eigen::Vector2d d =
          batch[i].feed_forward.row(static_cast<Eigen::Index>(t)).transpose() - mean;
      cov += w->weights[i] * d * d.transpose();
    }
    EXPECT_NEAR((policy.mean(t) - mean).norm(), 0.0, 1e-14) << t;
    EXPECT_NEAR((policy.covariance(t) - cov).cwiseAbs().maxCoeff(), 0.0, 1e-14) << t;
  }
}

TEST(StepRepsUpdateTest, TerminalOnlyRewardReducesToTheEpisodicUpdate) {
  const std::vector<Rollout> batch = MakeBatch(8, 4);
  const std::vector<double> terminal = RandomValues(8, 5);
  const RowMatrix q = ReturnsToGo(batch, terminal, false, kHorizon);
  LinearGaussianPolicy episodic = MakePolicy();
  LinearGaussianPolicy step = MakePolicy();
  auto a = EpisodicRepsUpdate(batch, terminal, RepsOptions{}, &episodic);
  auto b = StepRepsUpdate(batch, q, RepsOptions{}, &step);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  ExpectSamePolicy(episodic, step);
  EXPECT_EQ(a->eta, b->eta);
  EXPECT_EQ(a->kl, b->kl);
}

TEST(StepRepsUpdateTest, EachStepUsesItsOwnReturnsToGo) {
  const std::vector<Rollout> batch = MakeBatch(8, 6);
  const std::vector<double> terminal(8, 0.0);
  const RowMatrix q = ReturnsToGo(batch, terminal, true, kHorizon);
  LinearGaussianPolicy policy = MakePolicy();
  auto stats = StepRepsUpdate(batch, q, RepsOptions{}, &policy);
  ASSERT_TRUE(stats.ok());
  for (std::size_t t = 0; t < kHorizon; ++t) {
    std::vector<double> column(8);
    for (std::size_t i = 0; i < 8; ++i) {
      column[i] = q(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(t));
    }
    auto w = SolveRepsWeights(column, RepsOptions{}.epsilon);
    ASSERT_TRUE(w.ok());
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < 8; ++i) {
      mean += w->weights[i] * batch[i].feed_forward.row(static_cast<Eigen::Index>(t)).transpose();
    }
    EXPECT_NEAR((policy.mean(t) - mean).norm(), 0.0, 1e-14) << t;
  }
  // The steps see different returns-to-go, so the episodic update differs.
  LinearGaussianPolicy episodic = MakePolicy();
  std::vector<double> returns(8);
  for (std::size_t i = 0; i < 8; ++i) returns[i] = q(static_cast<Eigen::Index>(i), 0);
  ASSERT_TRUE(EpisodicRepsUpdate(batch, returns, RepsOptions{}, &episodic).ok());
  EXPECT_EQ(policy.mean(0), episodic.mean(0));
  EXPECT_NE(policy.mean(3), episodic.mean(3));
}

TEST(RepsUpdateTest, SamplesThatEndedEarlyDoNotInformLaterSteps) {
  // Lengths 4, 4, 2, 1: steps 0-1 use >= 3 samples, steps 2-3 only the two full ones.
  const std::vector<Rollout> batch = MakeBatch(4, 7, {4, 4, 2, 1});
  const std::vector<double> returns = {0.0, 1.0, 2.0, 3.0};
  for (RepsVariant variant : {RepsVariant::kEpisodic, RepsVariant::kStepBased}) {
    LinearGaussianPolicy policy = MakePolicy();
    const RowMatrix q = ReturnsToGo(batch, returns, false, kHorizon);
    auto stats = variant == RepsVariant::kEpisodic
                     ? EpisodicRepsUpdate(batch, returns, RepsOptions{}, &policy)
                     : StepRepsUpdate(batch, q, RepsOptions{}, &policy);
    ASSERT_TRUE(stats.ok());
    EXPECT_EQ(stats->updated_steps, kHorizon);
    // Step 3 is a weighted mean of samples 0 and 1 only.
    const Eigen::Vector2d k0 = batch[0].feed_forward.row(3).transpose();
    const Eigen::Vector2d k1 = batch[1].feed_forward.row(3).transpose();
    const Eigen::Vector2d d = policy.mean(3) - k0;
    const Eigen::Vector2d e = k1 - k0;
    EXPECT_NEAR(d.x() * e.y() - d.y() * e.x(), 0.0, 1e-12);  // on the segment's line
    const double lambda = d.dot(e) / e.squaredNorm();
    EXPECT_GT(lambda, 0.0);
    EXPECT_LT(lambda, 1.0);
  }
  // A step reached by fewer than two samples keeps its parameters.
  const std::vector<Rollout> short_batch = MakeBatch(3, 8, {4, 1, 1});
  LinearGaussianPolicy policy = MakePolicy();
  auto stats =
      EpisodicRepsUpdate(short_batch, std::vector<double>{0, 1, 2}, RepsOptions{}, &policy);
  ASSERT_TRUE(stats.ok());
  EXPECT_EQ(stats->updated_steps, 1u);
  EXPECT_EQ(policy.mean(2), Eigen::Vector2d(0, 0));
  EXPECT_EQ(policy.covariance(2), Eigen::Matrix2d::Identity());
}

TEST(RepsUpdateTest, DominantSampleKeepsCovarianceSymmetricPositiveDefinite) {
  const std::vector<Rollout> batch = MakeBatch(10, 9);
  std::vector<double> returns(10, -1e6);
  returns[4] = 1e6;  // weight ~1 at any allowed eta
  LinearGaussianPolicy policy = MakePolicy();
  RepsOptions options;
  options.epsilon = 50.0;  // unreachable: sharpest weights
  options.covariance_floor = 1e-4;
  ASSERT_TRUE(EpisodicRepsUpdate(batch, returns, options, &policy).ok());
  for (std::size_t t = 0; t < kHorizon; ++t) {
    const Eigen::MatrixXd& c = policy.covariance(t);
    EXPECT_EQ(c, c.transpose());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(c).info(), Eigen::Success);
    EXPECT_NEAR(c(0, 0), 1e-4, 1e-12);
    EXPECT_NEAR(
        (policy.mean(t) - batch[4].feed_forward.row(static_cast<Eigen::Index>(t)).transpose())
            .norm(),
        0.0, 1e-12);
  }
}

TEST(RepsUpdateTest, ErrorsLeaveThePolicyUnchanged) {
  const std::vector<Rollout> batch = MakeBatch(3, 10);
  LinearGaussianPolicy policy = MakePolicy();
  const LinearGaussianPolicy before = MakePolicy();
  EXPECT_EQ(EpisodicRepsUpdate(batch, std::vector<double>{1, 2}, RepsOptions{}, &policy)
                .status()
                .message(),
            "2 returns for 3 samples");
  EXPECT_EQ(EpisodicRepsUpdate(batch, std::vector<double>{1, NAN, 2}, RepsOptions{}, &policy)
                .status()
                .message(),
            "return 1 is not finite (nan)");
  EXPECT_EQ(EpisodicRepsUpdate({}, {}, RepsOptions{}, &policy).status().message(),
            "REPS update needs at least one sample");
  RowMatrix q = RowMatrix::Zero(3, kHorizon);
  q(1, 2) = NAN;
  EXPECT_EQ(StepRepsUpdate(batch, q, RepsOptions{}, &policy).status().message(),
            "time step 2: return 1 is not finite (nan)");
  EXPECT_FALSE(StepRepsUpdate(batch, RowMatrix::Zero(3, 2), RepsOptions{}, &policy).ok());
  std::vector<Rollout> bad = batch;
  bad[1].feed_forward.resize(2, 2);
  EXPECT_EQ(EpisodicRepsUpdate(bad, std::vector<double>{1, 2, 3}, RepsOptions{}, &policy)
                .status()
                .message(),
            "sample 1: feed-forward is 2x2, expected 4x2");
  RepsOptions no_floor;
  no_floor.covariance_floor = 0.0;
  EXPECT_FALSE(EpisodicRepsUpdate(batch, std::vector<double>{1, 2, 3}, no_floor, &policy).ok());
  ExpectSamePolicy(policy, before);
}

}  // namespace
}  // namespace tltl::rt
