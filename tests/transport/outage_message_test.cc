// The outage probabilities of rewards.outage_per_s travel in the radio map (per cell) and
// the link report (per slot): both ways, empty without the key, refused when out of
// [0, 1] or of the wrong length; and a radio map recorded before the field existed still
// decodes.
#include <gtest/gtest.h>

#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"

namespace skyroute {
namespace {

RadioMap twoCellMap() {
  RadioMap radio;
  radio.grid = Grid(2, 1, 100.0);
  radio.serving_site = {0, 0};
  radio.reliable = {1, 0};
  radio.reliable_zone = {{{50.0, 50.0}, 60.0}};
  return radio;
}

TEST(OutageMessages, TheRadioMapCarriesItsProbabilities) {
  RadioMap radio = twoCellMap();
  EXPECT_TRUE(fromMsg(toMsg("r", "ideal_disc", radio), radio.grid).outage_probability.empty());
  radio.outage_probability = {0.25, 1.0};
  EXPECT_EQ(fromMsg(toMsg("r", "ideal_disc", radio), radio.grid).outage_probability,
            radio.outage_probability);
  msg::RadioMap m = toMsg("r", "ideal_disc", radio);
  m.outage_probability({0.25, 1.5});
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
  m.outage_probability({0.25});
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
}

// The mobility legs of rewards.handover travel in the radio map whole, and a message
// whose columns disagree or whose indices leave the map or the legs is refused.
TEST(OutageMessages, TheRadioMapCarriesTheMobilityLegs) {
  RadioMap radio = twoCellMap();
  EXPECT_TRUE(fromMsg(toMsg("r", "ideal_disc", radio), radio.grid).legs.empty());
  MobilityLegs& legs = radio.legs;
  legs.actions = 4;
  legs.state = {0, 1};
  legs.serving = {0, 3};
  legs.next = {1, 0, 0, 0, 1, 1, 1, 1};
  legs.handovers = {1, 0, 0, 0, 0, 0, 0, 0};
  legs.failures = {0, 0, 0, 0, 0, 0, 2, 0};
  const MobilityLegs back = fromMsg(toMsg("r", "ideal_disc", radio), radio.grid).legs;
  EXPECT_EQ(back.actions, 4);
  EXPECT_EQ(back.state, legs.state);
  EXPECT_EQ(back.serving, legs.serving);
  EXPECT_EQ(back.next, legs.next);
  EXPECT_EQ(back.handovers, legs.handovers);
  EXPECT_EQ(back.failures, legs.failures);
  msg::RadioMap m = toMsg("r", "ideal_disc", radio);
  m.leg_next({1, 0, 0, 0, 1, 1, 1, 2});  // entry 2 does not exist
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
  m = toMsg("r", "ideal_disc", radio);
  m.leg_state({0, 2});  // a 2-cell map has no state 2
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
  m = toMsg("r", "ideal_disc", radio);
  m.leg_failures({0});
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
  m = toMsg("r", "ideal_disc", radio);
  m.leg_actions(0);
  EXPECT_THROW(fromMsg(m, radio.grid), BadMessage);
}

TEST(OutageMessages, TheLinkReportCarriesItsProbabilities) {
  LinkReport report;
  report.tick = 3;
  report.serving_site = {1, -1};
  report.reliable = {1, 0};
  EXPECT_TRUE(fromMsg(toMsg("r", report)).outage_probability.empty());
  report.outage_probability = {0.125, 0.0};
  EXPECT_EQ(fromMsg(toMsg("r", report)).outage_probability, report.outage_probability);
  msg::LinkReport m = toMsg("r", report);
  m.outage_probability({-0.1, 0.0});
  EXPECT_THROW(fromMsg(m), BadMessage);
}

// The older payloads are today's without their last 4 bytes (answers_from_map), 24 more
// (the mobility legs' long and five empty sequences) and 4 more (outage_probability's
// empty length): they no longer decode as they are, and decode whole, the same map, as
// grown payloads.
TEST(OutageMessages, ARadioMapRecordedBeforeTheFieldStillDecodes) {
  const RadioMap radio = twoCellMap();
  const std::vector<std::uint8_t> today =
      encodePayload<msg::RadioMapPubSubType>(toMsg("run-1", "ideal_disc", radio));
  for (std::size_t cut : {4u, 28u, 32u}) {
    std::vector<std::uint8_t> bytes(today.begin(), today.end() - static_cast<long>(cut));
    msg::RadioMap m;
    EXPECT_FALSE(decodePayload<msg::RadioMapPubSubType>(bytes, m));
    ASSERT_TRUE(decodeGrownPayload<msg::RadioMapPubSubType>(bytes, m, 8)) << cut;
    EXPECT_EQ(m.run_id(), "run-1");
    EXPECT_EQ(m.model(), "ideal_disc");
    EXPECT_EQ(m.reliable(), (std::vector<std::uint8_t>{1, 0}));
    EXPECT_TRUE(m.outage_probability().empty());
    EXPECT_TRUE(m.leg_state().empty());
    EXPECT_EQ(m.answers_from_map(), 0);
    // A payload cut anywhere else stays refused.
    bytes.resize(bytes.size() - 3);
    EXPECT_FALSE(decodeGrownPayload<msg::RadioMapPubSubType>(bytes, m, 8)) << cut;
  }
}

}  // namespace
}  // namespace skyroute
