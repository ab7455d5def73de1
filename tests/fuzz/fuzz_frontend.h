// The front-end fuzz target shared by the libFuzzer binary (tltl_fuzz_frontend) and the
// standalone replay driver (tltl_fuzz_replay): one call runs one input through every stage.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tltl::fuzz {

/// Inputs longer than this are ignored by default, so that every fuzzing run stays fast.
/// The replay driver lifts the cap for the corpus files, so that a reproducer that needs a
/// big input (deep nesting that overflows the stack) still fails the test.
inline constexpr std::size_t kMaxInputSize = 8192;

/// The line that separates the spec from the trajectory CSV in an input: the bytes before
/// the first "\n%%\n" are the spec, the bytes after it are fed to the CSV reader. Without
/// it the whole input is the spec and the CSV reader gets the input's second half.
inline constexpr char kCsvSeparator[] = "\n%%\n";

/// What one input reached.
enum class Outcome {
  kSkipped,      // longer than max_size
  kRejected,     // the spec has errors
  kCompiled,     // the spec compiled; summary, interpreter and CSV reader ran
  kInterpreted,  // as kCompiled, and it had formulas and state to evaluate
};

/// Runs one input: compiles it (and renders the diagnostics), then exercises the summary,
/// the reference interpreter on a small trajectory derived from the bytes and the CSV
/// reader. Aborts (a crash for the fuzzer) when one of the invariants it checks is broken.
Outcome RunFrontendInput(const std::uint8_t* data, std::size_t size,
                         std::size_t max_size = kMaxInputSize);

}  // namespace tltl::fuzz
