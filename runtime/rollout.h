// Rollout: one sampled trajectory together with the feed-forward terms that produced it.
#ifndef TLTL_RUNTIME_ROLLOUT_H_
#define TLTL_RUNTIME_ROLLOUT_H_

#include "runtime/trajectory.h"
#include "runtime/types.h"

namespace tltl::rt {

/// The i-th sample of an iteration: its trajectory and its feed-forward sequence k_{i,t}
/// (horizon x action_dim; rows past trajectory.num_steps() were drawn but not executed).
struct Rollout {
  Trajectory trajectory;
  RowMatrix feed_forward;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_ROLLOUT_H_
