// Noisy runs of a policy's mean actions, scored by the exact robustness.
#include "examples/arm2d/evaluate.h"

#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "runtime/rng.h"

namespace tltl::examples {

Evaluation EvaluateMeanPolicy(const Arm2d& arm, const rt::LinearGaussianPolicy& policy,
                              rt::KernelFn robustness, std::uint64_t seed, int runs,
                              std::ostream* paths) {
  const std::size_t horizon = arm.horizon();
  const auto n = static_cast<Eigen::Index>(arm.state_dim());
  const auto stride = static_cast<std::size_t>(n);
  std::vector<double> states((horizon + 1) * stride);
  Eigen::VectorXd action(static_cast<Eigen::Index>(arm.action_dim()));
  Evaluation result;
  for (int r = 0; r < runs; ++r) {
    rt::Rng rng = rt::Rng::ForSample(seed, 1000000, static_cast<std::uint64_t>(r));
    Eigen::Map<Eigen::VectorXd> s0(states.data(), n);
    arm.Reset(rng, s0);
    for (std::size_t t = 0; t < horizon; ++t) {
      Eigen::Map<const Eigen::VectorXd> s(states.data() + t * stride, n);
      Eigen::Map<Eigen::VectorXd> next(states.data() + (t + 1) * stride, n);
      policy.MeanAction(t, s, action);
      arm.Step(s, action, rng, next);
    }
    const double rho = robustness(states.data(), horizon + 1);
    result.mean_robustness += rho;
    result.satisfied_fraction += rho > 0 ? 1.0 : 0.0;
    if (paths != nullptr) {
      for (std::size_t t = 0; t <= horizon; ++t) {
        *paths << r << ' ' << states[t * stride + 6] << ' ' << states[t * stride + 7] << '\n';
      }
      *paths << "\n\n";
    }
  }
  if (runs > 0) {
    result.mean_robustness /= runs;
    result.satisfied_fraction /= runs;
  }
  return result;
}

}  // namespace tltl::examples
