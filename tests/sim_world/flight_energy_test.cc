// A path's propulsion energy and a move's energy reward, by hand on the 3 x 3 hand grid
// (100 m cells, 15 m/s) with Zeng, Xu & Zhang (2019)'s airframe: P(15) = 138.534802 W,
// so 9.2356535 J/m level; P(0) = 168.48422 W; the 20 N UAV's kinetic energy at 15 m/s is
// 1/2 x (20 / 9.80665) x 15^2 = 229.436148 J.
#include "sim_world/flight_energy.h"

#include <gtest/gtest.h>

#include "sim_world/grid_world.h"
#include "tests/test_scenarios.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

constexpr double kLevelJPerM = 138.534802 / 15.0, kHoverW = 168.48422, kKineticJ = 229.436148;

TEST(FlightEnergy, ALevelPathWithOneTurnByHand) {
  Scenario s = test::handScenario("vehicle: {turn_hover_s: 2}\n");
  const FlightEnergy energy(s);
  EXPECT_NEAR(energy.levelJoules(100.0), 100.0 * kLevelJPerM, 1e-4);
  EXPECT_NEAR(energy.accelerationJoules(), kKineticJ, 1e-5);
  EXPECT_NEAR(energy.stopJoules(), 2.0 * kHoverW, 1e-4);
  // E, a refused move (it stays), E, N, N: two legs, one stop between them.
  const PathEnergy e = energy.ofPath({{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}});
  EXPECT_EQ(e.stops, 1);
  EXPECT_EQ(e.accelerations, 2);
  EXPECT_DOUBLE_EQ(e.length_m, 400.0);
  const double joules = 400.0 * kLevelJPerM + 2.0 * kKineticJ + 2.0 * kHoverW;  // 4490.10 J
  EXPECT_NEAR(e.joules, joules, 1e-3);
  EXPECT_NEAR(e.wattHours(), joules / 3600.0, 1e-6);
  EXPECT_NEAR(e.joulesPerKm(), joules / 0.4, 1e-2);
  // A diagonal is sqrt(2) cells; a straight diagonal run is one leg.
  const PathEnergy diagonal = energy.ofPath({{0, 0}, {1, 1}, {2, 2}});
  EXPECT_EQ(diagonal.stops, 0);
  EXPECT_NEAR(diagonal.joules, 200.0 * kSqrt2 * kLevelJPerM + kKineticJ, 1e-3);
}

// A mission's waypoints: the same path as straight legs (a waypoint in the middle of a
// straight run, one of no length, a turn), and a reversal, which is a turn too.
TEST(FlightEnergy, APolylineIsFlownAsItsGridPath) {
  Scenario s = test::handScenario("vehicle: {turn_hover_s: 2}\n");
  const FlightEnergy energy(s);
  const PathEnergy e = energy.ofPolyline({{50, 50}, {150, 50}, {150, 50}, {250, 50}, {250, 250}});
  const PathEnergy grid = energy.ofPath({{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}});
  EXPECT_EQ(e.stops, 1);
  EXPECT_EQ(e.accelerations, 2);
  EXPECT_DOUBLE_EQ(e.length_m, 400.0);
  EXPECT_NEAR(e.joules, 400.0 * kLevelJPerM + 2.0 * kKineticJ + 2.0 * kHoverW, 1e-3);
  EXPECT_NEAR(e.joules, grid.joules, 1e-9);
  const PathEnergy back = energy.ofPolyline({{50, 50}, {250, 50}, {150, 50}});
  EXPECT_EQ(back.stops, 1);
  EXPECT_EQ(back.accelerations, 2);
  EXPECT_NEAR(back.joules, 300.0 * kLevelJPerM + 2.0 * kKineticJ + 2.0 * kHoverW, 1e-3);
  EXPECT_EQ(energy.ofPolyline({{50, 50}}).joules, 0.0);
}

TEST(FlightEnergy, AClimbAndADescentByHand) {
  const Scenario s = test::handScenario("flight: {altitudes_m: [80, 100]}\nactions: standard_3d\n");
  const FlightEnergy energy(s);
  // Up 20 m at 3 m/s: (P(0) + 20 N x 3 m/s) x 20 / 3; down at 1.5 m/s: P(0) x 20 / 1.5.
  const double climb_j = (kHoverW + 60.0) * 20.0 / 3.0, descent_j = kHoverW * 20.0 / 1.5;
  EXPECT_NEAR(energy.climbJoules(20.0), climb_j, 1e-4);  // 1523.228 J
  const PathEnergy e = energy.ofPath({{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}});
  EXPECT_EQ(e.stops, 2);  // the climb meets the level leg, the level leg the descent
  EXPECT_EQ(e.accelerations, 1);
  EXPECT_DOUBLE_EQ(e.length_m, 140.0);
  EXPECT_NEAR(e.joules, climb_j + 100.0 * kLevelJPerM + kKineticJ + descent_j, 1e-3);
}

TEST(FlightEnergy, TheBatteryLeavesItsReserve) {
  const FlightEnergy none(test::handScenario());
  EXPECT_FALSE(none.usableJoules());
  EXPECT_FALSE(none.overBattery(PathEnergy{1e12}));
  // 1 Wh with a 20 % reserve: 2880 J usable.
  const FlightEnergy small(test::handScenario("vehicle: {battery_wh: 1}\n"));
  ASSERT_TRUE(small.usableJoules());
  EXPECT_DOUBLE_EQ(*small.usableJoules(), 2880.0);
  EXPECT_FALSE(small.overBattery(PathEnergy{2880.0}));
  EXPECT_TRUE(small.overBattery(PathEnergy{2880.5}));
}

// rewards.energy_per_kj adds the move's own energy to its reward, the goal move's too;
// a refused move flies nothing and pays `invalid` alone.
TEST(FlightEnergy, TheEnergyRewardOfAMove) {
  test::TestWorld h(std::string(test::kHandYaml) + "rewards: {energy_per_kj: -0.5}\n");
  const int kE = 0, kW = 2;
  h.world.reset(1);
  EXPECT_EQ(h.world.step(kW).reward, -10.0);
  // To (1, 0), reliable: -0.3 - 0.5 x 0.9235653 kJ.
  EXPECT_NEAR(h.world.step(kE).reward, -0.3 - 0.5 * 0.1 * kLevelJPerM, 1e-6);
  const Transition& goal = h.world.transition(h.scenario.grid.index({2, 1}), 1);
  ASSERT_TRUE(goal.reaches_goal);
  EXPECT_NEAR(goal.reward, 10.0 - 0.5 * 0.1 * kLevelJPerM, 1e-6);
  // Without the key the energy is known but the paper's reward is untouched.
  test::TestWorld paper(test::kHandYaml);
  const Transition& east = paper.world.transition(0, kE);
  EXPECT_NEAR(east.energy_j, 100.0 * kLevelJPerM, 1e-3);
  EXPECT_EQ(east.reward, -0.3);
}

}  // namespace
}  // namespace skyroute
