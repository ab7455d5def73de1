// Objective helpers: wrapping a generated kernel as a reward.
#include "runtime/objective.h"

namespace tltl::rt {

RewardFn KernelReward(KernelFn kernel) {
  return [kernel](const Trajectory& trajectory) {
    return kernel(trajectory.states_data(), trajectory.num_states());
  };
}

}  // namespace tltl::rt
