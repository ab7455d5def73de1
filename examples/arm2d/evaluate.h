// Evaluation of a learned arm policy: its mean actions on noisy runs, scored by the exact
// TLTL robustness (the measure tltl_arm2d_train reports after training).
#ifndef TLTL_EXAMPLES_ARM2D_EVALUATE_H_
#define TLTL_EXAMPLES_ARM2D_EVALUATE_H_

#include <cstddef>
#include <cstdint>
#include <iosfwd>

#include "examples/arm2d/arm2d.h"
#include "runtime/objective.h"
#include "runtime/policy.h"

namespace tltl::examples {

/// The robustness of a policy's mean actions over several noisy runs.
struct Evaluation {
  double mean_robustness = 0.0;
  /// Fraction of the runs with robustness > 0 (satisfying the task).
  double satisfied_fraction = 0.0;
};

/// Runs the mean actions a_t = K_t s_t + k_t of `policy` on `arm` (command noise on) `runs`
/// times, run r with the stream Rng::ForSample(seed, 1000000, r) as tltl_arm2d_train does,
/// and scores each run with `robustness` on s_0 .. s_T. If `paths` is set, writes the
/// end-effector paths to it (`run x y` per line, two blank lines between runs).
Evaluation EvaluateMeanPolicy(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                              rt::KernelFn robustness, std::uint64_t seed, int runs,
                              std::ostream* paths = nullptr);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_ARM2D_EVALUATE_H_
