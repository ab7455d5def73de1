// Tests of the point-mass environment: dynamics, reward, done signal and reaching rewards.
#include "runtime/point_mass.h"

#include <cmath>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

static_assert(Environment<PointMass>);

PointMassConfig Noiseless() {
  PointMassConfig config;
  config.process_noise = 0.0;
  return config;
}

TEST(PointMassTest, ResetIsAtRestAtStart) {
  PointMassConfig config = Noiseless();
  config.start = Eigen::Vector2d(0.5, -0.5);
  const PointMass env(config);
  Rng rng(1);
  Eigen::VectorXd s(4);
  env.Reset(rng, s);
  EXPECT_EQ(s, Eigen::Vector4d(0.5, -0.5, 0, 0));
}

TEST(PointMassTest, StepFollowsTheDocumentedDynamics) {
  const PointMass env(Noiseless());
  Rng rng(1);
  Eigen::VectorXd next(4);
  const StepOutcome o =
      env.Step(Eigen::Vector4d(0.2, 0.3, 1.0, -1.0), Eigen::Vector2d(2.0, 0.0), rng, next);
  // v' = v + dt (a - damping v): 1 + 0.1 (2 - 1) = 1.1; -1 + 0.1 (0 + 1) = -0.9.
  EXPECT_NEAR(next[2], 1.1, 1e-15);
  EXPECT_NEAR(next[3], -0.9, 1e-15);
  EXPECT_NEAR(next[0], 0.2 + 0.1 * 1.1, 1e-15);
  EXPECT_NEAR(next[1], 0.3 - 0.1 * 0.9, 1e-15);
  EXPECT_NEAR(o.reward, -0.1 * std::hypot(next[0] - 1.0, next[1] - 1.0), 1e-15);
  EXPECT_FALSE(o.done);
}

TEST(PointMassTest, NoiseComesFromTheGivenStream) {
  const PointMass env{PointMassConfig{}};
  Eigen::VectorXd a(4), b(4), c(4);
  Rng r1(5), r2(5), r3(6);
  env.Step(Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), r1, a);
  env.Step(Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), r2, b);
  env.Step(Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), r3, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PointMassTest, DoneWhenLeavingTheBound) {
  PointMassConfig config = Noiseless();
  config.bound = 1.0;
  const PointMass env(config);
  Rng rng(1);
  Eigen::VectorXd next(4);
  EXPECT_FALSE(env.Step(Eigen::Vector4d(0.9, 0, 0, 0), Eigen::Vector2d(0, 0), rng, next).done);
  EXPECT_TRUE(env.Step(Eigen::Vector4d(0.9, 0, 2, 0), Eigen::Vector2d(0, 0), rng, next).done);
}

TEST(PointMassTest, TerminalRewardAndReachRobustness) {
  Trajectory t(4, 2, 2);
  t.Reset(Eigen::Vector4d(0, 0, 0, 0));
  t.Append(Eigen::Vector2d::Zero(), Eigen::Vector4d(0.95, 1.0, 0, 0));
  t.Append(Eigen::Vector2d::Zero(), Eigen::Vector4d(1.0, 0.5, 0, 0));
  const Eigen::Vector2d goal(1, 1);
  EXPECT_DOUBLE_EQ(PointMassTerminalReward(goal)(t), -0.5);
  EXPECT_NEAR(PointMassReachRobustness(goal, 0.1)(t), 0.05, 1e-15);
  EXPECT_LT(PointMassReachRobustness(goal, 0.01)(t), 0.0);
}

}  // namespace
}  // namespace tltl::rt
