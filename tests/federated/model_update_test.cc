// The federation's update codec: changed entries only where that is smaller, bit-exact
// round trips, and every malformed update refused with its reason.
#include "federated/model_update.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace skyroute {
namespace {

TEST(ModelUpdate, AFirstUpdateCarriesEveryEntryAndReadsBackBitForBit) {
  const std::vector<double> values = {0.1, -2.5, 3.0, 0.0};
  const std::vector<std::uint32_t> visits = {1, 0, 7, 2};
  const ModelUpdate u = updateOf(3, 5, 99, values, visits, {}, {});
  EXPECT_FALSE(u.changed_only);
  const std::string bytes = encodeUpdate(u);
  // 32 bytes of header, 12 an entry.
  EXPECT_EQ(bytes.size(), 32u + 4u * 12u);
  EXPECT_EQ(bytes.size(), wholeTableBytes(4));
  const ModelUpdate back = decodeUpdate(bytes, 4);
  EXPECT_EQ(back.learner, 3u);
  EXPECT_EQ(back.round, 5u);
  EXPECT_EQ(back.steps, 99u);
  EXPECT_EQ(back.values, values);
  EXPECT_EQ(back.visits, visits);
}

// A network's parameters (kind 2): 32 bytes of header, 4 an entry, one visit count of 4;
// the floats back bit for bit; a value that is not a float, changed entries or visits
// that differ are not a network update; a NaN is refused by the reader; a wrong length too.
TEST(ModelUpdate, ANetworksParametersTravelAsFloatsWithOneVisitCount) {
  ModelUpdate u{1, 2, 300, 3, false, {}, {0.5, -0.1f, 1e-8f}, {300, 300, 300}};
  u.network = true;
  const std::string bytes = encodeUpdate(u);
  EXPECT_EQ(bytes.size(), 32u + 3u * 4u + 4u);
  EXPECT_EQ(bytes.size(), wholeTableBytes(3, true));
  EXPECT_EQ(static_cast<int>(bytes[5]), 2);
  const ModelUpdate back = decodeUpdate(bytes, 3);
  EXPECT_TRUE(back.network);
  EXPECT_FALSE(back.changed_only);
  EXPECT_EQ(back.values, u.values);
  EXPECT_EQ(back.visits, u.visits);
  EXPECT_EQ(back.steps, 300u);
  ModelUpdate not_float = u;
  not_float.values[1] = 0.1;  // not a float
  EXPECT_THROW(encodeUpdate(not_float), std::logic_error);
  ModelUpdate uneven = u;
  uneven.visits[2] = 1;
  EXPECT_THROW(encodeUpdate(uneven), std::logic_error);
  ModelUpdate nan = u;
  nan.values[0] = std::nan("");
  try {
    decodeUpdate(encodeUpdate(nan), 3);
    ADD_FAILURE() << "a NaN was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a value that is not finite");
  }
  EXPECT_THROW(decodeUpdate(bytes.substr(0, bytes.size() - 1), 3), std::invalid_argument);
}

TEST(ModelUpdate, OnlyTheChangedEntriesTravelWhenThatIsSmaller) {
  std::vector<double> known(8, 0.0), values(8, 0.0);
  std::vector<std::uint32_t> known_visits(8, 1), visits(8, 1);
  values[2] = -1.0;  // a value changed
  visits[6] = 4;     // a count changed
  const ModelUpdate u = updateOf(0, 1, 10, values, visits, known, known_visits);
  ASSERT_TRUE(u.changed_only);
  EXPECT_EQ(u.index, (std::vector<std::uint32_t>{2, 6}));
  EXPECT_EQ(encodeUpdate(u).size(), 32u + 2u * 16u);
  std::vector<double> held = known;
  std::vector<std::uint32_t> held_visits = known_visits;
  applyUpdate(decodeUpdate(encodeUpdate(u), 8), held, held_visits);
  EXPECT_EQ(held, values);
  EXPECT_EQ(held_visits, visits);
}

TEST(ModelUpdate, MostEntriesChangedTravelAsTheWholeTable) {
  // 6 of 8 changed: 6 x 16 = 96 bytes >= 8 x 12 = 96, so the whole table.
  std::vector<double> known(8, 0.0), values(8, 1.0);
  values[0] = values[1] = 0.0;
  const std::vector<std::uint32_t> visits(8, 0);
  EXPECT_FALSE(updateOf(0, 0, 0, values, visits, known, visits).changed_only);
  values[2] = 0.0;  // 5 changed: 80 < 96
  EXPECT_TRUE(updateOf(0, 0, 0, values, visits, known, visits).changed_only);
}

TEST(ModelUpdate, NothingChangedIsAnEmptyUpdateThatStillReads) {
  const std::vector<double> values(4, 2.0);
  const std::vector<std::uint32_t> visits(4, 3);
  const ModelUpdate u = updateOf(1, 2, 3, values, visits, values, visits);
  EXPECT_TRUE(u.changed_only);
  EXPECT_TRUE(decodeUpdate(encodeUpdate(u), 4).values.empty());
}

std::string whole(const std::vector<double>& values) {
  return encodeUpdate(
      updateOf(0, 0, 0, values, std::vector<std::uint32_t>(values.size(), 0), {}, {}));
}

void expectRefused(const std::string& bytes, std::uint32_t pairs, const std::string& reason) {
  try {
    decodeUpdate(bytes, pairs);
    ADD_FAILURE() << "accepted; expected: " << reason;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(ModelUpdate, MalformedUpdatesAreRefusedWithTheirReason) {
  const std::string good = whole({1.0, 2.0, 3.0});
  expectRefused(good.substr(0, 20), 3, "shorter than its header");
  expectRefused(good.substr(0, good.size() - 1), 3, "bytes, not");
  expectRefused(good + "x", 3, "bytes, not");
  expectRefused(good, 4, "a table of 3 entries, not 4");
  std::string other = good;
  other[0] = 'X';
  expectRefused(other, 3, "not a model update of version 1");
  expectRefused(whole({1.0, std::nan(""), 3.0}), 3, "not finite");
  expectRefused(whole({1.0, INFINITY, 3.0}), 3, "not finite");
  ModelUpdate unordered{0, 0, 0, 3, true, {2, 1}, {1.0, 2.0}, {0, 0}};
  expectRefused(encodeUpdate(unordered), 3, "not ascending");
  ModelUpdate outside{0, 0, 0, 3, true, {3}, {1.0}, {0}};
  expectRefused(encodeUpdate(outside), 3, "out of range");
}

}  // namespace
}  // namespace skyroute
