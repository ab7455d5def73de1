// Trajectory: the states, actions and per-step rewards of one finished (or running) episode.
#ifndef TLTL_RUNTIME_TRAJECTORY_H_
#define TLTL_RUNTIME_TRAJECTORY_H_

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "runtime/types.h"

namespace tltl::rt {

/// One episode s_0, a_0, r_0, s_1, ..., a_{N-1}, r_{N-1}, s_N with N = num_steps().
///
/// States are stored contiguously and row-major: num_states() = N + 1 rows of state_dim()
/// doubles (the state reached by the last action is included, so a terminal reward sees
/// where the episode ended). A generated kernel `double phi(const double* states,
/// std::size_t n_rows)` is called as `phi(t.states_data(), t.num_states())`.
/// Actions are N rows of action_dim() doubles; step rewards are N doubles (0 where the
/// environment gives none). N may be below the horizon when the environment ended the
/// episode early (done()).
class Trajectory {
 public:
  /// An empty trajectory with zero dimensions.
  Trajectory() = default;
  /// An empty trajectory; reserves room for `max_steps` steps so appending does not allocate.
  Trajectory(std::size_t state_dim, std::size_t action_dim, std::size_t max_steps = 0);

  /// Clears the trajectory and stores the initial state s_0. `initial_state` must have
  /// state_dim() entries (checked by assert).
  void Reset(ConstVectorRef initial_state);
  /// Appends a_t, the next state s_{t+1} and the reward r_t. Reset() must have been called and
  /// the sizes must match the dimensions (checked by assert).
  void Append(ConstVectorRef action, ConstVectorRef next_state, double reward = 0.0);
  /// Replaces the step rewards r_0 .. r_{N-1}; `rewards` must have num_steps() entries (checked
  /// by assert).
  void SetStepRewards(std::span<const double> rewards);
  /// Marks the episode as ended early by the environment's done signal.
  void MarkDone() { done_ = true; }

  /// Returns the state dimension n.
  std::size_t state_dim() const { return state_dim_; }
  /// Returns the action dimension m.
  std::size_t action_dim() const { return action_dim_; }
  /// Returns N, the number of actions taken.
  std::size_t num_steps() const { return rewards_.size(); }
  /// Returns the number of stored states: N + 1 after Reset(), 0 before.
  std::size_t num_states() const { return state_dim_ == 0 ? 0 : states_.size() / state_dim_; }
  /// Returns true when the environment ended the episode before the horizon.
  bool done() const { return done_; }

  /// Returns the row-major state buffer (num_states() x state_dim()), for generated kernels.
  const double* states_data() const { return states_.data(); }
  /// Returns the states as a num_states() x state_dim() row-major matrix view.
  Eigen::Map<const RowMatrix> states() const;
  /// Returns the actions as a num_steps() x action_dim() row-major matrix view.
  Eigen::Map<const RowMatrix> actions() const;
  /// Returns state s_t, 0 <= t < num_states().
  Eigen::Map<const Eigen::VectorXd> state(std::size_t t) const;
  /// Returns action a_t, 0 <= t < num_steps().
  Eigen::Map<const Eigen::VectorXd> action(std::size_t t) const;
  /// Returns the per-step rewards r_0 .. r_{N-1}.
  std::span<const double> step_rewards() const { return rewards_; }

 private:
  std::size_t state_dim_ = 0;
  std::size_t action_dim_ = 0;
  std::vector<double> states_;
  std::vector<double> actions_;
  std::vector<double> rewards_;
  bool done_ = false;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_TRAJECTORY_H_
