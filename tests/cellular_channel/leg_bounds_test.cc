// A straight leg shown quiet from each site's RSRP at its nearest and farthest points
// (leg_bounds.h), worked by hand under the empirical model: RSRP falls by 10.55 dB per
// decade of distance, so one site leads another by 10.55 log10(d_other / d_serving).
#include "cellular_channel/leg_bounds.h"

#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "common/scenario.h"

namespace skyroute {
namespace {

// The leg from (0, 125) to (400, 125), A at its middle and B `offset_m` beside it.
Scenario besideTheLeg(double offset_m, const std::string& model = "empirical") {
  return parseScenario(
      "name: beside\narea: {width_m: 1000, height_m: 1000, cell_size_m: 250}\n"
      "flight: {altitude_m: 80, speed_mps: 15}\nsites:\n"
      "  - {name: A, x_m: 200, y_m: 125}\n"
      "  - {name: B, x_m: 200, y_m: " +
          std::to_string(125.0 + offset_m) +
          "}\nstart: [0, 0]\ngoal: [1, 0]\nchannel: {model: " + model + "}\n",
      "beside.yaml");
}

bool quiet(const Scenario& s) {
  return quietByBounds(s, *makeChannelModel(s), {0.0, 125.0}, {400.0, 125.0}, 0,
                       s.channel.mobility);
}

TEST(LegBounds, ASiteBesideTheLegCountsAtItsNearestPointNotAtTheEnds) {
  // A is least at the ends, 200 m away. B 300 m beside the middle: at most
  // 10.55 log10(200 / 300) = -1.86 dB above A, under A3's 3 dB; SINR at least
  // 1.86 + 3.01 (load 0.5) dB, above Qout (-5 dB): quiet.
  EXPECT_TRUE(quiet(besideTheLeg(300.0)));
  // B 100 m beside: 10.55 log10(200 / 100) = 3.18 dB at the middle, though at the ends,
  // 223.6 m away, it is 0.51 dB under A.
  EXPECT_FALSE(quiet(besideTheLeg(100.0)));
  // 3 dB exactly: B at 200 / 10^(3 / 10.55) = 103.9 m; a metre either side decides.
  EXPECT_FALSE(quiet(besideTheLeg(103.0)));
  EXPECT_TRUE(quiet(besideTheLeg(105.0)));
}

// The SINR's bound over a piece: A's least RSRP at the piece's ends against B's greatest
// at its nearest point, 3.01 dB for the load 0.5 (the noise is 43 dB below B). Over the
// whole leg 10.55 log10(300 / 200) + 3.01 = 4.87 dB; halved twice, the worst piece
// [0, 100] m has A 200 m away and B 316.2 m: 5.11 dB; halved three times [0, 50] m, B
// 335.4 m: 5.38 dB.
TEST(LegBounds, TheSinrBoundIsHalvedUntilItHoldsQout) {
  Scenario s = besideTheLeg(300.0);
  for (const auto& [qout_db, quiet_there] :
       {std::pair{4.8, true}, {5.0, true}, {5.3, true}, {5.5, false}}) {
    s.channel.mobility.qout_db = qout_db;
    EXPECT_EQ(quiet(s), quiet_there) << qout_db;
  }
}

TEST(LegBounds, OnlyAModelThatFallsWithDistanceIsBounded) {
  // TR 36.777's RSRP is not a function of the distance alone (LoS by probability).
  EXPECT_FALSE(quiet(besideTheLeg(300.0, "tr36777_uma_av")));
  EXPECT_TRUE(quiet(besideTheLeg(300.0, "ideal_disc")));
}

}  // namespace
}  // namespace skyroute
