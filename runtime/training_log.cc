// Training log: overflow-free summaries and CSV formatting of iteration statistics.
#include "runtime/training_log.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace tltl::rt {

Summary Summarize(std::span<const double> values) {
  Summary s;
  if (values.empty()) return s;
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  s.min = *min_it;
  s.max = *max_it;
  const double scale = std::max(std::abs(s.min), std::abs(s.max));
  if (scale == 0.0) return s;  // all zero
  const auto n = static_cast<double>(values.size());
  double mean = 0.0;
  for (double v : values) mean += v / scale;
  mean /= n;
  double var = 0.0;
  for (double v : values) {
    const double d = v / scale - mean;
    var += d * d;
  }
  s.mean = mean * scale;
  s.std = std::sqrt(var / n) * scale;
  return s;
}

std::string CsvHeader() {
  return "iteration,mean_return,std_return,min_return,max_return,mean_robustness,"
         "satisfied_fraction,eta,kl,seconds\n";
}

std::string CsvRow(const IterationStats& stats) {
  const auto optional = [](const std::optional<double>& v) {
    return v ? fmt::format("{}", *v) : std::string();
  };
  return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", stats.iteration, stats.returns.mean,
                     stats.returns.std, stats.returns.min, stats.returns.max,
                     optional(stats.mean_robustness), optional(stats.satisfied_fraction), stats.eta,
                     stats.kl, stats.seconds);
}

}  // namespace tltl::rt
