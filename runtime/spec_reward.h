// SpecReward: a reward built from a spec type that tltlc emits (e.g. task1::phi1_spec),
// checked against the environment's state width when it is built.
#ifndef TLTL_RUNTIME_SPEC_REWARD_H_
#define TLTL_RUNTIME_SPEC_REWARD_H_

#include <concepts>
#include <cstddef>

#include <fmt/format.h>

#include "runtime/environment.h"
#include "runtime/objective.h"
#include "runtime/status.h"

namespace tltl::rt {

/// What the runtime needs of a generated `NAME_spec` type: its state width, its name and
/// its robustness kernel.
template <class Spec>
concept SpecType = requires(const double* states, std::size_t n) {
  { Spec::state_dim } -> std::convertible_to<std::size_t>;
  { Spec::name } -> std::convertible_to<const char*>;
  { Spec::robustness(states, n) } -> std::convertible_to<double>;
};

/// Returns the robustness of `Spec` (e.g. `task1::phi1_spec`) as a RewardFn for `env`.
/// Fails when env.state_dim() differs from the spec's state width, with a message naming the
/// formula and both widths; the reward would otherwise read misaligned rows.
template <SpecType Spec, Environment Env>
StatusOr<RewardFn> SpecReward(const Env& env) {
  const std::size_t width = env.state_dim();
  if (width != Spec::state_dim) {
    return Status::Error(fmt::format(
        "spec formula {} reads states of {} doubles, but the environment's state_dim is {}",
        Spec::name, Spec::state_dim, width));
  }
  return KernelReward(&Spec::robustness, Spec::state_dim);
}

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_SPEC_REWARD_H_
