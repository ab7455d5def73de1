// Small environments shared by the runtime tests: a bandit and misbehaving variants.
#ifndef TLTL_TESTS_RUNTIME_TEST_ENVIRONMENTS_H_
#define TLTL_TESTS_RUNTIME_TEST_ENVIRONMENTS_H_

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/point_mass.h"

namespace tltl::rt::testing {

/// A one-step bandit: the action is copied into the state; the reward is on the action.
class Bandit {
 public:
  explicit Bandit(std::size_t action_dim) : action_dim_(action_dim) {}
  std::size_t state_dim() const { return action_dim_; }
  std::size_t action_dim() const { return action_dim_; }
  std::size_t horizon() const { return 1; }
  void Reset(Rng&, VectorRef state) const { state.setZero(); }
  StepOutcome Step(ConstVectorRef, ConstVectorRef action, Rng&, VectorRef next) const {
    next = action;
    return {};
  }

 private:
  std::size_t action_dim_;
};

/// Returns -|a_0 - target|^2, the quadratic bandit reward.
inline RewardFn QuadraticBanditReward(const Eigen::VectorXd& target) {
  return [target](const Trajectory& t) { return -(t.action(0) - target).squaredNorm(); };
}

/// The point mass, but the next state is NaN once the x action exceeds `threshold`.
class NanStatePointMass : public PointMass {
 public:
  NanStatePointMass(const PointMassConfig& config, double threshold)
      : PointMass(config), threshold_(threshold) {}
  StepOutcome Step(ConstVectorRef state, ConstVectorRef action, Rng& rng, VectorRef next) const {
    const StepOutcome outcome = PointMass::Step(state, action, rng, next);
    if (action[0] > threshold_) next[1] = std::numeric_limits<double>::quiet_NaN();
    return outcome;
  }

 private:
  double threshold_;
};

/// The point mass, but Step throws once the x action exceeds `threshold`.
class ThrowingPointMass : public PointMass {
 public:
  ThrowingPointMass(const PointMassConfig& config, double threshold)
      : PointMass(config), threshold_(threshold) {}
  StepOutcome Step(ConstVectorRef state, ConstVectorRef action, Rng& rng, VectorRef next) const {
    if (action[0] > threshold_) throw std::runtime_error("simulator exploded");
    return PointMass::Step(state, action, rng, next);
  }

 private:
  double threshold_;
};

}  // namespace tltl::rt::testing

#endif  // TLTL_TESTS_RUNTIME_TEST_ENVIRONMENTS_H_
