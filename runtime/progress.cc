// Progress reporter: carriage-return updates on a terminal, periodic plain lines otherwise.
#include "runtime/progress.h"

#include <unistd.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

namespace tltl::rt {
namespace {

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "--";
  const auto total = static_cast<long long>(std::llround(seconds));
  return fmt::format("{}:{:02}:{:02}", total / 3600, (total / 60) % 60, total % 60);
}

}  // namespace

std::string FormatProgress(std::size_t iteration, std::size_t total, double best, double mean,
                           double eta_seconds) {
  return fmt::format("iter {}/{}  best {:.6g}  mean {:.6g}  ETA {}", iteration + 1, total, best,
                     mean, FormatDuration(eta_seconds));
}

ProgressReporter::ProgressReporter(const ProgressOptions& options, std::size_t total)
    : mode_(options.mode),
      plain_every_(options.plain_every == 0 ? 1 : options.plain_every),
      stream_(options.stream != nullptr ? options.stream : &std::cerr),
      total_(total) {
  if (mode_ == ProgressMode::kAuto) {
    const bool terminal = stream_ == &std::cerr && isatty(STDERR_FILENO) == 1;
    mode_ = terminal ? ProgressMode::kTerminal : ProgressMode::kPlain;
  }
}

ProgressReporter::~ProgressReporter() { Finish(); }

void ProgressReporter::Update(std::size_t iteration, double best, double mean,
                              double elapsed_seconds) {
  if (mode_ == ProgressMode::kOff) return;
  const double done = static_cast<double>(iteration + 1);
  const double left = static_cast<double>(total_ > iteration + 1 ? total_ - iteration - 1 : 0);
  const std::string text =
      FormatProgress(iteration, total_, best, mean, elapsed_seconds / done * left);
  if (mode_ == ProgressMode::kTerminal) {
    // Pad with spaces so a shorter line fully covers the previous one.
    const std::size_t pad = last_width_ > text.size() ? last_width_ - text.size() : 0;
    *stream_ << '\r' << text << std::string(pad, ' ') << std::flush;
    last_width_ = text.size();
    line_open_ = true;
    return;
  }
  const bool first = iteration == 0;
  const bool last = iteration + 1 >= total_;
  if (first || last || (iteration + 1) % plain_every_ == 0) *stream_ << text << '\n' << std::flush;
}

void ProgressReporter::Finish() {
  if (line_open_) *stream_ << '\n' << std::flush;
  line_open_ = false;
}

}  // namespace tltl::rt
