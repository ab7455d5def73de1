// REPS sample weights: shifted dual, KL of Boltzmann weights and the safeguarded eta solver.
#include "runtime/reps_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace tltl::rt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool AllFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// (r - max_r) / eta without overflow in the difference: when r - max_r overflows (returns
// of opposite sign near the largest double) the halves are subtracted instead.
double ShiftedExponent(double r, double max_r, double eta) {
  const double diff = r - max_r;
  if (std::isfinite(diff)) return diff / eta;
  return 2.0 * ((0.5 * r - 0.5 * max_r) / eta);
}

// Returns in [-1, 0] with the maximum at 0 and the minimum at -1, and the factor that turns
// a temperature on that scale into one on the scale of the returns.
struct NormalizedReturns {
  std::vector<double> u;
  double half_spread = 0.0;  // (max R - min R) / 2, computed without overflow
};

NormalizedReturns Normalize(std::span<const double> returns, double max_r, double min_r) {
  NormalizedReturns out;
  out.u.resize(returns.size());
  const double spread = max_r - min_r;
  if (std::isfinite(spread)) {
    out.half_spread = 0.5 * spread;
    for (std::size_t i = 0; i < returns.size(); ++i) out.u[i] = (returns[i] - max_r) / spread;
  } else {
    const double half = 0.5 * max_r - 0.5 * min_r;
    out.half_spread = half;
    for (std::size_t i = 0; i < returns.size(); ++i) {
      out.u[i] = (0.5 * returns[i] - 0.5 * max_r) / half;
    }
  }
  return out;
}

// KL(p || uniform) and Var_p(z) of the weights p_i ∝ exp(z_i), z_i = u_i / eta_rel.
struct Evaluation {
  double kl = 0.0;
  double variance = 0.0;
};

// `z` and `w` are scratch buffers; `w` holds the normalised weights afterwards.
Evaluation Evaluate(const std::vector<double>& u, double eta_rel, std::vector<double>* z,
                    std::vector<double>* w) {
  const std::size_t n = u.size();
  z->resize(n);
  w->resize(n);
  double total = 0.0;
  double weighted_z = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double zi = u[i] / eta_rel;  // in [-1e12, 0]: finite
    const double wi = std::exp(zi);    // the maximum has z = 0, so total >= 1
    (*z)[i] = zi;
    (*w)[i] = wi;
    total += wi;
    weighted_z += wi * zi;
  }
  const double mean_z = weighted_z / total;
  double variance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (*z)[i] - mean_z;
    variance += (*w)[i] * d * d;
  }
  Evaluation e;
  e.kl = std::max(0.0, std::log(static_cast<double>(n)) - std::log(total) + mean_z);
  e.variance = variance / total;
  for (double& wi : *w) wi /= total;
  return e;
}

}  // namespace

double RepsDual(std::span<const double> returns, double eta, double epsilon) {
  if (returns.empty() || !(eta > 0.0) || !std::isfinite(eta) || !AllFinite(returns)) return kNaN;
  const double max_r = *std::max_element(returns.begin(), returns.end());
  double sum = 0.0;
  for (double r : returns) sum += std::exp(ShiftedExponent(r, max_r, eta));
  // max R + eta (eps + log mean): no intermediate overflow when g itself is representable.
  return max_r + eta * (epsilon + std::log(sum / static_cast<double>(returns.size())));
}

double RepsDualDerivative(std::span<const double> returns, double eta, double epsilon) {
  const std::vector<double> p = BoltzmannWeights(returns, eta);
  if (p.empty()) return kNaN;
  return epsilon - KlToUniform(p);
}

std::vector<double> BoltzmannWeights(std::span<const double> returns, double eta) {
  if (returns.empty() || !(eta > 0.0) || !std::isfinite(eta) || !AllFinite(returns)) return {};
  const double max_r = *std::max_element(returns.begin(), returns.end());
  std::vector<double> p(returns.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < returns.size(); ++i) {
    p[i] = std::exp(ShiftedExponent(returns[i], max_r, eta));
    sum += p[i];
  }
  for (double& pi : p) pi /= sum;
  return p;
}

double KlToUniform(std::span<const double> weights) {
  const double n = static_cast<double>(weights.size());
  double kl = 0.0;
  for (double p : weights) {
    if (p > 0.0) kl += p * std::log(n * p);
  }
  return std::max(0.0, kl);
}

StatusOr<RepsWeights> SolveRepsWeights(std::span<const double> returns, double epsilon) {
  if (returns.empty()) return Status::Error("REPS needs at least one return");
  for (std::size_t i = 0; i < returns.size(); ++i) {
    if (!std::isfinite(returns[i])) {
      return Status::Error(fmt::format("return {} is not finite ({})", i, returns[i]));
    }
  }
  if (!std::isfinite(epsilon) || epsilon < kMinEpsilon) {
    return Status::Error(
        fmt::format("KL bound epsilon must be finite and >= {}, got {}", kMinEpsilon, epsilon));
  }
  const auto [min_it, max_it] = std::minmax_element(returns.begin(), returns.end());
  const double min_r = *min_it;
  const double max_r = *max_it;
  const std::size_t n = returns.size();
  RepsWeights result;
  if (max_r == min_r) {
    result.weights.assign(n, 1.0 / static_cast<double>(n));
    return result;
  }
  const NormalizedReturns normalized = Normalize(returns, max_r, min_r);
  const auto to_absolute = [&](double eta_rel) {
    return std::min(eta_rel * normalized.half_spread * 2.0, std::numeric_limits<double>::max());
  };

  std::vector<double> z, w;
  double lo = std::log(kEtaMinRelative);
  double hi = std::log(kEtaMaxRelative);
  const Evaluation at_lo = Evaluate(normalized.u, kEtaMinRelative, &z, &w);
  if (at_lo.kl <= epsilon) {
    // eps is not reachable: the sharpest allowed weights are used, with KL <= eps.
    result.weights = w;
    result.eta = to_absolute(kEtaMinRelative);
    result.kl = at_lo.kl;
    return result;
  }

  // Initial guess from the small-KL expansion KL ~ Var(u) / (2 eta^2).
  double mean_u = 0.0;
  for (double v : normalized.u) mean_u += v;
  mean_u /= static_cast<double>(n);
  double var_u = 0.0;
  for (double v : normalized.u) var_u += (v - mean_u) * (v - mean_u);
  var_u /= static_cast<double>(n);
  double x = std::clamp(0.5 * std::log(var_u / (2.0 * epsilon)), lo, hi);

  const double tolerance = std::max(1e-9 * epsilon, 1e-15);
  double best_x = lo;
  double best_error = at_lo.kl - epsilon;
  double previous_step = hi - lo;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Evaluation e = Evaluate(normalized.u, std::exp(x), &z, &w);
    const double f = e.kl - epsilon;  // decreasing in x
    if (std::abs(f) < std::abs(best_error)) {
      best_error = f;
      best_x = x;
    }
    if (std::abs(f) <= tolerance) break;
    if (f > 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    if (hi - lo <= 1e-14 * std::max(1.0, std::abs(x))) break;
    // Newton on f(x) with f'(x) = -Var_p(z); bisect when it leaves the bracket or stalls.
    const double newton = e.variance > 0.0 ? x + f / e.variance : hi + 1.0;
    const double step = std::abs(newton - x);
    if (newton > lo && newton < hi && step < 0.5 * previous_step) {
      previous_step = step;
      x = newton;
    } else {
      previous_step = hi - lo;
      x = 0.5 * (lo + hi);
    }
  }
  const Evaluation e = Evaluate(normalized.u, std::exp(best_x), &z, &w);
  result.weights = w;
  result.eta = to_absolute(std::exp(best_x));
  result.kl = e.kl;
  result.constraint_active = true;
  return result;
}

}  // namespace tltl::rt
