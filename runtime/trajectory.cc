// Trajectory storage: appending steps and the matrix views over the contiguous buffers.
#include "runtime/trajectory.h"

#include <algorithm>
#include <cassert>

namespace tltl::rt {

Trajectory::Trajectory(std::size_t state_dim, std::size_t action_dim, std::size_t max_steps)
    : state_dim_(state_dim), action_dim_(action_dim) {
  states_.reserve((max_steps + 1) * state_dim);
  actions_.reserve(max_steps * action_dim);
  rewards_.reserve(max_steps);
}

void Trajectory::Reset(ConstVectorRef initial_state) {
  assert(static_cast<std::size_t>(initial_state.size()) == state_dim_);
  states_.clear();
  actions_.clear();
  rewards_.clear();
  done_ = false;
  states_.insert(states_.end(), initial_state.data(), initial_state.data() + state_dim_);
}

void Trajectory::Append(ConstVectorRef action, ConstVectorRef next_state, double reward) {
  assert(!states_.empty());
  assert(static_cast<std::size_t>(action.size()) == action_dim_);
  assert(static_cast<std::size_t>(next_state.size()) == state_dim_);
  actions_.insert(actions_.end(), action.data(), action.data() + action_dim_);
  states_.insert(states_.end(), next_state.data(), next_state.data() + state_dim_);
  rewards_.push_back(reward);
}

Eigen::Map<const RowMatrix> Trajectory::states() const {
  return {states_.data(), static_cast<Eigen::Index>(num_states()),
          static_cast<Eigen::Index>(state_dim_)};
}

Eigen::Map<const RowMatrix> Trajectory::actions() const {
  return {actions_.data(), static_cast<Eigen::Index>(num_steps()),
          static_cast<Eigen::Index>(action_dim_)};
}

Eigen::Map<const Eigen::VectorXd> Trajectory::state(std::size_t t) const {
  assert(t < num_states());
  return {states_.data() + t * state_dim_, static_cast<Eigen::Index>(state_dim_)};
}

Eigen::Map<const Eigen::VectorXd> Trajectory::action(std::size_t t) const {
  assert(t < num_steps());
  return {actions_.data() + t * action_dim_, static_cast<Eigen::Index>(action_dim_)};
}

void Trajectory::SetStepRewards(std::span<const double> rewards) {
  assert(rewards.size() == rewards_.size());
  std::copy(rewards.begin(), rewards.end(), rewards_.begin());
}

}  // namespace tltl::rt
