// Point-mass environment: a damped, noisy 2-D point mass pushed towards a goal (the reaching
// task used by the tests, the benchmark and the demo).
#ifndef TLTL_RUNTIME_POINT_MASS_H_
#define TLTL_RUNTIME_POINT_MASS_H_

#include <cstddef>

#include <Eigen/Core>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/rng.h"
#include "runtime/types.h"

namespace tltl::rt {

/// Parameters of the point mass.
struct PointMassConfig {
  /// Steps per episode.
  std::size_t horizon = 50;
  /// Time step (s).
  double dt = 0.1;
  /// Velocity damping rate (1/s).
  double damping = 1.0;
  /// Standard deviation of the velocity noise added per step.
  double process_noise = 0.01;
  /// Standard deviation of the initial position around `start`.
  double initial_noise = 0.0;
  Eigen::Vector2d start = Eigen::Vector2d(0.0, 0.0);
  Eigen::Vector2d goal = Eigen::Vector2d(1.0, 1.0);
  /// If > 0, the episode ends early (done) once |x| or |y| exceeds it.
  double bound = 0.0;
};

/// State s = (x, y, vx, vy), action a = (ax, ay) (an acceleration). One step:
///   v' = v + dt (a - damping v) + process_noise * N(0, I),   p' = p + dt v'.
/// The per-step reward is -dt * |p' - goal|. Models the Environment concept.
class PointMass {
 public:
  explicit PointMass(const PointMassConfig& config = {}) : config_(config) {}

  /// Returns 4.
  std::size_t state_dim() const { return 4; }
  /// Returns 2.
  std::size_t action_dim() const { return 2; }
  /// Returns config().horizon.
  std::size_t horizon() const { return config_.horizon; }
  /// Returns the parameters.
  const PointMassConfig& config() const { return config_; }

  /// Writes s_0: at rest at `start` (plus initial_noise).
  void Reset(Rng& rng, VectorRef state) const;
  /// Writes s_{t+1} into `next` (which must not alias `state`) and returns the step reward
  /// and the done flag (set when `bound` is exceeded).
  StepOutcome Step(ConstVectorRef state, ConstVectorRef action, Rng& rng, VectorRef next) const;

 private:
  PointMassConfig config_;
};

/// Returns the terminal reward -|p_N - goal| of the final position.
RewardFn PointMassTerminalReward(const Eigen::Vector2d& goal);

/// Returns the robustness of "eventually within `radius` of the goal" (TLTL F(d < r)):
/// rho = max_t (radius - |p_t - goal|) over all states; rho > 0 iff the goal was reached.
RewardFn PointMassReachRobustness(const Eigen::Vector2d& goal, double radius);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_POINT_MASS_H_
