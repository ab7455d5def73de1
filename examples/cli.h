// The command line of the example programs: CLI11 with the options they share, under one
// name and with the runtime's own limits (trainer.h, policy_run.h, reps_weights.h).
#ifndef TLTL_EXAMPLES_CLI_H_
#define TLTL_EXAMPLES_CLI_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "runtime/policy_run.h"
#include "runtime/reps_weights.h"
#include "runtime/trainer.h"

namespace tltl::examples {

/// A finite number (CLI11 reads `inf` and `nan` as doubles).
inline const CLI::Validator kFinite(
    [](const std::string& text) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(text, v)) return "not a number: " + text;
      return std::isfinite(v) ? std::string() : "must be finite, got " + text;
    },
    "FINITE");

/// A finite number > 0.
inline const CLI::Validator kPositive(
    [](const std::string& text) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(text, v)) return "not a number: " + text;
      return std::isfinite(v) && v > 0 ? std::string() : "must be finite and > 0, got " + text;
    },
    "POSITIVE");

/// A finite number >= 0.
inline const CLI::Validator kNonNegative(
    [](const std::string& text) -> std::string {
      double v = 0;
      if (!CLI::detail::lexical_cast(text, v)) return "not a number: " + text;
      return std::isfinite(v) && v >= 0 ? std::string() : "must be finite and >= 0, got " + text;
    },
    "NONNEGATIVE");

/// `--iterations N`: 1 .. rt::kMaxIterations.
inline CLI::Option* AddIterations(CLI::App& app, std::size_t* iterations) {
  return app.add_option("--iterations", *iterations, "training iterations")
      ->check(CLI::Range(std::size_t{1}, rt::kMaxIterations));
}

/// `--samples N`: rollouts per iteration, 2 .. rt::kMaxSamples.
inline CLI::Option* AddSamples(CLI::App& app, std::size_t* samples) {
  return app.add_option("--samples", *samples, "rollouts per iteration")
      ->check(CLI::Range(std::size_t{2}, rt::kMaxSamples));
}

/// `--threads N`: rollout threads, 0 (the hardware concurrency) .. 256.
inline CLI::Option* AddThreads(CLI::App& app, unsigned* threads) {
  return app.add_option("--threads", *threads, "rollout threads (0: all cores)")
      ->check(CLI::Range(0u, 256u));
}

/// `--seed N`: the seed of all random streams.
inline CLI::Option* AddSeed(CLI::App& app, std::uint64_t* seed) {
  return app.add_option("--seed", *seed, "seed of all random streams");
}

/// `--epsilon X`: the REPS KL bound, finite and >= rt::kMinEpsilon (as the trainer checks).
inline CLI::Option* AddEpsilon(CLI::App& app, double* epsilon) {
  return app.add_option("--epsilon", *epsilon, "REPS KL bound")
      ->check(kFinite)
      ->check(CLI::Range(rt::kMinEpsilon, std::numeric_limits<double>::max()));
}

/// `--eval-runs N`: episodes of the learned mean policy scored after training.
inline CLI::Option* AddEvalRuns(CLI::App& app, std::size_t* runs) {
  return app.add_option("--eval-runs", *runs, "episodes of the learned mean policy to score")
      ->check(CLI::Range(std::size_t{1}, rt::kMaxEpisodes));
}

/// `--csv FILE`: the training log.
inline CLI::Option* AddCsv(CLI::App& app, std::string* csv) {
  return app.add_option("--csv", *csv, "training log (CSV)");
}

/// `--paths FILE`: the end-effector paths of the scored episodes (gnuplot data blocks).
inline CLI::Option* AddPaths(CLI::App& app, std::string* paths) {
  return app.add_option("--paths", *paths,
                        "end-effector paths of the scored episodes (gnuplot data)");
}

/// `--trajectories DIR`: the scored episodes as CSV files for `tltlc eval`.
inline CLI::Option* AddTrajectories(CLI::App& app, std::string* dir) {
  return app.add_option("--trajectories", *dir,
                        "write the scored episodes to DIR/episode_R.csv (the CSV `tltlc eval` "
                        "reads) and their robustness to DIR/robustness.csv");
}

/// Parses the command line. Returns -1 to go on, or the exit status to return: 0 after
/// --help (printed to stdout), 2 on a usage error (printed to stderr, naming the flag).
inline int ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return -1;
}

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_CLI_H_
