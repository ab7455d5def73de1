// Tests of the progress reporter: line format, plain every-k lines, carriage-return mode.
#include "runtime/progress.h"

#include <sstream>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

TEST(FormatProgressTest, ShowsIterationBestMeanAndEta) {
  EXPECT_EQ(FormatProgress(11, 200, 1.5, -0.25, 83.4),
            "iter 12/200  best 1.5  mean -0.25  ETA 0:01:23");
  EXPECT_EQ(FormatProgress(0, 3, 2.0, 1.0, 3725.0), "iter 1/3  best 2  mean 1  ETA 1:02:05");
  EXPECT_EQ(FormatProgress(0, 3, 2.0, 1.0, -1.0), "iter 1/3  best 2  mean 1  ETA --");
}

TEST(ProgressReporterTest, PlainModePrintsFirstEveryKthAndLast) {
  std::ostringstream out;
  {
    ProgressReporter progress({ProgressMode::kPlain, 3, &out}, 7);
    EXPECT_EQ(progress.mode(), ProgressMode::kPlain);
    for (std::size_t i = 0; i < 7; ++i) progress.Update(i, 1.0, 0.5, static_cast<double>(i + 1));
    progress.Finish();
  }
  EXPECT_EQ(out.str(),
            "iter 1/7  best 1  mean 0.5  ETA 0:00:06\n"
            "iter 3/7  best 1  mean 0.5  ETA 0:00:04\n"
            "iter 6/7  best 1  mean 0.5  ETA 0:00:01\n"
            "iter 7/7  best 1  mean 0.5  ETA 0:00:00\n");
}

TEST(ProgressReporterTest, TerminalModeRewritesOneLine) {
  std::ostringstream out;
  ProgressReporter progress({ProgressMode::kTerminal, 10, &out}, 100);
  progress.Update(9, 12.5, 3.0, 10.0);
  progress.Update(10, 2.0, 1.0, 11.0);
  const std::string before_finish = out.str();
  EXPECT_EQ(before_finish.find('\n'), std::string::npos);
  progress.Finish();
  const std::string first = "iter 10/100  best 12.5  mean 3  ETA 0:01:30";
  const std::string second = "iter 11/100  best 2  mean 1  ETA 0:01:29";
  // The shorter second line is padded to erase the first.
  EXPECT_EQ(out.str(),
            "\r" + first + "\r" + second + std::string(first.size() - second.size(), ' ') + "\n");
}

TEST(ProgressReporterTest, OffPrintsNothingAndAutoOnAStringIsPlain) {
  std::ostringstream off_out;
  {
    ProgressReporter off({ProgressMode::kOff, 1, &off_out}, 3);
    off.Update(0, 1, 1, 1);
  }
  EXPECT_EQ(off_out.str(), "");
  std::ostringstream auto_out;
  ProgressReporter automatic({ProgressMode::kAuto, 1, &auto_out}, 3);
  EXPECT_EQ(automatic.mode(), ProgressMode::kPlain);
}

}  // namespace
}  // namespace tltl::rt
