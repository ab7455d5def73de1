// Tests of ParallelFor: every index once, lowest-index error, exceptions become errors.
#include "runtime/parallel_for.h"

#include <atomic>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

TEST(ParallelForTest, RunsEveryIndexExactlyOnce) {
  for (unsigned threads : {1u, 2u, 8u}) {
    for (std::size_t count : {0u, 1u, 5u, 100u}) {
      std::vector<std::atomic<int>> hits(count);
      const Status s = ParallelFor(count, threads, [&](std::size_t i) {
        hits[i].fetch_add(1);
        return Status::Ok();
      });
      EXPECT_TRUE(s.ok());
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << i;
    }
  }
}

TEST(ParallelForTest, ReportsTheLowestFailingIndexForAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 8u}) {
    const Status s = ParallelFor(50, threads, [](std::size_t i) {
      return i % 7 == 3 ? Status::Error("bad " + std::to_string(i)) : Status::Ok();
    });
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message(), "bad 3");
  }
}

TEST(ParallelForTest, ExceptionsBecomeErrors) {
  const Status s = ParallelFor(4, 2, [](std::size_t i) -> Status {
    if (i == 2) throw std::runtime_error("boom");
    return Status::Ok();
  });
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "exception: boom");
}

TEST(ParallelForTest, ZeroThreadsMeansHardwareConcurrency) {
  EXPECT_GE(ResolveThreadCount(0), 1u);
  EXPECT_EQ(ResolveThreadCount(3), 3u);
}

}  // namespace
}  // namespace tltl::rt
