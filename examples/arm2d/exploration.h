// The arm's initial policy and the exploration settings shared by tltl_arm2d_train and
// tltl_arm2d_study (the same flags, names and checks in both): the knot spacing of the
// exploration noise, the covariance floor of the REPS update, and a fixed feedback gain K_t.
#ifndef TLTL_EXAMPLES_ARM2D_EXPLORATION_H_
#define TLTL_EXAMPLES_ARM2D_EXPLORATION_H_

#include <cstddef>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "runtime/policy.h"
#include "runtime/status.h"

namespace tltl::examples {

/// How the arm's learner explores. The defaults are the study's protocol (docs/results.md):
/// knots every 10 steps (0.5 s) and a floor of 1e-3 (0.03 rad/s, below the command noise);
/// the paper's independent noise is noise_knots = 1 (the runtime's floor is 1e-6).
struct Exploration {
  /// LinearGaussianPolicy::SetNoiseKnotInterval: 1 is independent noise per step.
  std::size_t noise_knots = 10;
  /// RepsOptions::covariance_floor (squared rad/s).
  double covariance_floor = 1e-3;
  /// K_t = -gain [I 0 ...] on the joint angles q (1/s), the same for every t; 0: K_t = 0.
  double gain = 0.0;
};

/// Adds --noise-knots, --covariance-floor and --gain to `app`.
void AddExplorationFlags(CLI::App& app, Exploration* exploration);

/// The arm's initial policy: k_t = 0 (at rest), Sigma_t = 0.16 I (0.4 rad/s per joint), with
/// the knot spacing and gain of `exploration`. Fails on a knot spacing beyond the horizon.
rt::StatusOr<rt::LinearGaussianPolicy> ArmPolicy(std::size_t horizon, std::size_t state_dim,
                                                 const Exploration& exploration);

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_ARM2D_EXPLORATION_H_
