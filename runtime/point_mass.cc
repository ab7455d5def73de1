// Point-mass environment dynamics and its reaching rewards.
#include "runtime/point_mass.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tltl::rt {

void PointMass::Reset(Rng& rng, VectorRef state) const {
  state[0] = config_.start.x();
  state[1] = config_.start.y();
  if (config_.initial_noise > 0.0) {
    state[0] += config_.initial_noise * rng.Normal();
    state[1] += config_.initial_noise * rng.Normal();
  }
  state[2] = 0.0;
  state[3] = 0.0;
}

StepOutcome PointMass::Step(ConstVectorRef state, ConstVectorRef action, Rng& rng,
                            VectorRef next) const {
  const double dt = config_.dt;
  for (int axis = 0; axis < 2; ++axis) {
    double v = state[2 + axis] + dt * (action[axis] - config_.damping * state[2 + axis]);
    if (config_.process_noise > 0.0) v += config_.process_noise * rng.Normal();
    next[2 + axis] = v;
    next[axis] = state[axis] + dt * v;
  }
  StepOutcome outcome;
  const double dx = next[0] - config_.goal.x(), dy = next[1] - config_.goal.y();
  outcome.reward = -dt * std::sqrt(dx * dx + dy * dy);
  if (config_.bound > 0.0) {
    outcome.done = std::abs(next[0]) > config_.bound || std::abs(next[1]) > config_.bound;
  }
  return outcome;
}

RewardFn PointMassTerminalReward(const Eigen::Vector2d& goal) {
  return [goal](const Trajectory& trajectory) {
    const auto last = trajectory.state(trajectory.num_states() - 1);
    return -std::hypot(last[0] - goal.x(), last[1] - goal.y());
  };
}

RewardFn PointMassReachRobustness(const Eigen::Vector2d& goal, double radius) {
  return [goal, radius](const Trajectory& trajectory) {
    double rho = -std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < trajectory.num_states(); ++t) {
      const auto s = trajectory.state(t);
      rho = std::max(rho, radius - std::hypot(s[0] - goal.x(), s[1] - goal.y()));
    }
    return rho;
  };
}

}  // namespace tltl::rt
