// The arm's initial policy and the exploration flags of the arm programs.
#include "examples/arm2d/exploration.h"

#include <string>

#include "examples/cli.h"

namespace tltl::examples {

void AddExplorationFlags(CLI::App& app, Exploration* exploration) {
  app.add_option("--noise-knots", exploration->noise_knots,
                 "exploration noise drawn every N steps and interpolated (1: independent)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  app.add_option("--covariance-floor", exploration->covariance_floor,
                 "smallest eigenvalue of an updated Sigma_t (squared rad/s)")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--gain", exploration->gain,
                 "fixed feedback gain: K_t = -GAIN on the joint angles (1/s; 0: none)")
      ->check(kNonNegative)
      ->capture_default_str();
}

rt::StatusOr<rt::LinearGaussianPolicy> ArmPolicy(std::size_t horizon, std::size_t state_dim,
                                                 const Exploration& exploration) {
  auto policy = rt::LinearGaussianPolicy::Create(horizon, state_dim, 3, Eigen::VectorXd::Zero(3),
                                                 0.16 * Eigen::MatrixXd::Identity(3, 3));
  if (!policy.ok()) return policy.status();
  if (rt::Status s = policy->SetNoiseKnotInterval(exploration.noise_knots); !s.ok()) return s;
  if (exploration.gain != 0.0) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(state_dim));
    k.leftCols(3) = -exploration.gain * Eigen::MatrixXd::Identity(3, 3);
    for (std::size_t t = 0; t < horizon; ++t) {
      if (rt::Status s = policy->SetGain(t, k); !s.ok()) return s;
    }
  }
  return policy;
}

}  // namespace tltl::examples
