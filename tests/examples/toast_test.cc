// The toast-placing example: Baxter's forward kinematics against hand-computed poses, the
// joint and gripper limits, the early end on a table collision, the comparison reward of
// eq. (16) on constructed states, the compiled spec against the reference interpreter
// (`tltlc eval`) and against the scene in toast.h, a hand-made joint path that satisfies the
// spec, and a short training run that must improve the TLTL robustness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "examples/toast/toast.h"
#include "runtime/policy_run.h"
#include "runtime/rollout_engine.h"
#include "runtime/spec_reward.h"
#include "runtime/trainer.h"
#include "toast.hpp"

namespace tltl::examples {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }
Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }

void ExpectNear(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double tol) {
  ASSERT_EQ(actual.rows(), expected.rows());
  ASSERT_EQ(actual.cols(), expected.cols());
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tol) << "actual\n"
                                                            << actual << "\nexpected\n"
                                                            << expected;
}

// All joints at 0: the arm stretched forward along +x. The offsets along the links add up:
// x = a1 + d3 + d5 + d7, z = d1 - a3 - a5, and the hand points along +x (R = Ry(pi/2)).
TEST(ToastKinematics, ZeroPose) {
  const Pose pose = BaxterForwardKinematics({0, 0, 0, 0, 0, 0, 0});
  ExpectNear(pose.position,
             Eigen::Vector3d(0.069 + 0.3644 + 0.3743 + 0.2295, 0, 0.2703 - 0.069 - 0.010), 1e-12);
  ExpectNear(pose.rotation, Ry(kPi / 2), 1e-12);
}

// s0 turns the whole arm about the vertical axis.
TEST(ToastKinematics, ShoulderYaw) {
  const Pose pose = BaxterForwardKinematics({kPi / 2, 0, 0, 0, 0, 0, 0});
  ExpectNear(pose.position, Eigen::Vector3d(0, 1.0372, 0.1913), 1e-12);
  ExpectNear(pose.rotation, Rz(kPi / 2) * Ry(kPi / 2), 1e-12);
}

// e1 = pi/2 bends the forearm straight down about the elbow axis (+y through the origin of
// frame 3 at (a1 + d3, 0, d1 - a3)); the forearm and hand, (d5 + d7, 0, -a5) from there,
// turn to (-a5, 0, -(d5 + d7)), and the hand points down: R = Ry(pi), rpy = (pi, 0, pi).
TEST(ToastKinematics, ElbowDown) {
  const Pose pose = BaxterForwardKinematics({0, 0, 0, kPi / 2, 0, 0, 0});
  ExpectNear(pose.position, Eigen::Vector3d(0.4334 - 0.010, 0, 0.2013 - 0.6038), 1e-12);
  ExpectNear(pose.rotation, Ry(kPi), 1e-12);
  EXPECT_NEAR(std::abs(pose.rpy[0]), kPi, 1e-12);
  EXPECT_NEAR(pose.rpy[1], 0, 1e-12);
  EXPECT_NEAR(std::abs(pose.rpy[2]), kPi, 1e-12);
}

// w2 spins the hand about its own axis (d7 lies on it): the position stays, R = R0 Rz(w2).
TEST(ToastKinematics, WristRoll) {
  const Pose pose = BaxterForwardKinematics({0, 0, 0, 0, 0, 0, 0.7});
  ExpectNear(pose.position, Eigen::Vector3d(1.0372, 0, 0.1913), 1e-12);
  ExpectNear(pose.rotation, Ry(kPi / 2) * Rz(0.7), 1e-12);
}

TEST(ToastKinematics, RollPitchYawInvertsTheConvention) {
  ExpectNear(RollPitchYaw(Rz(0.3) * Ry(-0.4) * Rx(1.1)), Eigen::Vector3d(1.1, -0.4, 0.3), 1e-12);
  ExpectNear(RollPitchYaw(Rz(-2.5) * Ry(1.2) * Rx(-3.0)), Eigen::Vector3d(-3.0, 1.2, -2.5), 1e-12);
  // Any pose: the rotation is orthonormal and rpy rebuilds it.
  const Pose pose = BaxterForwardKinematics({0.35, -0.6, 0.2, 1.2, -0.3, 0.97, 0.5});
  ExpectNear(pose.rotation * pose.rotation.transpose(), Eigen::Matrix3d::Identity(), 1e-12);
  ExpectNear(Rz(pose.rpy[2]) * Ry(pose.rpy[1]) * Rx(pose.rpy[0]), pose.rotation, 1e-12);
}

ToastConfig Noiseless() {
  ToastConfig config;
  config.command_noise = 0;
  return config;
}

TEST(ToastDynamics, StartPoseHoldsTheToastClosedAndPointsDown) {
  const Toast arm(Noiseless());
  rt::Rng rng(1);
  Eigen::VectorXd s(21);
  arm.Reset(rng, s);
  EXPECT_EQ(s[kGrip], 0);
  EXPECT_EQ(s.segment<7>(kDq).norm(), 0);
  const Pose pose = BaxterForwardKinematics(arm.config().start);
  ExpectNear(s.segment<3>(kEe), pose.position, 0);
  // Pointing down, above the table and outside the toaster and the slot.
  EXPECT_GT(std::abs(s[kRpy]), kPi - 0.01);
  EXPECT_LT(std::abs(s[kRpy + 1]), 0.01);
  EXPECT_GT(pose.position.z(), arm.config().scene.table_top + 0.3);
  EXPECT_FALSE(arm.config().scene.slot.Contains(pose.position));
  EXPECT_FALSE(arm.config().scene.toaster.Contains(pose.position));
}

TEST(ToastDynamics, VelocityAndJointLimits) {
  const ToastConfig config = Noiseless();
  const Toast arm(config);
  rt::Rng rng(1);
  Eigen::VectorXd s(21), next(21), action(8);
  arm.Reset(rng, s);
  action << 10, -1, 0.5, 0, -10, 0, 0, 0;  // joints 0 and 4 are clipped to their speed limits
  EXPECT_FALSE(arm.Step(s, action, rng, next).done);
  EXPECT_DOUBLE_EQ(next[kDq], 2.0);
  EXPECT_DOUBLE_EQ(next[kDq + 1], -1);
  EXPECT_DOUBLE_EQ(next[kDq + 4], -4.0);
  EXPECT_DOUBLE_EQ(next[kQ], config.start[0] + config.dt * 2.0);
  EXPECT_DOUBLE_EQ(next[kQ + 4], config.start[4] - config.dt * 4.0);
  Joints q;
  for (std::size_t j = 0; j < 7; ++j) q[j] = next[static_cast<Eigen::Index>(j)];
  const Pose pose = BaxterForwardKinematics(q);
  ExpectNear(next.segment<3>(kEe), pose.position, 0);
  ExpectNear(next.segment<3>(kRpy), pose.rpy, 0);
  // At a joint limit the joint stops there, and dq is the velocity achieved.
  for (std::size_t j = 0; j < 7; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    s.setZero();
    s[i] = kBaxterUpper[j] - 0.01;
    action.setZero();
    action[i] = 1;
    arm.Step(s, action, rng, next);
    EXPECT_DOUBLE_EQ(next[i], kBaxterUpper[j]) << "joint " << j;
    EXPECT_NEAR(next[kDq + j], 0.01 / config.dt, 1e-9) << "joint " << j;
    s[i] = kBaxterLower[j] + 0.02;
    action[i] = -1;
    arm.Step(s, action, rng, next);
    EXPECT_DOUBLE_EQ(next[i], kBaxterLower[j]) << "joint " << j;
    EXPECT_NEAR(next[kDq + j], -0.02 / config.dt, 1e-9) << "joint " << j;
  }
  EXPECT_EQ(kBaxterLower[3], -0.05);
  EXPECT_EQ(kBaxterUpper[1], 1.047);
}

TEST(ToastDynamics, GripperFollowsTheCommandAtItsRate) {
  const ToastConfig config = Noiseless();
  ASSERT_EQ(config.dt * config.gripper_rate, 40);
  const Toast arm(config);
  rt::Rng rng(1);
  Eigen::VectorXd s(21), next(21), action = Eigen::VectorXd::Zero(8);
  arm.Reset(rng, s);
  std::vector<double> opening;
  for (double command : {130.0, 130.0, 100.0, 100.0, 70.0, -20.0, -20.0, 0.0}) {
    action[7] = command;
    arm.Step(s, action, rng, next);
    opening.push_back(next[kGrip]);
    s = next;
  }
  // Up by 40 per step to the command clipped to 100, down to 70, then to 0 (clipped).
  EXPECT_EQ(opening, (std::vector<double>{40, 80, 100, 100, 70, 30, 0, 0}));
}

// Commanding s1 (the shoulder pitch) down at full speed drives the hand into the table: the
// episode ends at the first state below the table top, after about 8 of 100 steps.
rt::LinearGaussianPolicy ShoulderDown() {
  Eigen::VectorXd down = Eigen::VectorXd::Zero(8);
  down[1] = 2;
  auto policy =
      rt::LinearGaussianPolicy::Create(100, 21, 8, down, 1e-12 * Eigen::MatrixXd::Identity(8, 8));
  EXPECT_TRUE(policy.ok());
  return std::move(*policy);
}

rt::Trajectory CollisionRun(const Toast& arm) {
  rt::Rng rng(7);
  rt::Rollout rollout;
  EXPECT_TRUE(rt::RolloutOne(arm, ShoulderDown(), rng, &rollout).ok());
  return rollout.trajectory;
}

TEST(ToastDynamics, TableCollisionEndsTheEpisode) {
  const ToastConfig config = Noiseless();
  const Toast arm(config);
  const rt::Trajectory trajectory = CollisionRun(arm);
  EXPECT_TRUE(trajectory.done());
  ASSERT_LT(trajectory.num_steps(), config.horizon);
  ASSERT_GE(trajectory.num_steps(), 2u);
  const std::size_t last = trajectory.num_states() - 1;
  EXPECT_LT(trajectory.state(last)[kEe + 2], config.scene.table_top);
  for (std::size_t t = 0; t < last; ++t) {
    EXPECT_GE(trajectory.state(t)[kEe + 2], config.scene.table_top) << "t = " << t;
  }
  // The spec sees the collision: G !table is violated.
  EXPECT_LT(toast::phi(trajectory.states_data(), trajectory.num_states()), 0);
  // The runtime's mean-policy runner stops there too.
  rt::PolicyRunOptions options;
  options.episodes = 1;
  const auto runs = rt::RunPolicy(arm, ShoulderDown(), nullptr, options);
  ASSERT_TRUE(runs.ok()) << runs.status().message();
  EXPECT_TRUE(runs->trajectories[0].done());
  EXPECT_EQ(runs->trajectories[0].num_steps(), trajectory.num_steps());
}

TEST(ToastPolicy, RelativeGripperReadsTheOpening) {
  ToastConfig config;
  auto policy = InitialToastPolicy(config, {});
  ASSERT_TRUE(policy.ok());
  Eigen::VectorXd s = Eigen::VectorXd::Zero(21), action(8);
  s[kGrip] = 25;
  policy->MeanAction(0, s, action);
  EXPECT_EQ(action[7], 25 + ToastPolicyOptions{}.gripper_mean);
  EXPECT_EQ(action.head<7>().norm(), 0);
  ToastPolicyOptions absolute;
  absolute.relative_gripper = false;
  absolute.gripper_mean = 0;
  policy = InitialToastPolicy(config, absolute);
  ASSERT_TRUE(policy.ok());
  policy->MeanAction(0, s, action);
  EXPECT_EQ(action[7], 0);
  EXPECT_DOUBLE_EQ(policy->covariance(5)(7, 7), 100);
  EXPECT_DOUBLE_EQ(policy->covariance(5)(0, 0), 0.09);
}

std::array<double, 21> StateAt(const Eigen::Vector3d& p, double grip) {
  std::array<double, 21> s{};
  s[kEe] = p.x();
  s[kEe + 1] = p.y();
  s[kEe + 2] = p.z();
  s[kRpy] = kPi;
  s[kGrip] = grip;
  return s;
}

rt::Trajectory MakeTrajectory(const std::vector<std::array<double, 21>>& states) {
  rt::Trajectory trajectory(21, 8);
  trajectory.Reset(Eigen::Map<const Eigen::VectorXd>(states[0].data(), 21));
  for (std::size_t t = 1; t < states.size(); ++t) {
    trajectory.Append(Eigen::VectorXd::Zero(8),
                      Eigen::Map<const Eigen::VectorXd>(states[t].data(), 21));
  }
  return trajectory;
}

// Slot centre (0.68, 0, -0.09), toaster centre (0.68, 0, -0.24): 0.15 apart.
TEST(ToastPaperReward, StepRewardOnConstructedStates) {
  const ToastScene scene;
  const PaperRewardOptions options{.c1 = 2, .c2 = 0.5, .c3 = 0.01, .reach_radius = 0.03};
  ExpectNear(scene.slot.center(), Eigen::Vector3d(0.68, 0, -0.09), 1e-15);
  ExpectNear(scene.toaster.center(), Eigen::Vector3d(0.68, 0, -0.24), 1e-15);
  auto at_slot = StateAt(scene.slot.center(), 20);
  EXPECT_NEAR(PaperStepReward(scene, options, at_slot.data(), false), 0.5 * 0.15 - 0.2, 1e-12);
  EXPECT_NEAR(PaperStepReward(scene, options, at_slot.data(), true), 0.5 * 0.15 - 0.8, 1e-12);
  // 0.1 above the slot centre: d_slot = 0.1, d_toaster = 0.25.
  auto above = StateAt(scene.slot.center() + Eigen::Vector3d(0, 0, 0.1), 100);
  EXPECT_NEAR(PaperStepReward(scene, options, above.data(), false), -0.2 + 0.125 - 1, 1e-12);
  EXPECT_NEAR(PaperStepReward(scene, options, above.data(), true), -0.2 + 0.125, 1e-12);
}

TEST(ToastPaperReward, ReturnSwitchesAfterTheSlotIsReachedAndHoldsTheLastState) {
  const ToastScene scene;
  const PaperRewardOptions options{.c1 = 1, .c2 = 0, .c3 = 0.01, .reach_radius = 0.03};
  const Eigen::Vector3d c = scene.slot.center();
  const Eigen::Vector3d near = c + Eigen::Vector3d(0.02, 0, 0);  // within 0.03
  const Eigen::Vector3d far = c + Eigen::Vector3d(0, 0.2, 0);
  // s0 far, s1 near with the gripper closed, s2 near and open, s3 far and open.
  rt::Trajectory trajectory =
      MakeTrajectory({StateAt(far, 0), StateAt(near, 0), StateAt(near, 100), StateAt(far, 100)});
  // r1: not yet reached (only s0 was seen): -0.02 - 0; r2: reached at s1: -0.02 - 0;
  // r3: -0.2 - 0. Horizon 3.
  EXPECT_NEAR(PaperReturn(scene, options, 3, trajectory), -0.02 - 0.02 - 0.2, 1e-12);
  // Open at s1 (before the slot was reached) and closed at s2 (after) is wrong twice.
  rt::Trajectory wrong = MakeTrajectory({StateAt(far, 0), StateAt(near, 100), StateAt(near, 0)});
  EXPECT_NEAR(PaperReturn(scene, options, 2, wrong), (-0.02 - 1) + (-0.02 - 1), 1e-12);
  // An episode that ended after 1 step of a horizon of 4: s1 is scored 4 times.
  rt::Trajectory short_run = MakeTrajectory({StateAt(far, 0), StateAt(far, 50)});
  EXPECT_NEAR(PaperReturn(scene, options, 4, short_run), 4 * (-0.2 - 0.5), 1e-12);
}

// The constants of toast.tltl are the numbers of ToastScene.
TEST(ToastSpec, SceneMatchesTheSpec) {
  std::ifstream in(TLTL_TOAST_SPEC);
  ASSERT_TRUE(in) << TLTL_TOAST_SPEC;
  std::stringstream text;
  text << in.rdbuf();
  const std::string spec = text.str();
  auto constant = [&](const std::string& name) {
    std::smatch m;
    const std::regex re("const " + name + R"( = \[?([-0-9., ]+)\]?)");
    EXPECT_TRUE(std::regex_search(spec, m, re)) << name;
    std::vector<double> values;
    std::stringstream list(m[1].str());
    for (std::string item; std::getline(list, item, ',');) values.push_back(std::stod(item));
    return values;
  };
  const ToastScene scene;
  auto vec = [](const Eigen::Vector3d& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  EXPECT_EQ(constant("table_top"), std::vector<double>{scene.table_top});
  EXPECT_EQ(constant("toaster_lo"), vec(scene.toaster.lo));
  EXPECT_EQ(constant("toaster_hi"), vec(scene.toaster.hi));
  EXPECT_EQ(constant("slot_lo"), vec(scene.slot.lo));
  EXPECT_EQ(constant("slot_hi"), vec(scene.slot.hi));
}

// A hand-made plan: joints move at constant speed from the start pose to `goal` (hand in the
// slot, pointing down) in 10 steps, rest 10 steps and move back up; the gripper is commanded
// open on the step that enters the slot. (The hand must leave the slot before the end: in the
// last state `X G open` is false, so `slot -> X G open` fails there.)
rt::Trajectory HandPath(int open_shift) {
  const ToastConfig config = Noiseless();
  const Toast arm(config);
  const Joints goal = {0, -0.55, 0, 1.3, 0, 0.82, 0};
  const std::size_t arrive = 10;
  rt::Rng rng(1);
  Eigen::VectorXd s(21), next(21), action(8);
  arm.Reset(rng, s);
  rt::Trajectory trajectory(21, 8);
  trajectory.Reset(s);
  // The step whose next state is the first in the slot, found by a dry run.
  std::size_t entry = config.horizon;
  for (int pass = 0; pass < 2; ++pass) {
    arm.Reset(rng, s);
    trajectory.Reset(s);
    for (std::size_t t = 0; t < config.horizon; ++t) {
      for (std::size_t j = 0; j < 7; ++j) {
        const double speed = (goal[j] - config.start[j]) / (arrive * config.dt);
        action[static_cast<Eigen::Index>(j)] = t < arrive       ? speed
                                               : t < 2 * arrive ? 0
                                               : t < 3 * arrive ? -speed
                                                                : 0;
      }
      action[7] = static_cast<long>(t) >= static_cast<long>(entry) + open_shift ? 100 : 0;
      arm.Step(s, action, rng, next);
      trajectory.Append(action, next);
      if (pass == 0 && entry == config.horizon &&
          config.scene.slot.Contains(next.segment<3>(kEe))) {
        entry = t;
      }
      s = next;
    }
  }
  EXPECT_LT(entry, arrive);
  return trajectory;
}

TEST(ToastSpec, HandMadePathSatisfiesTheSpec) {
  const rt::Trajectory good = HandPath(0);
  EXPECT_TRUE(ToastScene{}.slot.Contains(good.state(15).segment<3>(kEe)));
  EXPECT_FALSE(ToastScene{}.slot.Contains(good.state(good.num_states() - 1).segment<3>(kEe)));
  const double rho = toast::phi(good.states_data(), good.num_states());
  EXPECT_GT(rho, 0.002);
  // Opening two steps late breaks `G (slot -> X G open)`, two steps early `closed U slot`.
  EXPECT_LT(toast::phi(HandPath(2).states_data(), HandPath(2).num_states()), 0);
  EXPECT_LT(toast::phi(HandPath(-2).states_data(), HandPath(-2).num_states()), 0);
}

// Runs `tltlc eval` on the trajectory and returns the value it prints.
double Interpret(const rt::Trajectory& trajectory, const std::string& name) {
  const std::string csv = ::testing::TempDir() + "toast_" + name + ".csv";
  {
    std::ofstream out(csv);
    out.precision(17);
    for (std::size_t t = 0; t < trajectory.num_states(); ++t) {
      for (std::size_t k = 0; k < 21; ++k) {
        out << (k ? "," : "") << trajectory.state(t)[static_cast<Eigen::Index>(k)];
      }
      out << '\n';
    }
  }
  const std::string command =
      std::string(TLTL_TLTLC) + " eval " + TLTL_TOAST_SPEC + " " + csv + " --formula phi";
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (pipe == nullptr) return std::nan("");
  char buffer[128] = {};
  const bool read = std::fgets(buffer, sizeof buffer, pipe) != nullptr;
  EXPECT_EQ(pclose(pipe), 0) << command;
  EXPECT_TRUE(read) << command;
  return std::strtod(buffer, nullptr);
}

TEST(ToastSpec, KernelAgreesWithTheInterpreter) {
  const Toast arm;
  auto policy = InitialToastPolicy(arm.config(), {});
  ASSERT_TRUE(policy.ok());
  std::vector<std::pair<std::string, rt::Trajectory>> cases = {{"hand", HandPath(0)},
                                                               {"late", HandPath(2)},
                                                               {"early", HandPath(-2)},
                                                               {"collision", CollisionRun(arm)}};
  for (std::uint64_t i = 0; i < 3; ++i) {
    rt::Rng rng = rt::Rng::ForSample(5, 0, i);
    rt::Rollout rollout;
    ASSERT_TRUE(rt::RolloutOne(arm, *policy, rng, &rollout).ok());
    cases.emplace_back("random" + std::to_string(i), rollout.trajectory);
  }
  for (const auto& [name, trajectory] : cases) {
    const double kernel = toast::phi(trajectory.states_data(), trajectory.num_states());
    const double reference = Interpret(trajectory, name);
    EXPECT_NEAR(kernel, reference, 1e-12 * std::max(1.0, std::abs(reference))) << name;
  }
}

TEST(ToastTraining, ShortRunImprovesRobustness) {
  const Toast arm;
  auto policy = InitialToastPolicy(arm.config(), {});
  ASSERT_TRUE(policy.ok());
  rt::Objective objective;
  const auto reward = rt::SpecReward<toast::phi_spec>(arm);
  ASSERT_TRUE(reward.ok()) << reward.status().message();
  objective.reward = *reward;
  objective.robustness = objective.reward;
  rt::TrainerOptions options;
  options.iterations = 12;
  options.num_samples = 10;
  options.seed = 1;
  options.num_threads = 2;
  options.reps.covariance_floor = 1e-2;
  options.progress.mode = rt::ProgressMode::kOff;
  const rt::TrainResult result = rt::Train(arm, std::move(*policy), objective, options);
  ASSERT_TRUE(result.status.ok()) << result.status.message();
  ASSERT_EQ(result.history.size(), 12u);
  const double first = *result.history.front().mean_robustness;
  const double last = *result.history.back().mean_robustness;
  EXPECT_GT(last, first + 0.02) << first << " -> " << last;
}

}  // namespace
}  // namespace tltl::examples
