// The toast-placing arm: Baxter's forward kinematics, one step of the velocity-controlled
// dynamics with the rate-limited gripper, and the comparison reward of eq. (16).
#include "examples/toast/toast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

namespace tltl::examples {
namespace {

// One standard DH link: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d DhLink(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

Eigen::Vector3d Position(const double* s) { return {s[kEe], s[kEe + 1], s[kEe + 2]}; }

}  // namespace

Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0))),
          std::atan2(r(1, 0), r(0, 0))};
}

Pose BaxterForwardKinematics(const Joints& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t j = 0; j < 7; ++j) {
    t = t * DhLink(q[j] + kBaxterOffset[j], kBaxterD[j], kBaxterA[j], kBaxterAlpha[j]);
  }
  Pose pose;
  pose.position = t.translation();
  pose.rotation = t.linear();
  pose.rpy = RollPitchYaw(pose.rotation);
  return pose;
}

void Toast::Reset(rt::Rng&, rt::VectorRef state) const {
  state.setZero();
  for (std::size_t j = 0; j < 7; ++j) state[static_cast<Eigen::Index>(kQ + j)] = config_.start[j];
  const Pose pose = BaxterForwardKinematics(config_.start);
  state.segment<3>(kEe) = pose.position;
  state.segment<3>(kRpy) = pose.rpy;
  state[kGrip] = config_.start_grip;
}

rt::StepOutcome Toast::Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                            rt::VectorRef next) const {
  Joints q;
  for (std::size_t j = 0; j < 7; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const double command = action[i] + config_.command_noise * rng.Normal();
    const double velocity = std::clamp(command, -config_.max_velocity[j], config_.max_velocity[j]);
    q[j] = std::clamp(state[i] + config_.dt * velocity, config_.lower[j], config_.upper[j]);
    next[i] = q[j];
    next[static_cast<Eigen::Index>(kDq + j)] = (q[j] - state[i]) / config_.dt;
  }
  const Pose pose = BaxterForwardKinematics(q);
  next.segment<3>(kEe) = pose.position;
  next.segment<3>(kRpy) = pose.rpy;
  const double target = std::clamp(action[7], 0.0, 100.0);
  const double max_move = config_.dt * config_.gripper_rate;
  next[kGrip] = state[kGrip] + std::clamp(target - state[kGrip], -max_move, max_move);
  return {.reward = 0, .done = pose.position.z() < config_.scene.table_top};
}

rt::StatusOr<rt::LinearGaussianPolicy> InitialToastPolicy(const ToastConfig& config,
                                                          const ToastPolicyOptions& options) {
  Eigen::VectorXd variance(kToastActionDim);
  variance.head<7>().setConstant(options.joint * options.joint);
  variance[7] = options.gripper * options.gripper;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(kToastActionDim);
  mean[7] = options.gripper_mean;
  auto policy = rt::LinearGaussianPolicy::Create(config.horizon, kToastStateDim, kToastActionDim,
                                                 mean, variance.asDiagonal().toDenseMatrix());
  if (!policy.ok() || !options.relative_gripper) return policy;
  Eigen::MatrixXd gain = Eigen::MatrixXd::Zero(kToastActionDim, kToastStateDim);
  gain(7, kGrip) = 1;
  for (std::size_t t = 0; t < config.horizon; ++t) {
    if (rt::Status status = policy->SetGain(t, gain); !status.ok()) return status;
  }
  return policy;
}

double PaperStepReward(const ToastScene& scene, const PaperRewardOptions& options, const double* s,
                       bool reached) {
  const Eigen::Vector3d p = Position(s);
  const double d_slot = (p - scene.slot.center()).norm();
  const double d_toaster = (p - scene.toaster.center()).norm();
  const double grip_error = reached ? std::abs(100 - s[kGrip]) : std::abs(s[kGrip]);
  return -options.c1 * d_slot + options.c2 * d_toaster - options.c3 * grip_error;
}

double PaperReturn(const ToastScene& scene, const PaperRewardOptions& options, std::size_t horizon,
                   const rt::Trajectory& trajectory) {
  const std::size_t n = trajectory.num_states();
  if (n == 0) return 0;  // not reset: no states to score
  const double* states = trajectory.states_data();
  const std::size_t dim = trajectory.state_dim();
  double min_d_slot = std::numeric_limits<double>::infinity();  // over s_0 .. s_{t-1}
  double total = 0;
  for (std::size_t t = 1; t <= horizon; ++t) {
    const double* prev = states + std::min(t - 1, n - 1) * dim;
    min_d_slot = std::min(min_d_slot, (Position(prev) - scene.slot.center()).norm());
    const double* s = states + std::min(t, n - 1) * dim;
    total += PaperStepReward(scene, options, s, min_d_slot < options.reach_radius);
  }
  return total;
}

}  // namespace tltl::examples
