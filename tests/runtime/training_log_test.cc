// Tests of the training log: overflow-free summaries and the exact CSV format.
#include "runtime/training_log.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

TEST(SummarizeTest, MeanStdMinMax) {
  const std::vector<double> v = {1, 2, 3, 4};
  const Summary s = Summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
}

TEST(SummarizeTest, HugeValuesStayFinite) {
  const double big = std::numeric_limits<double>::max();
  const std::vector<double> v = {big, -big, big, -big};
  const Summary s = Summarize(v);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.std, big);
  EXPECT_EQ(Summarize(std::vector<double>{0, 0}).std, 0.0);
  EXPECT_EQ(Summarize(std::vector<double>{}).mean, 0.0);
}

TEST(CsvTest, HeaderAndRows) {
  EXPECT_EQ(CsvHeader(),
            "iteration,mean_return,std_return,min_return,max_return,mean_robustness,"
            "satisfied_fraction,eta,kl,seconds\n");
  IterationStats stats;
  stats.iteration = 3;
  stats.returns = {-0.5, 0.25, -1, 0.1};
  stats.eta = 0.125;
  stats.kl = 0.5;
  stats.seconds = 2;
  EXPECT_EQ(CsvRow(stats), "3,-0.5,0.25,-1,0.1,,,0.125,0.5,2\n");
  stats.mean_robustness = -0.75;
  stats.satisfied_fraction = 0.2;
  EXPECT_EQ(CsvRow(stats), "3,-0.5,0.25,-1,0.1,-0.75,0.2,0.125,0.5,2\n");
}

TEST(CsvTest, NumbersRoundTrip) {
  IterationStats stats;
  stats.returns.mean = 0.1 + 0.2;  // 0.30000000000000004
  const std::string row = CsvRow(stats);
  EXPECT_NE(row.find("0.30000000000000004"), std::string::npos) << row;
}

}  // namespace
}  // namespace tltl::rt
