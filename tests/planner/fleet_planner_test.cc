// The fleet's separation in continuous time, worked by hand, and the planners on a
// crossing: the independent optima meet over the middle cell, the prioritised plan
// keeps the separation at every instant and costs no UAV less than its own optimum.
#include "planner/fleet_planner.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "tests/test_fleet.h"

namespace skyroute {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

TEST(FleetSeparation, TheClosestApproachOfTwoStraightMotionsIsWhereTheAlgebraSays) {
  // Head-on along a row: they meet at the middle at t = 50 s.
  double when = 0.0;
  EXPECT_EQ(closestDistance({{0, 0}, {1000, 0}, 0, 100, 80, 80},
                            {{1000, 0}, {0, 0}, 0, 100, 80, 80}, 30.0, &when),
            0.0);
  EXPECT_EQ(when, 50.0);
  // Crossing at right angles, the second 40 m behind: d(t) = (10t - 50, 10 - 10t)...
  // A(t) = (10t, 0), B(t) = (50, -90 + 10t): d = (10t - 50, 90 - 10t), smallest at
  // t = 7 s: (20, 20), 28.28 m.
  EXPECT_NEAR(closestDistance({{0, 0}, {100, 0}, 0, 10, 80, 80},
                              {{50, -90}, {50, 10}, 0, 10, 80, 80}, 30.0, &when),
              std::sqrt(800.0), 1e-12);
  EXPECT_NEAR(when, 7.0, 1e-12);
  // The same motions 40 m apart in height, or never airborne together: separated.
  EXPECT_EQ(closestDistance({{0, 0}, {100, 0}, 0, 10, 80, 80},
                            {{50, -90}, {50, 10}, 0, 10, 120, 120}, 30.0),
            kNone);
  EXPECT_EQ(closestDistance({{0, 0}, {100, 0}, 0, 10, 80, 80},
                            {{50, -90}, {50, 10}, 11, 21, 80, 80}, 30.0),
            kNone);
}

// A plus sign of 5 x 5 cells of 100 m, the site in the middle: U1 flies west to east
// along row 2, U2 south to north along column 2, both departing at once at 15 m/s, so
// both are over the middle cell 13.33 s after reaching 80 m (a climb of 80 / 3 s).
const char* const kCrossing = R"(name: crossing
area: {width_m: 500, height_m: 500, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 250}]
channel: {reliable_zone: {max_distance_m: 150}}
fleet:
  separation_m: 50
  missions:
    - {id: U1, start: [0, 2], goal: [4, 2]}
    - {id: U2, start: [2, 0], goal: [2, 4]}
)";

// A route's waits: the ground holds before its take-off, and the hovers (a step that
// stays in its cell) after.
int waitsOf(const TimedRoute& r, double mission_departure_s = 0.0) {
  int waits = static_cast<int>(std::lround((r.departure_s - mission_departure_s) / (100.0 / 15.0)));
  for (std::size_t i = 1; i < r.steps.size(); ++i) waits += r.steps[i].cell == r.steps[i - 1].cell;
  return waits;
}

struct Crossing {
  Crossing()
      : scenario(parseScenario(kCrossing, "crossing.yaml")),
        radio(buildRadioMap(scenario, *makeChannelModel(scenario))) {}
  Scenario scenario;
  RadioMap radio;
};

TEST(FleetPlanner, IndependentOptimaMeetOverTheMiddle) {
  const Crossing c;
  const FleetPlan plan = planFleetIndependent(c.scenario, c.radio);
  ASSERT_EQ(plan.routes.size(), 2u);
  EXPECT_EQ(plan.routes[0].steps.size(), 5u);
  EXPECT_EQ(plan.routes[0].steps[2].cell, (Cell{2, 2}));
  EXPECT_EQ(plan.routes[0].departure_s, 0.0);
  EXPECT_NEAR(plan.routes[0].steps[0].time_s, 80.0 / 3.0, 1e-12);
  EXPECT_NEAR(plan.routes[0].steps[2].time_s, 80.0 / 3.0 + 200.0 / 15.0, 1e-9);
  const ClosestApproach closest = closestApproach(plan.routes, c.scenario);
  EXPECT_EQ(closest.distance_m, 0.0);
  EXPECT_NEAR(closest.time_s, 80.0 / 3.0 + 200.0 / 15.0, 1e-9);
}

// The independent plan solves its UAVs on every core, each on a world of its thread:
// every route is the one its mission planned alone gives, on a fleet big enough for two
// threads (40 missions: the Challita fleet's 5, eight times, 10 s apart).
TEST(FleetPlanner, IndependentRoutesAreEachMissionsAloneOnAnyNumberOfThreads) {
  const test::FleetScenario c("challita_fleet");
  Scenario fleet = c.scenario;
  fleet.fleet.missions.clear();
  for (int copy = 0; copy < 8; ++copy) {
    for (Mission m : c.scenario.fleet.missions) {
      m.id += "-" + std::to_string(copy);
      m.departure_s += 10.0 * copy;
      fleet.fleet.missions.push_back(m);
    }
  }
  const FleetPlan plan = planFleetIndependent(fleet, c.radio);
  ASSERT_EQ(plan.routes.size(), 40u);
  for (std::size_t i = 0; i < plan.routes.size(); ++i) {
    Scenario alone = fleet;
    alone.fleet.missions = {fleet.fleet.missions[i]};
    const TimedRoute expected = planFleetIndependent(alone, c.radio).routes.front();
    const TimedRoute& route = plan.routes[i];
    EXPECT_EQ(route.cost, expected.cost) << i;
    EXPECT_EQ(route.departure_s, expected.departure_s) << i;
    ASSERT_EQ(route.steps.size(), expected.steps.size()) << i;
    for (std::size_t k = 0; k < route.steps.size(); ++k) {
      EXPECT_EQ(route.steps[k].cell, expected.steps[k].cell) << i << ", step " << k;
      EXPECT_EQ(route.steps[k].time_s, expected.steps[k].time_s) << i << ", step " << k;
    }
  }
}

// The closest approach at an instant, by hand: two UAVs head-on along a row meet at
// 50 s; a third 40 m above does not count; before and after the flights nothing does.
TEST(FleetSeparation, TheClosestApproachAtAnInstantCountsOnlyUavsInTheAirAndNotSeparated) {
  const std::vector<std::vector<Motion>> flights = {{{{0, 0}, {1000, 0}, 0, 100, 80, 80}},
                                                    {{{1000, 0}, {0, 0}, 0, 100, 80, 80}},
                                                    {{{500, 0}, {500, 0}, 0, 200, 120, 120}}};
  EXPECT_EQ(closestAt(flights, 50.0, 30.0), 0.0);
  EXPECT_EQ(closestAt(flights, 25.0, 30.0), 500.0);   // at 250 m and 750 m
  EXPECT_EQ(closestAt(flights, 150.0, 30.0), kNone);  // only the one above is in the air
  EXPECT_EQ(closestAt(flights, 50.0, 50.0), 0.0);
  EXPECT_EQ(closestAt(flights, 25.0, 50.0), 250.0);  // 40 m apart in height: now too close
  EXPECT_EQ(motionAt(flights[0], 100.5), nullptr);
}

// A route's motions: the climb from the ground over the take-off (80 m at 3 m/s), the
// moves, and the descent over the destination (80 m at 1.5 m/s), each by hand.
TEST(FleetSeparation, ARouteClimbsFromTheGroundAndLandsAtItsEnd) {
  const Crossing c;
  TimedRoute r;
  r.departure_s = 10.0;
  r.arrived = true;
  r.steps = {{{0, 2}, 10.0 + 80.0 / 3.0}, {{1, 2}, 10.0 + 80.0 / 3.0 + 100.0 / 15.0}};
  const std::vector<Motion> m = motionsOf(r, c.scenario);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].from.x, 50.0);
  EXPECT_EQ(m[0].from.y, 250.0);
  EXPECT_EQ(m[0].to.x, 50.0);
  EXPECT_EQ(m[0].t0, 10.0);
  EXPECT_EQ(m[0].t1, 10.0 + 80.0 / 3.0);
  EXPECT_EQ(m[0].z_low, 0.0);
  EXPECT_EQ(m[0].z_high, 80.0);
  EXPECT_EQ(m[1].z_low, 80.0);
  EXPECT_EQ(m[2].from.x, 150.0);
  EXPECT_EQ(m[2].t1 - m[2].t0, 80.0 / 1.5);
  EXPECT_EQ(m[2].z_low, 0.0);
  // Not arrived: no landing.
  r.arrived = false;
  EXPECT_EQ(motionsOf(r, c.scenario).size(), 2u);
}

TEST(FleetPlanner, ThePrioritisedPlanKeepsTheSeparationAndNoUavBeatsItsOwnOptimum) {
  const Crossing c;
  const FleetPlan independent = planFleetIndependent(c.scenario, c.radio);
  const FleetPlan prioritised = planFleetPrioritised(c.scenario, c.radio);
  ASSERT_EQ(prioritised.routes.size(), 2u);
  for (const TimedRoute& r : prioritised.routes) EXPECT_TRUE(r.arrived) << r.id;
  EXPECT_GE(closestApproach(prioritised.routes, c.scenario).distance_m, 50.0);
  // U1 goes first: its own optimum, unchanged. U2 waits once for one move's time (100 /
  // 15 s), on the ground (fleet.ground_hold_cost's default 0.3) or hovering in coverage
  // (rewards.reliable_move, 0.3), cheaper than any detour, and flies its own optimum
  // 100 m behind U1.
  EXPECT_EQ(prioritised.routes[0].cost, independent.routes[0].cost);
  EXPECT_NEAR(prioritised.routes[1].cost, independent.routes[1].cost + 0.3, 1e-12);
  EXPECT_EQ(waitsOf(prioritised.routes[1]), 1);
  // Departing a minute apart they never meet: the prioritised plan is the independent one.
  Scenario apart = c.scenario;
  apart.fleet.missions[1].departure_s = 60.0;
  const FleetPlan later = planFleetPrioritised(apart, c.radio);
  EXPECT_EQ(later.routes[1].cost, independent.routes[1].cost);
  EXPECT_EQ(later.routes[1].steps.size(), independent.routes[1].steps.size());
}

// With fleet.ground_hold_cost 0 a hold on the ground is free: U2 holds there and flies
// its own optimum at its own optimum's cost, later.
TEST(FleetPlanner, FreeGroundHoldsCostNothing) {
  Crossing c;
  c.scenario.fleet.ground_hold_cost = 0.0;
  const FleetPlan independent = planFleetIndependent(c.scenario, c.radio);
  const FleetPlan prioritised = planFleetPrioritised(c.scenario, c.radio);
  EXPECT_EQ(prioritised.routes[1].cost, independent.routes[1].cost);
  EXPECT_NEAR(prioritised.routes[1].departure_s, 100.0 / 15.0, 1e-12);
  EXPECT_GE(closestApproach(prioritised.routes, c.scenario).distance_m, 50.0);
}

// Two UAVs from one take-off to one destination a second apart: the second holds on the
// ground until it can fly the first's route and land after the first has landed (a
// descent of 80 / 1.5 s), paying 0.3 a hold and nothing else.
TEST(FleetPlanner, AUavWaitsOnTheGroundWhileItsTakeOffClimbIsNotClear) {
  Crossing c;
  c.scenario.fleet.missions[1].start = c.scenario.fleet.missions[0].start;
  c.scenario.fleet.missions[1].goal = c.scenario.fleet.missions[0].goal;
  c.scenario.fleet.missions[1].departure_s = 1.0;  // apart in time, so the block accepts it
  const FleetPlan independent = planFleetIndependent(c.scenario, c.radio);
  const FleetPlan prioritised = planFleetPrioritised(c.scenario, c.radio);
  const TimedRoute& second = prioritised.routes[1];
  EXPECT_GT(second.departure_s, 1.0);
  // Whole waits of one move's time (100 / 15 s) on the ground, 0.3 each as the hovers in
  // coverage are.
  const double held = (second.departure_s - 1.0) / (100.0 / 15.0);
  EXPECT_NEAR(held, std::round(held), 1e-9);
  EXPECT_GT(held, 0.0);
  EXPECT_NEAR(second.cost, independent.routes[1].cost + 0.3 * waitsOf(second, 1.0), 1e-9);
  EXPECT_GE(closestApproach(prioritised.routes, c.scenario).distance_m, 50.0);
}

// A single row, two UAVs head-on: the second must stay on the ground until the first
// has landed over its take-off (about 107 s), longer than its step limit of 8 moves
// (8 x 1.41 x 6.67 s) allows, and says so by name.
TEST(FleetPlanner, AUavWithNoClearRouteIsNamed) {
  const Scenario s = parseScenario(R"(name: row
episode: {max_steps: 8}
area: {width_m: 500, height_m: 100, cell_size_m: 100}
sites: [{name: A, x_m: 250, y_m: 50}]
fleet:
  separation_m: 50
  missions:
    - {id: East, start: [0, 0], goal: [4, 0]}
    - {id: West, start: [4, 0], goal: [0, 0]}
)",
                                   "row.yaml");
  const RadioMap radio = buildRadioMap(s, *makeChannelModel(s));
  EXPECT_EQ(closestApproach(planFleetIndependent(s, radio).routes, s).distance_m, 0.0);
  try {
    planFleetPrioritised(s, radio);
    ADD_FAILURE() << "a route through the other UAV was planned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mission West finds no route clear"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace skyroute
