// The planar three-link arm of the paper's 2-D experiments: velocity-controlled revolute
// joints with noisy commands; state q[3], dq[3], ee[2] (the layout of task1.tltl/task2.tltl).
#ifndef TLTL_EXAMPLES_ARM2D_ARM2D_H_
#define TLTL_EXAMPLES_ARM2D_ARM2D_H_

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "runtime/environment.h"
#include "runtime/rng.h"
#include "runtime/types.h"

namespace tltl::examples {

/// Parameters of the arm (documented in examples/arm2d/README.md).
struct Arm2dConfig {
  std::size_t horizon = 200;
  /// Time step (s).
  double dt = 0.05;
  /// Link lengths (m), base to tip.
  std::array<double, 3> links = {0.5, 0.4, 0.3};
  /// Standard deviation (rad/s) of the Gaussian noise added to each velocity command.
  double command_noise = 0.05;
  /// Joint velocities are clipped to [-max_velocity, max_velocity] (rad/s).
  double max_velocity = 2.0;
  /// Joint j stays in [-joint_limit[j], joint_limit[j]] (rad).
  std::array<double, 3> joint_limit = {3.1416, 2.6, 2.6};
  /// The initial joint angles: the arm stretched along +x (end effector at (1.2, 0)).
  std::array<double, 3> start = {0.0, 0.0, 0.0};
};

/// The end-effector position of joint angles `q` (angles relative to the previous link).
Eigen::Vector2d ForwardKinematics(const std::array<double, 3>& links,
                                  const std::array<double, 3>& q);

/// The arm as an Environment: state (q, dq, ee), 8 doubles; action: 3 joint velocity
/// commands. One step: dq' = clip(a + noise), q' = clip(q + dt dq') (dq' is then the velocity
/// actually achieved), ee' = FK(q'). No per-step reward; the episode never ends early.
class Arm2d {
 public:
  explicit Arm2d(const Arm2dConfig& config = {}) : config_(config) {}

  std::size_t state_dim() const { return 8; }
  std::size_t action_dim() const { return 3; }
  std::size_t horizon() const { return config_.horizon; }
  const Arm2dConfig& config() const { return config_; }

  /// Writes s_0: at rest in the start pose.
  void Reset(rt::Rng& rng, rt::VectorRef state) const;
  /// Writes s_{t+1} into `next` (which must not alias `state`).
  rt::StepOutcome Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                       rt::VectorRef next) const;

 private:
  Arm2dConfig config_;
};

static_assert(rt::Environment<Arm2d>);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_ARM2D_ARM2D_H_
