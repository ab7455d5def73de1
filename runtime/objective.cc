// Objective helpers: wrapping a generated kernel as a reward.
#include "runtime/objective.h"

#include <limits>

namespace tltl::rt {

RewardFn KernelReward(KernelFn kernel, std::size_t state_dim) {
  return [kernel, state_dim](const Trajectory& trajectory) {
    if (trajectory.state_dim() != state_dim || trajectory.num_states() == 0) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return kernel(trajectory.states_data(), trajectory.num_states());
  };
}

}  // namespace tltl::rt
