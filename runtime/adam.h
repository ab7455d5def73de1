// Adam (Kingma and Ba, 2015): the first-order optimizer of the gradient-based learners.
#ifndef TLTL_RUNTIME_ADAM_H_
#define TLTL_RUNTIME_ADAM_H_

#include <cstddef>

#include <Eigen/Core>

#include "runtime/status.h"
#include "runtime/types.h"

namespace tltl::rt {

/// The step size and the moment decay rates of Adam (the paper's defaults except the step).
struct AdamOptions {
  /// Step size alpha; positive and finite.
  double learning_rate = 1e-3;
  /// Decay of the first-moment estimate, in [0, 1).
  double beta1 = 0.9;
  /// Decay of the second-moment estimate, in [0, 1).
  double beta2 = 0.999;
  /// Added to sqrt(v_hat) in the denominator; positive and finite.
  double epsilon = 1e-8;
};

/// Adam on a parameter vector of fixed size. Minimizes: Step(g, x) moves x against g, so to
/// maximize an objective pass its negated gradient (or use Ascend). The step of every
/// coordinate is at most about learning_rate, whatever the gradient's scale.
class Adam {
 public:
  /// Returns an optimizer for `dim` parameters with zero moments. Fails when `dim` is zero or
  /// an option is out of range (naming it).
  static StatusOr<Adam> Create(std::size_t dim, const AdamOptions& options);

  /// Returns the number of parameters.
  std::size_t dim() const { return static_cast<std::size_t>(m_.size()); }
  /// Returns the number of steps taken.
  std::size_t steps() const { return steps_; }
  /// Returns the options.
  const AdamOptions& options() const { return options_; }
  /// Sets the step size (e.g. for a schedule); it must be positive and finite.
  void set_learning_rate(double learning_rate) { options_.learning_rate = learning_rate; }

  /// One descent step: m = b1 m + (1-b1) g, v = b2 v + (1-b2) g^2,
  /// x -= lr * (m / (1-b1^t)) / (sqrt(v / (1-b2^t)) + eps). Fails, leaving everything
  /// unchanged, when a size differs from dim() or `gradient` is not finite.
  Status Step(ConstVectorRef gradient, VectorRef params);
  /// One ascent step: Step(-gradient, params).
  Status Ascend(ConstVectorRef gradient, VectorRef params);

 private:
  Adam() = default;

  AdamOptions options_;
  Eigen::VectorXd m_;
  Eigen::VectorXd v_;
  std::size_t steps_ = 0;
  double beta1_power_ = 1.0;  // beta1^steps_
  double beta2_power_ = 1.0;  // beta2^steps_
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_ADAM_H_
