// Adam: the moment estimates, their bias correction and the step.
#include "runtime/adam.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace tltl::rt {

StatusOr<Adam> Adam::Create(std::size_t dim, const AdamOptions& options) {
  if (dim == 0) return Status::Error("Adam: dim must be positive");
  auto bad = [](const char* name, double value) {
    return Status::Error(fmt::format("Adam: {} out of range ({})", name, value));
  };
  if (!(options.learning_rate > 0) || !std::isfinite(options.learning_rate)) {
    return bad("learning_rate", options.learning_rate);
  }
  if (!(options.beta1 >= 0 && options.beta1 < 1)) return bad("beta1", options.beta1);
  if (!(options.beta2 >= 0 && options.beta2 < 1)) return bad("beta2", options.beta2);
  if (!(options.epsilon > 0) || !std::isfinite(options.epsilon)) {
    return bad("epsilon", options.epsilon);
  }
  Adam adam;
  adam.options_ = options;
  adam.m_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dim));
  adam.v_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dim));
  return adam;
}

Status Adam::Step(ConstVectorRef gradient, VectorRef params) {
  if (gradient.size() != m_.size() || params.size() != m_.size()) {
    return Status::Error(fmt::format("Adam: gradient size {} / parameter size {} != dim {}",
                                     gradient.size(), params.size(), m_.size()));
  }
  if (!gradient.allFinite()) return Status::Error("Adam: non-finite gradient");
  const double b1 = options_.beta1, b2 = options_.beta2;
  m_ = b1 * m_ + (1 - b1) * gradient;
  v_ = b2 * v_ + (1 - b2) * gradient.cwiseAbs2();
  ++steps_;
  beta1_power_ *= b1;
  beta2_power_ *= b2;
  const double c1 = 1 - beta1_power_, c2 = 1 - beta2_power_;
  params.array() -=
      options_.learning_rate * (m_.array() / c1) / ((v_.array() / c2).sqrt() + options_.epsilon);
  return Status::Ok();
}

Status Adam::Ascend(ConstVectorRef gradient, VectorRef params) {
  const Eigen::VectorXd negated = -gradient;
  return Step(negated, params);
}

}  // namespace tltl::rt
