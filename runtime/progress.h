// Progress reporter: the live training progress line on stderr (or any stream).
#ifndef TLTL_RUNTIME_PROGRESS_H_
#define TLTL_RUNTIME_PROGRESS_H_

#include <cstddef>
#include <iosfwd>
#include <string>

namespace tltl::rt {

/// How progress is shown.
enum class ProgressMode {
  /// kTerminal when the stream is std::cerr and stderr is a terminal, else kPlain.
  kAuto,
  /// One line rewritten in place with a carriage return after every iteration.
  kTerminal,
  /// A plain line for the first, every plain_every-th and the last iteration (for CI logs).
  kPlain,
  /// Nothing.
  kOff,
};

/// Where and how progress is shown.
struct ProgressOptions {
  ProgressMode mode = ProgressMode::kAuto;
  /// In kPlain mode, print every plain_every-th iteration (0 is treated as 1).
  std::size_t plain_every = 10;
  /// The stream; nullptr means std::cerr.
  std::ostream* stream = nullptr;
};

/// Returns the progress text for 0-based `iteration` of `total`: e.g.
/// "iter 12/200  best 1.234  mean 0.9876  ETA 0:01:23". `eta_seconds` < 0 prints "ETA --".
std::string FormatProgress(std::size_t iteration, std::size_t total, double best, double mean,
                           double eta_seconds);

/// Writes the progress line of a training run.
class ProgressReporter {
 public:
  /// A reporter for a run of `total` iterations. kAuto is resolved here.
  ProgressReporter(const ProgressOptions& options, std::size_t total);
  /// Finishes the line in kTerminal mode if Finish() was not called.
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Reports 0-based `iteration` done after `elapsed_seconds` in total; the ETA is the mean
  /// time per iteration so far times the iterations left.
  void Update(std::size_t iteration, double best, double mean, double elapsed_seconds);
  /// Ends the line in kTerminal mode (a newline), so later output starts on a fresh line.
  void Finish();
  /// Returns the resolved mode (never kAuto).
  ProgressMode mode() const { return mode_; }

 private:
  ProgressMode mode_;
  std::size_t plain_every_;
  std::ostream* stream_;
  std::size_t total_;
  std::size_t last_width_ = 0;
  bool line_open_ = false;
};

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_PROGRESS_H_
