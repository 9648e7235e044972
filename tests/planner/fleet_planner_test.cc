// The fleet's separation in continuous time, worked by hand, and the planners on a
// crossing: the independent optima meet over the middle cell, the prioritised plan
// keeps the separation at every instant and costs no UAV less than its own optimum.
#include "planner/fleet_planner.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"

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
// both are over the middle cell at 13.33 s.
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
  EXPECT_NEAR(plan.routes[0].steps[2].time_s, 200.0 / 15.0, 1e-9);
  const ClosestApproach closest = closestApproach(plan.routes, c.scenario);
  EXPECT_EQ(closest.distance_m, 0.0);
  EXPECT_NEAR(closest.time_s, 200.0 / 15.0, 1e-9);
}

TEST(FleetPlanner, ThePrioritisedPlanKeepsTheSeparationAndNoUavBeatsItsOwnOptimum) {
  const Crossing c;
  const FleetPlan independent = planFleetIndependent(c.scenario, c.radio);
  const FleetPlan prioritised = planFleetPrioritised(c.scenario, c.radio);
  ASSERT_EQ(prioritised.routes.size(), 2u);
  for (const TimedRoute& r : prioritised.routes) EXPECT_TRUE(r.arrived) << r.id;
  EXPECT_GE(closestApproach(prioritised.routes, c.scenario).distance_m, 50.0);
  // U1 goes first: its own optimum, unchanged. U2 pays for the detour or the wait.
  EXPECT_EQ(prioritised.routes[0].cost, independent.routes[0].cost);
  EXPECT_GT(prioritised.routes[1].cost, independent.routes[1].cost);
  // Departing a minute apart they never meet: the prioritised plan is the independent one.
  Scenario apart = c.scenario;
  apart.fleet.missions[1].departure_s = 60.0;
  const FleetPlan later = planFleetPrioritised(apart, c.radio);
  EXPECT_EQ(later.routes[1].cost, independent.routes[1].cost);
  EXPECT_EQ(later.routes[1].steps.size(), independent.routes[1].steps.size());
}

// A single row, two UAVs head-on: the second cannot let the first pass (it hovers from
// its departure over the first one's destination), and says so by name.
TEST(FleetPlanner, AUavWithNoClearRouteIsNamed) {
  const Scenario s = parseScenario(R"(name: row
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
