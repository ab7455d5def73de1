// The paper's toast-placing task in simulation: a 7-joint arm with Baxter's published
// kinematics and joint limits, velocity-controlled with noisy commands, and a rate-limited
// gripper; state q[7], dq[7], ee[3], rpy[3], grip (the layout of toast.tltl). Also the
// comparison reward of the paper's eq. (16).
#ifndef TLTL_EXAMPLES_TOAST_TOAST_H_
#define TLTL_EXAMPLES_TOAST_TOAST_H_

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "runtime/environment.h"
#include "runtime/policy.h"
#include "runtime/rng.h"
#include "runtime/trajectory.h"
#include "runtime/types.h"
#include "toast.hpp"

namespace tltl::examples {

/// Joint angles (rad) of the 7-joint arm: s0, s1, e0, e1, w0, w1, w2.
using Joints = std::array<double, 7>;

/// Baxter's Denavit-Hartenberg parameters (standard convention, Ju et al. 2014): link i is
/// Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) with theta_i = q_i + offset_i (m, rad).
inline constexpr Joints kBaxterD = {0.2703, 0, 0.3644, 0, 0.3743, 0, 0.2295};
inline constexpr Joints kBaxterA = {0.069, 0, 0.069, 0, 0.010, 0, 0};
inline constexpr double kHalfPi = 1.57079632679489661923;
inline constexpr Joints kBaxterAlpha = {-kHalfPi, kHalfPi, -kHalfPi, kHalfPi, -kHalfPi, kHalfPi, 0};
inline constexpr Joints kBaxterOffset = {0, kHalfPi, 0, 0, 0, 0, 0};
/// Baxter's published joint limits (rad) and joint speed limits (rad/s).
inline constexpr Joints kBaxterLower = {-1.7016, -2.147, -3.0541, -0.05, -3.059, -1.5707, -3.059};
inline constexpr Joints kBaxterUpper = {1.7016, 1.047, 3.0541, 2.618, 3.059, 2.094, 3.059};
inline constexpr Joints kBaxterMaxVelocity = {2.0, 2.0, 2.0, 2.0, 4.0, 4.0, 4.0};

/// The pose of the end effector (the frame after the last DH link) in the arm's base frame
/// (the frame of joint s0: z up along the s0 axis, x forward).
struct Pose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  /// Roll, pitch, yaw with rotation = Rz(yaw) Ry(pitch) Rx(roll); see RollPitchYaw.
  Eigen::Vector3d rpy;
};

/// Returns the end-effector pose of joint angles `q` (no limits applied).
Pose BaxterForwardKinematics(const Joints& q);

/// Returns (roll, pitch, yaw) of a rotation matrix, R = Rz(yaw) Ry(pitch) Rx(roll):
/// roll = atan2(R21, R22), pitch = atan2(-R20, hypot(R00, R10)) in [-pi/2, pi/2],
/// yaw = atan2(R10, R00). At pitch = +-pi/2 roll and yaw are not unique (atan2 decides).
Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& r);

/// An axis-aligned box (m).
struct Box {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  Eigen::Vector3d center() const { return (lo + hi) / 2; }
  bool Contains(const Eigen::Vector3d& p) const {
    return (lo.array() < p.array()).all() && (p.array() < hi.array()).all();
  }
};

/// A point of the spec's constants (three components) as a vector.
inline Eigen::Vector3d SpecPoint(const double (&p)[3]) { return {p[0], p[1], p[2]}; }

/// The scene, in the arm's base frame: the constants of toast.tltl, from its generated header
/// (`toast::constants`; the tests check the regions against the kernel).
struct ToastScene {
  /// The table top: the end effector below this height is a collision.
  double table_top = ::toast::constants::table_top;
  /// The toaster standing on the table (penetrable: only the robustness penalizes it).
  Box toaster{SpecPoint(::toast::constants::toaster_lo), SpecPoint(::toast::constants::toaster_hi)};
  /// Where the end effector must be to drop the toast: just above the toaster's opening.
  Box slot{SpecPoint(::toast::constants::slot_lo), SpecPoint(::toast::constants::slot_hi)};
};

/// Parameters of the arm (documented in examples/toast/README.md).
struct ToastConfig {
  std::size_t horizon = 100;
  /// Time step (s): 20 Hz.
  double dt = 0.05;
  /// Standard deviation (rad/s) of the Gaussian noise added to each joint velocity command.
  double command_noise = 0.05;
  /// Joint velocities are clipped to [-max_velocity[j], max_velocity[j]] (rad/s).
  Joints max_velocity = kBaxterMaxVelocity;
  /// Joint j stays in [lower[j], upper[j]] (rad).
  Joints lower = kBaxterLower;
  Joints upper = kBaxterUpper;
  /// The gripper opening moves towards the commanded opening (clipped to [0, 100]) by at most
  /// this much per second (0 closed .. 100 open).
  double gripper_rate = 800;
  /// The initial joint angles: the toast held 25 cm to the left of the slot and 6 cm above it,
  /// the gripper pointing straight down (see README.md).
  Joints start = {0.35, -0.6, 0, 1.2, 0, 0.97, 0};
  /// The initial gripper opening: closed on the toast.
  double start_grip = 0;
  ToastScene scene;
};

/// Offsets of the state fields (toast.tltl's layout).
inline constexpr std::size_t kQ = 0, kDq = 7, kEe = 14, kRpy = 17, kGrip = 20;
inline constexpr std::size_t kToastStateDim = 21, kToastActionDim = 8;

/// The arm as an Environment: state (q, dq, ee, rpy, grip), 21 doubles; action: 7 joint
/// velocity commands and the commanded gripper opening. One step:
/// dq' = clip(a + noise, +-max_velocity), q' = clip(q + dt dq', limits) (dq' is then the
/// velocity actually achieved), (ee', rpy') = FK(q'), grip' = grip moved towards
/// clip(a_7, 0, 100) by at most dt * gripper_rate. No per-step reward. The episode ends
/// (done) when the end effector is below the table top.
class Toast {
 public:
  explicit Toast(const ToastConfig& config = {}) : config_(config) {}

  std::size_t state_dim() const { return kToastStateDim; }
  std::size_t action_dim() const { return kToastActionDim; }
  std::size_t horizon() const { return config_.horizon; }
  const ToastConfig& config() const { return config_; }

  /// Writes s_0: at rest in the start pose with the start gripper opening.
  void Reset(rt::Rng& rng, rt::VectorRef state) const;
  /// Writes s_{t+1} into `next` (which must not alias `state`); done on a table collision.
  rt::StepOutcome Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                       rt::VectorRef next) const;

 private:
  ToastConfig config_;
};

static_assert(rt::Environment<Toast>);

/// The initial policy: exploration and the gripper's fixed feedback.
struct ToastPolicyOptions {
  /// Standard deviation of each joint velocity command's feed-forward term (rad/s).
  double joint = 0.3;
  /// Standard deviation of the gripper command's feed-forward term (0 .. 100 units).
  double gripper = 10;
  /// When true, the gripper row of every K_t reads the current opening (gain 1), so the
  /// commanded opening is grip_t + k_t and k_t is an increment that REPS learns; when false
  /// K_t = 0 and k_t is the commanded opening itself.
  bool relative_gripper = true;
  /// The initial gripper feed-forward term k_t[7]: with the relative gripper, a drift of the
  /// opening per step (units/step); otherwise the commanded opening.
  double gripper_mean = 10;
};

/// Returns the initial policy for `config`: k_t = (0 x 7, gripper_mean) (the arm at rest) and
/// Sigma_t = diag(joint^2 x 7, gripper^2) at every step, K_t as in `options`.
rt::StatusOr<rt::LinearGaussianPolicy> InitialToastPolicy(const ToastConfig& config,
                                                          const ToastPolicyOptions& options);

/// The coefficients of the comparison reward, eq. (16) (c1 per metre from the slot, c2 per
/// metre from the toaster, c3 per unit of gripper error).
struct PaperRewardOptions {
  double c1 = 1.0;
  double c2 = 0.2;
  double c3 = 0.01;
  /// The slot counts as reached once the end effector was within this of its centre (m).
  double reach_radius = 0.03;
};

/// The step reward r_t of eq. (16) at state `s` (21 doubles):
/// -c1 d_slot + c2 d_toaster - c3 |grip| while `reached` is false, and
/// -c1 d_slot + c2 d_toaster - c3 |100 - grip| once it is true, with d the distances of the
/// end effector to the centres of the slot and toaster boxes.
double PaperStepReward(const ToastScene& scene, const PaperRewardOptions& options, const double* s,
                       bool reached);

/// The return of eq. (16) over a trajectory s_0 .. s_N: sum_{t=1}^{horizon} r_t, where the
/// slot counts as reached at t when min_{t' < t} d_slot(s_t') < reach_radius. When the
/// episode ended early (N < horizon) the remaining steps are scored as if the arm stayed in
/// its last state, so ending an episode early is neither a reward nor an escape.
double PaperReturn(const ToastScene& scene, const PaperRewardOptions& options, std::size_t horizon,
                   const rt::Trajectory& trajectory);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_TOAST_TOAST_H_
