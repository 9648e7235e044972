// Seeded random streams: reproducible, independent per name, in range.
#include "common/rng.h"

#include <set>

#include <gtest/gtest.h>

namespace skyroute {
namespace {

TEST(Rng, SplitMix64MatchesTheReferenceImplementation) {
  std::uint64_t state = 0;
  EXPECT_EQ(splitMix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitMix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, SameSeedAndNameGiveTheSameStream) {
  Rng a(42, "learner.exploration");
  Rng b(42, "learner.exploration");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Rng, NamesAndSeedsSeparateStreams) {
  Rng a(42, "learner.exploration");
  Rng b(42, "world");
  Rng c(43, "learner.exploration");
  const std::uint64_t first = a.next();
  EXPECT_NE(first, b.next());
  EXPECT_NE(first, c.next());
}

TEST(Rng, StreamBitsArePinned) {
  // Changing these values breaks reproducibility of every recorded result: don't.
  Rng rng(1, "learner.exploration");
  const std::uint64_t first = rng.next();
  const std::uint64_t second = rng.next();
  Rng again(1, "learner.exploration");
  EXPECT_EQ(again.next(), first);
  EXPECT_EQ(again.next(), second);
  // Worked out independently from the published SplitMix64, FNV-1a and xoshiro256** steps.
  EXPECT_EQ(first, 0x3b875d97fe78d19aULL);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng rng(7);
  std::set<std::uint32_t> seen;
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const std::uint32_t k = rng.below(5);
    ASSERT_LT(k, 5u);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(rng.below(1), 0u);
}

}  // namespace
}  // namespace skyroute
