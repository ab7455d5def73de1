// The 2-D arm example: forward kinematics against hand-computed poses, the dynamics' limits,
// the compiled task specs against the interpreter's meaning, and a short training run of each
// task that must improve the TLTL robustness.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "examples/arm2d/arm2d.h"
#include "runtime/spec_reward.h"
#include "runtime/trainer.h"
#include "task1.hpp"
#include "task2.hpp"

namespace tltl::examples {
namespace {

constexpr std::array<double, 3> kLinks = {0.5, 0.4, 0.3};

TEST(Arm2dKinematics, HandComputedPoses) {
  const double pi = std::numbers::pi;
  auto ee = ForwardKinematics(kLinks, {0, 0, 0});
  EXPECT_NEAR(ee.x(), 1.2, 1e-15);
  EXPECT_NEAR(ee.y(), 0.0, 1e-15);
  ee = ForwardKinematics(kLinks, {pi / 2, 0, 0});  // straight up
  EXPECT_NEAR(ee.x(), 0.0, 1e-15);
  EXPECT_NEAR(ee.y(), 1.2, 1e-15);
  ee = ForwardKinematics(kLinks, {0, pi / 2, 0});  // elbow up: (0.5, 0.7)
  EXPECT_NEAR(ee.x(), 0.5, 1e-15);
  EXPECT_NEAR(ee.y(), 0.7, 1e-15);
  ee = ForwardKinematics(kLinks, {0, pi / 2, pi / 2});  // (0.5 - 0.3, 0.4)
  EXPECT_NEAR(ee.x(), 0.2, 1e-15);
  EXPECT_NEAR(ee.y(), 0.4, 1e-15);
  ee = ForwardKinematics(kLinks, {pi, 0, 0});
  EXPECT_NEAR(ee.x(), -1.2, 1e-15);
}

TEST(Arm2dDynamics, VelocityAndJointLimits) {
  Arm2dConfig config;
  config.command_noise = 0;
  Arm2d arm(config);
  rt::Rng rng(1);
  Eigen::VectorXd s(8), next(8), action(3);
  arm.Reset(rng, s);
  EXPECT_DOUBLE_EQ(s[6], 1.2);
  action << 10, -1, 0.5;  // the first command is clipped to max_velocity
  arm.Step(s, action, rng, next);
  EXPECT_DOUBLE_EQ(next[3], config.max_velocity);
  EXPECT_DOUBLE_EQ(next[4], -1);
  EXPECT_DOUBLE_EQ(next[0], config.dt * config.max_velocity);
  auto ee = ForwardKinematics(config.links, {next[0], next[1], next[2]});
  EXPECT_DOUBLE_EQ(next[6], ee.x());
  EXPECT_DOUBLE_EQ(next[7], ee.y());
  // At a joint limit the achieved velocity is what the limit allows.
  s[1] = 2.59;
  action << 0, 2, 0;
  arm.Step(s, action, rng, next);
  EXPECT_DOUBLE_EQ(next[1], 2.6);
  EXPECT_NEAR(next[4], 0.01 / config.dt, 1e-12);
}

// Task 1 by hand: ee parked at the goal after visiting only free space satisfies phi1; a path
// through obstacle o2 = (0.95, 0.2) does not.
TEST(Arm2dSpecs, Task1OnConstructedTrajectories) {
  auto row = [](double x, double y) { return std::array<double, 8>{0, 0, 0, 0, 0, 0, x, y}; };
  std::vector<double> good, bad;
  for (auto [x, y] : {std::pair{1.2, 0.0}, {1.1, 0.5}, {0.7, 0.6}, {0.6, 0.6}, {0.6, 0.6}}) {
    auto r = row(x, y);
    good.insert(good.end(), r.begin(), r.end());
  }
  for (auto [x, y] : {std::pair{1.2, 0.0}, {0.95, 0.2}, {0.6, 0.6}}) {
    auto r = row(x, y);
    bad.insert(bad.end(), r.begin(), r.end());
  }
  EXPECT_GT(task1::phi1(good.data(), 5), 0);
  EXPECT_LT(task1::phi1(bad.data(), 3), 0);
  // Inside o2 the clearance atom is -r2 = -0.2 at the centre, scaled by its normalization.
  EXPECT_NEAR(task1::phi1(bad.data(), 3), -0.2 / task1::atoms[2].scale, 1e-12);
}

template <class Spec>
std::vector<double> Curve(std::size_t horizon, std::size_t iterations) {
  Arm2dConfig config;
  config.horizon = horizon;
  Arm2d arm(config);
  auto policy = rt::LinearGaussianPolicy::Create(horizon, 8, 3, Eigen::VectorXd::Zero(3),
                                                 0.16 * Eigen::MatrixXd::Identity(3, 3));
  EXPECT_TRUE(policy.ok());
  const auto reward = rt::SpecReward<Spec>(arm);
  EXPECT_TRUE(reward.ok()) << reward.status().message();
  rt::Objective objective;
  objective.reward = *reward;
  objective.robustness = objective.reward;
  rt::TrainerOptions options;
  options.iterations = iterations;
  options.num_samples = 20;
  options.seed = 3;
  options.num_threads = 2;
  options.progress.mode = rt::ProgressMode::kOff;
  rt::TrainResult result = rt::Train(arm, std::move(*policy), objective, options);
  EXPECT_TRUE(result.status.ok()) << result.status.message();
  std::vector<double> curve;
  for (const auto& it : result.history) curve.push_back(*it.mean_robustness);
  return curve;
}

// The arm with one extra state component: a user's environment that does not fit the spec.
class WideArm : public Arm2d {
 public:
  std::size_t state_dim() const { return 9; }
};

// Issue 15: the generated spec type checks the environment's state width.
TEST(Arm2dTraining, SpecRewardRejectsAnotherStateWidth) {
  EXPECT_TRUE(rt::SpecReward<task1::phi1_spec>(Arm2d()).ok());
  const auto reward = rt::SpecReward<task1::phi1_spec>(WideArm());
  ASSERT_FALSE(reward.ok());
  EXPECT_EQ(reward.status().message(),
            "spec formula phi1 reads states of 8 doubles, but the environment's state_dim is 9");
}

TEST(Arm2dTraining, Task1ImprovesRobustness) {
  auto curve = Curve<task1::phi1_spec>(200, 30);
  ASSERT_EQ(curve.size(), 30u);
  EXPECT_GT(curve.back(), curve.front() + 0.05) << curve.front() << " -> " << curve.back();
}

TEST(Arm2dTraining, Task2ImprovesRobustness) {
  auto curve = Curve<task2::phi2_spec>(500, 30);
  ASSERT_EQ(curve.size(), 30u);
  EXPECT_GT(curve.back(), curve.front()) << curve.front() << " -> " << curve.back();
}

}  // namespace
}  // namespace tltl::examples
