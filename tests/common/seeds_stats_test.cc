// Seed lists as typed on the command line, and the intervals of the results table.
#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/seeds.h"
#include "common/stats.h"

namespace skyroute {
namespace {

TEST(Seeds, RangesAndLists) {
  EXPECT_EQ(parseSeedList("7"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parseSeedList("1-3,7"), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(parseSeedList("1-30").size(), 30u);
  EXPECT_EQ(parseSeedList("0"), (std::vector<std::uint64_t>{0}));
}

TEST(Seeds, BadListsAreRefused) {
  for (const char* bad : {"", "a", "1,,2", "3-1", "1,1", "-2", "1-", "1.5", "1-200000"}) {
    EXPECT_THROW(parseSeedList(bad), UsageError) << bad;
  }
}

TEST(Stats, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(studentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(studentT975(29), 2.045);
  EXPECT_NEAR(studentT975(60), 2.000, 1e-3);
  EXPECT_NEAR(studentT975(120), 1.980, 1e-3);
}

TEST(Stats, MeanInterval) {
  const MeanInterval m = meanInterval95({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.half_width, 4.303 / std::sqrt(3.0), 1e-12);  // sd = 1
  EXPECT_EQ(m.count, 3);
  const MeanInterval single = meanInterval95({5.0});
  EXPECT_EQ(single.mean, 5.0);
  EXPECT_EQ(single.half_width, 0.0);
}

}  // namespace
}  // namespace skyroute
