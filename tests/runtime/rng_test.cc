// Tests of the random streams: splitmix64 values, stream derivation, uniform/normal draws.
#include "runtime/rng.h"

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

namespace tltl::rt {
namespace {

static_assert(std::uniform_random_bit_generator<Rng>);

TEST(SplitMix64Test, MatchesReferenceSequence) {
  // The reference splitmix64 generator seeded with 0 outputs these first two values.
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
}

TEST(StreamSeedTest, IsTheDocumentedComposition) {
  EXPECT_EQ(StreamSeed(7, 3, 5), SplitMix64(SplitMix64(SplitMix64(7) ^ 3) ^ 5));
}

TEST(StreamSeedTest, DistinctTriplesGiveDistinctSeeds) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    for (std::uint64_t iteration = 0; iteration < 32; ++iteration) {
      for (std::uint64_t sample = 0; sample < 32; ++sample) {
        seeds.insert(StreamSeed(seed, iteration, sample));
      }
    }
  }
  EXPECT_EQ(seeds.size(), 8u * 32u * 32u);
}

TEST(RngTest, SameTripleSameStreamOtherTripleOtherStream) {
  Rng a = Rng::ForSample(1, 2, 3);
  Rng b = Rng::ForSample(1, 2, 3);
  Rng c = Rng::ForSample(1, 3, 2);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    differs = differs || x != c.Normal();
  }
  EXPECT_TRUE(differs);
}

TEST(RngTest, UniformIsInUnitIntervalWithUniformMoments) {
  Rng rng(42);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum_sq / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(RngTest, NormalHasStandardMoments) {
  Rng rng(7);
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.02);
  EXPECT_NEAR(sum_4 / n, 3.0, 0.1);
}

TEST(RngTest, WorksWithStandardDistributions) {
  Rng rng(3);
  std::uniform_int_distribution<int> die(1, 6);
  for (int i = 0; i < 100; ++i) {
    const int v = die(rng);
    EXPECT_GE(v, 1);
    EXPECT_LE(v, 6);
  }
}

}  // namespace
}  // namespace tltl::rt
