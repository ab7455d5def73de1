// The planar three-link arm: forward kinematics and one step of the velocity-controlled
// dynamics.
#include "examples/arm2d/arm2d.h"

#include <algorithm>
#include <cmath>

namespace tltl::examples {

Eigen::Vector2d ForwardKinematics(const std::array<double, 3>& links,
                                  const std::array<double, 3>& q) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double angle = 0;
  for (std::size_t j = 0; j < 3; ++j) {
    angle += q[j];
    p += links[j] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return p;
}

void Arm2d::Reset(rt::Rng&, rt::VectorRef state) const {
  for (std::size_t j = 0; j < 3; ++j) {
    state[static_cast<Eigen::Index>(j)] = config_.start[j];
    state[static_cast<Eigen::Index>(3 + j)] = 0;
  }
  Eigen::Vector2d ee = ForwardKinematics(config_.links, config_.start);
  state[6] = ee.x();
  state[7] = ee.y();
}

rt::StepOutcome Arm2d::Step(rt::ConstVectorRef state, rt::ConstVectorRef action, rt::Rng& rng,
                            rt::VectorRef next) const {
  std::array<double, 3> q;
  for (std::size_t j = 0; j < 3; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    double command = action[i] + config_.command_noise * rng.Normal();
    double velocity = std::clamp(command, -config_.max_velocity, config_.max_velocity);
    double limit = config_.joint_limit[j];
    q[j] = std::clamp(state[i] + config_.dt * velocity, -limit, limit);
    next[i] = q[j];
    next[3 + i] = (q[j] - state[i]) / config_.dt;
  }
  Eigen::Vector2d ee = ForwardKinematics(config_.links, q);
  next[6] = ee.x();
  next[7] = ee.y();
  return {};
}

}  // namespace tltl::examples
