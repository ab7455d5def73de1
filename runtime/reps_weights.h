// REPS sample weights: the dual g(eta), the KL of the weights, and the solver for eta.
#ifndef TLTL_RUNTIME_REPS_WEIGHTS_H_
#define TLTL_RUNTIME_REPS_WEIGHTS_H_

#include <span>
#include <vector>

#include "runtime/status.h"

namespace tltl::rt {

/// Bounds of the temperature eta, relative to the spread s = max R - min R of the returns:
/// eta is searched in [kEtaMinRelative * s, kEtaMaxRelative * s]. Scaling by s makes the
/// search independent of the units of the reward (p_i depends on R only through R / eta).
inline constexpr double kEtaMinRelative = 1e-12;
inline constexpr double kEtaMaxRelative = 1e12;
/// The smallest accepted KL bound epsilon (below it the KL is lost in rounding).
inline constexpr double kMinEpsilon = 1e-10;

/// Returns the REPS dual g(eta) = eta*eps + eta*log((1/N) sum_i exp(R_i/eta)), evaluated in
/// the shifted form g = eta*eps + max R + eta*log((1/N) sum_i exp((R_i - max R)/eta)), which
/// cannot overflow. Requires non-empty finite `returns` and eta > 0; returns NaN otherwise.
double RepsDual(std::span<const double> returns, double eta, double epsilon);

/// Returns dg/deta = eps - KL(p_eta || uniform). Same requirements as RepsDual.
double RepsDualDerivative(std::span<const double> returns, double eta, double epsilon);

/// Returns p_i = exp(R_i/eta) / sum_j exp(R_j/eta), computed shifted by max R. Same
/// requirements as RepsDual; returns an empty vector when they are not met.
std::vector<double> BoltzmannWeights(std::span<const double> returns, double eta);

/// Returns KL(p || uniform) = sum_i p_i log(N p_i) (terms with p_i = 0 count 0). `weights`
/// must be non-empty and sum to 1.
double KlToUniform(std::span<const double> weights);

/// The weights solved for one set of returns.
struct RepsWeights {
  /// p_i, non-negative, summing to 1.
  std::vector<double> weights;
  /// The temperature used. 0 when all returns are equal (the weights are uniform for every
  /// eta and the dual decreases towards eta -> 0); clamped to the largest double if eta
  /// itself would overflow (returns spread over more than ~1e296).
  double eta = 0.0;
  /// KL(p || uniform) of `weights`.
  double kl = 0.0;
  /// True when KL = eps was reached (the stationary point of the dual); false when eps is
  /// at least the largest reachable KL (about log(N/k) with k returns tied at the maximum),
  /// where eta is the lower bound and KL <= eps, or when all returns are equal.
  bool constraint_active = false;
};

/// Solves REPS for the weights of `returns` under KL bound `epsilon`: finds eta with
/// KL(p_eta || uniform) = eps, i.e. g'(eta) = 0, the minimiser of the convex dual g. The
/// search runs on x = log(eta / s) (s = max R - min R) in [log 1e-12, log 1e12], as a
/// safeguarded Newton iteration inside a bisection bracket (KL is monotone in eta), to
/// |KL - eps| <= 1e-9 eps. Fails when `returns` is empty or has a non-finite entry (naming
/// its index), or when epsilon is not finite or below kMinEpsilon. Never produces NaN for
/// finite returns of any magnitude.
StatusOr<RepsWeights> SolveRepsWeights(std::span<const double> returns, double epsilon);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_REPS_WEIGHTS_H_
