// The gradient learner of the 2-D arm: the BPTT gradient against central finite differences,
// the derivative at the clips, Adam on a quadratic, and short learner runs that must improve.
// Most tests use a hand-written smooth objective (a soft maximum over time of minus a
// distance); the last ones use the smooth kernel tltlc generates for task 1.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "examples/arm2d/arm2d.h"
#include "examples/arm2d/arm2d_gradient.h"
#include "runtime/adam.h"
#include "runtime/policy_run.h"
#include "runtime/rng.h"
#include "task1.hpp"

namespace tltl::examples {
namespace {

// The mean robustness of 5 noisy runs of the policy's mean actions (seed 1), by RunPolicy.
double MeanPolicyRobustness(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                            rt::KernelFn kernel) {
  rt::PolicyRunOptions options;
  options.episodes = 5;
  options.seed = 1;
  const auto runs = rt::RunPolicy(arm, policy, rt::KernelReward(kernel, 8), options);
  EXPECT_TRUE(runs.ok()) << runs.status().message();
  return runs.ok() ? runs->mean_robustness : -1e9;
}

constexpr double kGoal[2] = {0.6, 0.6};
constexpr double kWeight = 0.01;  // of the joint-angle and velocity terms

// d_t = |ee_t - goal|^2 + kWeight (|q_t|^2 + |dq_t|^2): every state entry matters.
double Cost(const double* s) {
  double d = 0;
  for (int j = 0; j < 6; ++j) d += kWeight * s[j] * s[j];
  for (int j = 0; j < 2; ++j) d += (s[6 + j] - kGoal[j]) * (s[6 + j] - kGoal[j]);
  return d;
}

// rho = (1/beta) log sum_t exp(-beta d_t), the soft maximum of -d_t, and its gradient.
double SoftReach(const double* states, std::size_t n, double beta, double* grad, double*) {
  double best = -1e300;
  for (std::size_t t = 0; t < n; ++t) best = std::max(best, -Cost(states + 8 * t));
  double sum = 0;
  for (std::size_t t = 0; t < n; ++t) sum += std::exp(beta * (-Cost(states + 8 * t) - best));
  for (std::size_t t = 0; t < n; ++t) {
    const double* s = states + 8 * t;
    const double w = std::exp(beta * (-Cost(s) - best)) / sum;
    for (int j = 0; j < 6; ++j) grad[8 * t + j] = -w * 2 * kWeight * s[j];
    for (int j = 0; j < 2; ++j) grad[8 * t + 6 + j] = -w * 2 * (s[6 + j] - kGoal[j]);
  }
  return best + std::log(sum) / beta;
}

// The exact version: max_t -d_t.
double HardReach(const double* states, std::size_t n) {
  double best = -1e300;
  for (std::size_t t = 0; t < n; ++t) best = std::max(best, -Cost(states + 8 * t));
  return best;
}

rt::LinearGaussianPolicy ZeroPolicy(std::size_t horizon) {
  auto policy = rt::LinearGaussianPolicy::Create(horizon, 8, 3, Eigen::VectorXd::Zero(3),
                                                 0.16 * Eigen::MatrixXd::Identity(3, 3));
  EXPECT_TRUE(policy.ok());
  return std::move(policy).value();
}

rt::RowMatrix Normals(std::size_t rows, std::uint64_t seed) {
  rt::Rng rng(seed);
  rt::RowMatrix m(static_cast<Eigen::Index>(rows), 3);
  for (Eigen::Index t = 0; t < m.rows(); ++t) {
    for (Eigen::Index j = 0; j < 3; ++j) m(t, j) = rng.Normal();
  }
  return m;
}

TEST(ArmGradient, KinematicsJacobianMatchesFiniteDifferences) {
  const std::array<double, 3> links = {0.5, 0.4, 0.3}, q = {0.3, -0.7, 1.1};
  const auto jacobian = ForwardKinematicsJacobian(links, q);
  const double h = 1e-6;
  for (std::size_t j = 0; j < 3; ++j) {
    auto plus = q, minus = q;
    plus[j] += h;
    minus[j] -= h;
    const Eigen::Vector2d fd =
        (ForwardKinematics(links, plus) - ForwardKinematics(links, minus)) / (2 * h);
    EXPECT_NEAR(fd.x(), jacobian(0, static_cast<Eigen::Index>(j)), 1e-9);
    EXPECT_NEAR(fd.y(), jacobian(1, static_cast<Eigen::Index>(j)), 1e-9);
  }
}

// With the noise drawn from an Rng in row order, the model is the environment, bit for bit.
TEST(ArmGradient, ForwardModelIsTheEnvironment) {
  Arm2dConfig config;
  config.horizon = 80;
  const Arm2d arm(config);
  const auto policy = ZeroPolicy(config.horizon);
  const rt::RowMatrix k = 1.5 * Normals(config.horizon, 5);  // some commands clip
  ArmTape tape;
  ArmForward(arm, policy, k, Normals(config.horizon, 9), &tape);
  rt::Rng rng(9);
  Eigen::VectorXd s = tape.states.row(0).transpose(), next(8);
  for (Eigen::Index t = 0; t < static_cast<Eigen::Index>(config.horizon); ++t) {
    arm.Step(s, k.row(t).transpose(), rng, next);
    for (Eigen::Index i = 0; i < 8; ++i) ASSERT_EQ(next[i], tape.states(t + 1, i)) << t;
    s = next;
  }
}

// Central finite differences of the rollout's objective with respect to k_t, for every
// `stride`-th t (the other rows are copied from `gradient`, so they compare equal).
rt::RowMatrix FiniteDifferences(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                                const SmoothObjective& objective, double beta,
                                const rt::RowMatrix& k, const rt::RowMatrix& noise, double h,
                                const rt::RowMatrix& gradient, Eigen::Index stride = 1) {
  rt::RowMatrix fd = gradient, unused;
  for (Eigen::Index t = 0; t < k.rows(); t += stride) {
    for (Eigen::Index j = 0; j < 3; ++j) {
      rt::RowMatrix plus = k, minus = k;
      plus(t, j) += h;
      minus(t, j) -= h;
      const double up = SmoothValueAndGradient(arm, policy, objective, beta, plus, noise, &unused);
      const double down =
          SmoothValueAndGradient(arm, policy, objective, beta, minus, noise, &unused);
      fd(t, j) = (up - down) / (2 * h);
    }
  }
  return fd;
}

void ExpectGradientMatches(bool with_gains) {
  Arm2dConfig config;
  config.horizon = 40;
  const Arm2d arm(config);
  auto policy = ZeroPolicy(config.horizon);
  if (with_gains) {
    rt::Rng rng(11);
    for (std::size_t t = 0; t < config.horizon; ++t) {
      Eigen::MatrixXd gain(3, 8);
      for (Eigen::Index i = 0; i < gain.size(); ++i) gain.data()[i] = 0.05 * rng.Normal();
      ASSERT_TRUE(policy.SetGain(t, gain).ok());
    }
  }
  const rt::RowMatrix k = 0.5 * Normals(config.horizon, 3);
  const rt::RowMatrix noise = Normals(config.horizon, 4);
  const SmoothObjective objective{&SoftReach, nullptr};
  const double beta = 20;
  rt::RowMatrix gradient;
  SmoothValueAndGradient(arm, policy, objective, beta, k, noise, &gradient);
  // Away from the clips: no command within 0.05 of the velocity limit, no joint near a limit.
  ArmTape tape;
  ArmForward(arm, policy, k, noise, &tape);
  ASSERT_LT(tape.commands.cwiseAbs().maxCoeff(), config.max_velocity - 0.05);
  ASSERT_LT(tape.states.leftCols(3).cwiseAbs().maxCoeff(), 2.5);
  const rt::RowMatrix fd =
      FiniteDifferences(arm, policy, objective, beta, k, noise, 1e-6, gradient);
  ASSERT_GT(gradient.norm(), 1e-3);
  EXPECT_LT((fd - gradient).norm() / gradient.norm(), 1e-5);
  const double scale = gradient.cwiseAbs().maxCoeff();
  for (Eigen::Index t = 0; t < k.rows(); ++t) {
    for (Eigen::Index j = 0; j < 3; ++j) {
      EXPECT_NEAR(fd(t, j), gradient(t, j), 1e-5 * scale) << "t " << t << " joint " << j;
    }
  }
}

TEST(ArmGradient, MatchesFiniteDifferences) { ExpectGradientMatches(false); }

TEST(ArmGradient, MatchesFiniteDifferencesWithFeedbackGains) { ExpectGradientMatches(true); }

// Beyond a clip the derivative is zero: a command past max_velocity, and a joint pushed past
// its limit, pass no gradient to their k_t.
TEST(ArmGradient, ZeroDerivativeBeyondTheClips) {
  Arm2dConfig config;
  config.horizon = 20;
  config.command_noise = 0;
  config.joint_limit = {3.1416, 0.3, 2.6};  // joint 1 reaches its limit after 3 steps at 2 rad/s
  const Arm2d arm(config);
  const auto policy = ZeroPolicy(config.horizon);
  rt::RowMatrix k = rt::RowMatrix::Constant(config.horizon, 3, 0.5);
  k(4, 0) = 3.0;            // clipped to 2 rad/s
  k.col(1).setConstant(2);  // joint 1: 0.1 per step, clipped at 0.3 from step 3 on
  rt::RowMatrix gradient;
  SmoothValueAndGradient(arm, policy, {&SoftReach, nullptr}, 20, k, {}, &gradient);
  EXPECT_EQ(gradient(4, 0), 0.0);
  EXPECT_NE(gradient(3, 0), 0.0);
  EXPECT_NE(gradient(0, 1), 0.0);
  for (Eigen::Index t = 3; t < 20; ++t) EXPECT_EQ(gradient(t, 1), 0.0) << t;
}

TEST(Adam, RejectsBadOptions) {
  EXPECT_FALSE(rt::Adam::Create(0, {}).ok());
  EXPECT_FALSE(rt::Adam::Create(2, {.learning_rate = 0}).ok());
  EXPECT_FALSE(rt::Adam::Create(2, {.learning_rate = 0.1, .beta1 = 1}).ok());
  EXPECT_FALSE(rt::Adam::Create(2, {.learning_rate = 0.1, .beta2 = -0.1}).ok());
  EXPECT_FALSE(rt::Adam::Create(2, {.learning_rate = 0.1, .epsilon = 0}).ok());
  auto adam = rt::Adam::Create(2, {.learning_rate = 0.1});
  ASSERT_TRUE(adam.ok());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  EXPECT_FALSE(adam->Step(Eigen::VectorXd::Zero(3), x).ok());
  EXPECT_FALSE(adam->Step(Eigen::Vector2d(1, NAN), x).ok());
  EXPECT_EQ(adam->steps(), 0u);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(2));
}

// The first step moves every coordinate by learning_rate against the gradient's sign.
TEST(Adam, FirstStepIsTheLearningRate) {
  auto adam = rt::Adam::Create(3, {.learning_rate = 0.1, .epsilon = 1e-12});
  ASSERT_TRUE(adam.ok());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  ASSERT_TRUE(adam->Ascend(Eigen::Vector3d(1e-3, -5, 200), x).ok());
  EXPECT_NEAR(x[0], 0.1, 1e-9);
  EXPECT_NEAR(x[1], -0.1, 1e-9);
  EXPECT_NEAR(x[2], 0.1, 1e-9);
}

// f(x) = 1/2 sum_i a_i (x_i - c_i)^2 with curvatures over four orders of magnitude.
TEST(Adam, ConvergesOnAQuadratic) {
  const Eigen::Vector4d a(100, 1, 0.1, 0.01), c(1, -2, 3, 0.5);
  auto adam = rt::Adam::Create(4, {.learning_rate = 0.05});
  ASSERT_TRUE(adam.ok());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::VectorXd g = a.cwiseProduct(x - c);
    ASSERT_TRUE(adam->Step(g, x).ok());
  }
  EXPECT_LT((x - c).cwiseAbs().maxCoeff(), 1e-3) << x.transpose();
}

TEST(BetaSchedule, IsGeometric) {
  EXPECT_DOUBLE_EQ(BetaSchedule(10, 1000, 0, 5), 10);
  EXPECT_NEAR(BetaSchedule(10, 1000, 2, 5), 100, 1e-9);
  EXPECT_NEAR(BetaSchedule(10, 1000, 4, 5), 1000, 1e-9);
  EXPECT_DOUBLE_EQ(BetaSchedule(10, 1000, 0, 1), 10);
}

GradientLearnerOptions ShortRun(std::size_t rollouts) {
  GradientLearnerOptions options;
  options.iterations = 60;
  options.rollouts = rollouts;
  options.beta_start = 20;
  options.beta_end = 200;
  options.adam.learning_rate = 0.05;
  options.seed = 7;
  options.robustness = &HardReach;
  return options;
}

TEST(GradientLearner, ShortRunImprovesTheRobustness) {
  Arm2dConfig config;
  config.horizon = 60;
  const Arm2d arm(config);
  const SmoothObjective objective{&SoftReach, nullptr};
  for (std::size_t rollouts : {0u, 2u}) {
    GradientResult result = TrainGradient(arm, ZeroPolicy(60), objective, ShortRun(rollouts));
    ASSERT_TRUE(result.status.ok()) << result.status.message();
    ASSERT_EQ(result.history.size(), 60u);
    const double before = *result.history.front().robustness;
    const double after = *result.history.back().robustness;
    EXPECT_GT(after, before + 0.3) << before << " -> " << after;
    EXPECT_EQ(result.history.front().env_steps, std::max<std::size_t>(rollouts, 1) * 60);
    // The learned mean policy, run on the noisy arm, reaches close to the goal.
    const double eval = MeanPolicyRobustness(arm, result.policy, &HardReach);
    EXPECT_GT(eval, -0.05) << eval;
  }
}

TEST(GradientLearner, DoesNotDependOnTheThreadCount) {
  Arm2dConfig config;
  config.horizon = 40;
  const Arm2d arm(config);
  GradientLearnerOptions options = ShortRun(4);
  options.iterations = 10;
  GradientResult one = TrainGradient(arm, ZeroPolicy(40), {&SoftReach, nullptr}, options);
  options.num_threads = 2;
  GradientResult two = TrainGradient(arm, ZeroPolicy(40), {&SoftReach, nullptr}, options);
  ASSERT_TRUE(one.status.ok() && two.status.ok());
  for (std::size_t t = 0; t < 40; ++t) EXPECT_EQ(one.policy.mean(t), two.policy.mean(t)) << t;
}

TEST(GradientLearner, RejectsBadInput) {
  const Arm2d arm;  // horizon 200
  const SmoothObjective objective{&SoftReach, nullptr};
  EXPECT_FALSE(TrainGradient(arm, ZeroPolicy(50), objective, {}).status.ok());
  EXPECT_FALSE(TrainGradient(arm, ZeroPolicy(200), {}, {}).status.ok());
  GradientLearnerOptions options;
  options.beta_start = 0;
  EXPECT_FALSE(TrainGradient(arm, ZeroPolicy(200), objective, options).status.ok());
}

double Phi1(const double* s, std::size_t n) { return task1::phi1(s, n); }
double Phi1Smooth(const double* s, std::size_t n, double beta, double* grad, double* work) {
  return task1::phi1_smooth_grad(s, n, beta, grad, work);
}
std::size_t Phi1Work(std::size_t n) { return task1::phi1_grad_work_size(n); }

// The same check through the generated kernel of task 1 (every 7th step of 120, to stay fast
// under the sanitizers).
TEST(ArmGradient, MatchesFiniteDifferencesOnTask1) {
  Arm2dConfig config;
  config.horizon = 120;
  const Arm2d arm(config);
  const auto policy = ZeroPolicy(120);
  const rt::RowMatrix k = 0.4 * Normals(120, 21);
  const rt::RowMatrix noise = Normals(120, 22);
  const SmoothObjective objective{&Phi1Smooth, &Phi1Work};
  rt::RowMatrix gradient;
  const double beta = 50;
  SmoothValueAndGradient(arm, policy, objective, beta, k, noise, &gradient);
  ArmTape tape;
  ArmForward(arm, policy, k, noise, &tape);
  ASSERT_LT(tape.commands.cwiseAbs().maxCoeff(), 1.95);
  ASSERT_LT(tape.states.leftCols(3).cwiseAbs().maxCoeff(), 2.5);
  const rt::RowMatrix fd =
      FiniteDifferences(arm, policy, objective, beta, k, noise, 1e-6, gradient, 7);
  ASSERT_GT(gradient.norm(), 1e-4);
  EXPECT_LT((fd - gradient).norm() / gradient.norm(), 1e-5);
}

// From the initial policy of tltl_arm2d_train, 60 iterations on the generated smooth phi1
// raise the exact robustness of the mean policy on the noisy arm.
TEST(GradientLearner, ShortRunOnTask1Improves) {
  const Arm2d arm;
  GradientLearnerOptions options;
  options.iterations = 60;
  options.robustness = &Phi1;
  const double before = MeanPolicyRobustness(arm, ZeroPolicy(200), &Phi1);
  GradientResult result = TrainGradient(arm, ZeroPolicy(200), {&Phi1Smooth, &Phi1Work}, options);
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  const double after = MeanPolicyRobustness(arm, result.policy, &Phi1);
  EXPECT_GT(after, before + 0.1) << before << " -> " << after;
}

}  // namespace
}  // namespace tltl::examples
