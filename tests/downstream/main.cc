// Uses a kernel generated at build time by tltl_add_specs from the installed package.
#include <cmath>
#include <cstdio>

#include "reach.hpp"
#ifdef DOWNSTREAM_HAS_RUNTIME
#include "runtime/point_mass.h"
#include "runtime/spec_reward.h"
#endif

int main() {
  // The end effector ends at (1, 1.25): distance 0.25 from the goal, margin 0.25. The margin's
  // interval over the bounds box is [0.5 - sqrt(18), 0.5], so the scale is sqrt(18).
  const double states[] = {0, 0, 0.5, 0.5, 1, 1.25};
  const double expected = 0.25 / std::sqrt(18.0);
  double value = downstream::reach::reach(states, 3);
  double batch[9];
  double many[9 * 6];
  for (int j = 0; j < 9; ++j) {
    for (int k = 0; k < 6; ++k) many[j * 6 + k] = states[k];
  }
  downstream::reach::reach_batch(many, 3, 9, batch);
  bool ok = std::fabs(value - expected) < 1e-12;
  for (double b : batch) ok = ok && b == value;
#ifdef DOWNSTREAM_HAS_RUNTIME
  // The installed runtime: the spec (2 wide) does not fit the point mass (4 wide).
  const tltl::rt::PointMass env{tltl::rt::PointMassConfig{}};
  const auto reward = tltl::rt::SpecReward<downstream::reach::reach_spec>(env);
  if (reward.ok()) std::printf("SpecReward accepted a 4-wide environment for a 2-wide spec\n");
  ok = ok && !reward.ok();
#endif
  std::printf("reach = %.17g (expected %.17g): %s\n", value, expected, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
