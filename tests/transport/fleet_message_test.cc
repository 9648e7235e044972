// The fleet topics (idl/skyroute_fleet.idl): a plan travels whole, every UAV a DDS
// instance keyed by its index; a plan, state, link or sites sample whose sizes, indices
// or numbers are wrong is refused with BadMessage, so a process counts it and drops it.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "idl/skyroute_fleetPubSubTypes.h"
#include "transport/fleet_messages.h"

namespace skyroute {
namespace {

const Grid kGrid(4, 3, 100.0);

FleetFlight twoUavs() {
  FleetFlight f;
  f.planner = "fleet_prioritised";
  f.sample_s = 0.5;
  f.samples = 21;
  TimedRoute a;
  a.id = "U1";
  a.departure_s = 2.0;
  a.arrived = true;
  a.steps = {{{0, 0, 0}, 7.0}, {{1, 0, 0}, 13.5}, {{1, 1, 1}, 20.0}};
  TimedRoute b;
  b.id = "U2";
  b.steps = {{{3, 2, 0}, 5.0}};
  f.routes = {a, b};
  return f;
}

TEST(FleetMessages, APlanTravelsWhole) {
  const FleetFlight f = twoUavs();
  const FleetFlight back = fromMsg(toMsg("r", f), kGrid, 2);
  EXPECT_EQ(back.planner, "fleet_prioritised");
  EXPECT_EQ(back.sample_s, 0.5);
  EXPECT_EQ(back.samples, 21u);
  ASSERT_EQ(back.routes.size(), 2u);
  EXPECT_EQ(back.routes[0].id, "U1");
  EXPECT_EQ(back.routes[0].departure_s, 2.0);
  EXPECT_TRUE(back.routes[0].arrived);
  ASSERT_EQ(back.routes[0].steps.size(), 3u);
  EXPECT_EQ(back.routes[0].steps[2].cell, (Cell{1, 1, 1}));
  EXPECT_EQ(back.routes[0].steps[1].time_s, 13.5);
  EXPECT_FALSE(back.routes[1].arrived);
  ASSERT_EQ(back.routes[1].steps.size(), 1u);
  EXPECT_EQ(back.routes[1].steps[0].cell, (Cell{3, 2, 0}));
}

TEST(FleetMessages, ABadPlanIsRefused) {
  const msg::FleetPlan good = toMsg("r", twoUavs());
  const auto refused = [](msg::FleetPlan m, int layers = 2) {
    EXPECT_THROW(fromMsg(m, kGrid, layers), BadMessage);
  };
  refused(good, 1);  // a step on layer 1 of a one-layer map
  msg::FleetPlan m = good;
  m.step_x()[1] = 4;  // off the grid's 4 columns
  refused(m);
  m = good;
  m.step_time_s()[2] = 13.0;  // back in time
  refused(m);
  m = good;
  m.first_step()[1] = 5;  // beyond route 2's first step
  refused(m);
  m = good;
  m.first_step().pop_back();
  refused(m);
  m = good;
  m.departure_s()[0] = std::numeric_limits<double>::quiet_NaN();
  refused(m);
  m = good;
  m.sample_s(0.0);
  refused(m);
  m = good;
  m.uav_id().clear();
  m.departure_s().clear();
  m.arrived().clear();
  m.first_step() = {0};
  m.step_x().clear();
  m.step_y().clear();
  m.step_z().clear();
  m.step_time_s().clear();
  refused(m);  // no UAV
}

TEST(FleetMessages, StatesLinksAndSitesAreChecked) {
  const FleetUavState s = fromMsg(toMsg("r", FleetUavState{1, 7, 23}), 2, 24);
  EXPECT_EQ(s.uav, 1);
  EXPECT_EQ(s.tick, 7u);
  EXPECT_EQ(s.state, 23);
  EXPECT_EQ(fromMsg(toMsg("r", FleetUavState{0, 0, -1}), 2, 24).state, -1);
  EXPECT_THROW(fromMsg(toMsg("r", FleetUavState{2, 0, 0}), 2, 24), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetUavState{0, 0, 24}), 2, 24), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetUavState{0, 0, -2}), 2, 24), BadMessage);

  const FleetUavLink link{1, 3, 4, 7.25, 0.125, 1500.0, true, 3.5};
  const FleetUavLink back = fromMsg(toMsg("r", link), 2, 5);
  EXPECT_EQ(back.uav, 1);
  EXPECT_EQ(back.serving_site, 4);
  EXPECT_EQ(back.sinr_db, 7.25);
  EXPECT_EQ(back.share, 0.125);
  EXPECT_EQ(back.rate_kbps, 1500.0);
  EXPECT_TRUE(back.outage);
  EXPECT_EQ(back.rb_power_dbm, 3.5);
  EXPECT_THROW(fromMsg(toMsg("r", link), 2, 4), BadMessage);  // site 4 of 4
  msg::FleetLink m = toMsg("r", link);
  m.share(1.5);
  EXPECT_THROW(fromMsg(m, 2, 5), BadMessage);
  m = toMsg("r", link);
  m.sinr_db(std::numeric_limits<double>::infinity());
  EXPECT_THROW(fromMsg(m, 2, 5), BadMessage);
  m = toMsg("r", link);
  m.outage(2);
  EXPECT_THROW(fromMsg(m, 2, 5), BadMessage);

  const FleetSiteSample sites{9, {0.5, 0.75}, {0.0, 1.25}};
  EXPECT_EQ(fromMsg(toMsg("r", sites), 2).rise_db, sites.rise_db);
  EXPECT_THROW(fromMsg(toMsg("r", sites), 3), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetSiteSample{9, {0.5, 1.5}, {0.0, 0.0}}), 2), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetSiteSample{9, {0.5, 0.5}, {-1.0, 0.0}}), 2), BadMessage);
}

// A world's count of the states it sent: its index among the worlds, and at most as many
// as it flies (UAV u in world u mod K: 5 UAVs over 2 worlds are 3 and 2).
TEST(FleetMessages, AWorldsCountOfStatesIsChecked) {
  EXPECT_EQ(uavsOfWorld(0, 2, 5), 3u);
  EXPECT_EQ(uavsOfWorld(1, 2, 5), 2u);
  EXPECT_EQ(uavsOfWorld(3, 4, 3), 0u);
  const FleetStatesSent s = fromMsg(toMsg("r", FleetStatesSent{1, 7, 2}), 2, 5);
  EXPECT_EQ(s.world, 1);
  EXPECT_EQ(s.tick, 7u);
  EXPECT_EQ(s.changed, 2u);
  EXPECT_EQ(fromMsg(toMsg("r", FleetStatesSent{0, 7, 3}), 2, 5).changed, 3u);
  EXPECT_THROW(fromMsg(toMsg("r", FleetStatesSent{1, 7, 3}), 2, 5), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetStatesSent{2, 7, 0}), 2, 5), BadMessage);
  EXPECT_THROW(fromMsg(toMsg("r", FleetStatesSent{-1, 7, 0}), 2, 5), BadMessage);
}

// Each UAV is a DDS instance of its own: the state and link types are keyed by the UAV.
TEST(FleetMessages, EachUavIsAnInstanceOfItsOwn) {
  msg::FleetStatePubSubType states;
  msg::FleetLinkPubSubType links;
  msg::FleetPlanPubSubType plans;
  EXPECT_TRUE(states.m_isGetKeyDefined);
  EXPECT_TRUE(links.m_isGetKeyDefined);
  EXPECT_FALSE(plans.m_isGetKeyDefined);
  EXPECT_TRUE(msg::FleetStatesSentPubSubType().m_isGetKeyDefined);  // one instance per world
  msg::FleetState a = toMsg("r", FleetUavState{0, 5, 1});
  msg::FleetState b = toMsg("r", FleetUavState{0, 6, 2});
  msg::FleetState c = toMsg("r", FleetUavState{1, 5, 1});
  eprosima::fastrtps::rtps::InstanceHandle_t ha, hb, hc;
  ASSERT_TRUE(states.getKey(&a, &ha));
  ASSERT_TRUE(states.getKey(&b, &hb));
  ASSERT_TRUE(states.getKey(&c, &hc));
  EXPECT_EQ(ha, hb);
  EXPECT_NE(ha, hc);
}

}  // namespace
}  // namespace skyroute
