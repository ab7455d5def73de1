// Training log: per-iteration statistics, their summary of returns, and the CSV rows.
#ifndef TLTL_RUNTIME_TRAINING_LOG_H_
#define TLTL_RUNTIME_TRAINING_LOG_H_

#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace tltl::rt {

/// Mean, population standard deviation, minimum and maximum of a set of values.
struct Summary {
  double mean = 0.0;
  double std = 0.0;
  double min = 0.0;
  double max = 0.0;
};

/// Returns the summary of `values`, which must be finite (all zero when empty). The values
/// are scaled by their largest magnitude first, so inputs of any size (up to the largest
/// double) give a finite mean and std.
Summary Summarize(std::span<const double> values);

/// What one training iteration did; one CSV row.
struct IterationStats {
  /// 0-based; also the iteration index of the RNG streams.
  std::size_t iteration = 0;
  /// Summary of the returns R_i of this iteration's samples (before the update).
  Summary returns;
  /// Mean TLTL robustness of the samples, when a robustness callable was given.
  std::optional<double> mean_robustness;
  /// Fraction of samples with robustness > 0 (satisfying the spec), when given.
  std::optional<double> satisfied_fraction;
  /// The REPS temperature (step-based: mean over time steps).
  double eta = 0.0;
  /// KL of the weights to uniform (step-based: mean over time steps).
  double kl = 0.0;
  /// Wall-clock seconds of the iteration (rollouts, rewards, update). The only column that
  /// differs between runs with the same seed.
  double seconds = 0.0;
};

/// Returns the CSV header line (with a trailing newline):
/// iteration,mean_return,std_return,min_return,max_return,mean_robustness,
/// satisfied_fraction,eta,kl,seconds
std::string CsvHeader();

/// Returns one CSV line (with a trailing newline). Numbers are written in the shortest form
/// that reads back to the same double; the robustness columns are empty when not given.
std::string CsvRow(const IterationStats& stats);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_TRAINING_LOG_H_
