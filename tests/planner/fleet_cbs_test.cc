// Conflict-based search against an exhaustive joint search on tiny maps: every timed
// route of every UAV (ground holds, take-off, moves, hovers, landing: the low level's
// own model, enumerated depth first with no search of its own) up to the cost of the
// plan CBS returns, every combination of them checked for separation. No conflict-free
// combination is cheaper than CBS's plan, one is as cheap, and CBS's plan is clear.
#include "planner/fleet_cbs.h"

#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "common/state_moves.h"
#include "planner/shortest_path.h"

namespace skyroute {
namespace {

// Every route of mission `m` that lands at its destination for at most `bound`.
std::vector<TimedRoute> everyRoute(const Scenario& fleet, const RadioMap& radio, const Mission& m,
                                   double bound) {
  const Scenario s = missionScenario(fleet, m);
  const GridWorld world(s, radio);
  const std::vector<double> h = solveExactOptimum(world, 1.0).values;
  const double w = s.grid.cellSize() / s.speed_mps;
  const double hold = -s.rewards.reliable_move;
  std::vector<TimedRoute> routes;
  TimedRoute r;
  r.id = m.id;
  r.arrived = true;
  const auto cost_to_go = [&](int state) { return -h[static_cast<std::size_t>(state)]; };
  std::function<void(int, double, double)> air = [&](int state, double t, double g) {
    if (g + cost_to_go(state) > bound + 1e-9) return;
    r.steps.push_back({cellOfState(s.grid, state), t});
    if (world.isGoal(state)) {
      r.cost = g;
      routes.push_back(r);  // lands
    } else {
      for (int a = 0; a < world.actionCount(); ++a) {
        const Transition& tr = world.transition(state, a);
        if (!tr.invalid && std::isfinite(h[static_cast<std::size_t>(tr.next)]))
          air(tr.next, t + world.flightSeconds(tr), g - tr.reward);
      }
    }
    const bool reliable = radio.cellLink(state).reliable;
    air(state, t + w, g - (reliable ? s.rewards.reliable_move : s.rewards.move));  // a hover
    r.steps.pop_back();
  };
  std::function<void(double, double)> ground = [&](double t, double g) {
    if (g + cost_to_go(world.startCell()) > bound + 1e-9) return;
    r.departure_s = t;
    air(world.startCell(), takeOffMotion(s, cellOfState(s.grid, world.startCell()), t).t1, g);
    ground(t + w, g + hold);
  };
  ground(m.departure_s, 0.0);
  return routes;
}

struct Joint {
  double cheapest = std::numeric_limits<double>::infinity();  // conflict-free, <= bound
  long long combinations = 0;
};

// The cheapest conflict-free combination of the UAVs' routes costing at most `bound`.
Joint exhaustive(const Scenario& s, const RadioMap& radio, double bound) {
  std::vector<std::vector<TimedRoute>> options;
  std::vector<double> own;
  double owns = 0.0;
  for (const Mission& m : s.fleet.missions) {
    const Scenario ms = missionScenario(s, m);
    const GridWorld world(ms, radio);
    own.push_back(
        -solveExactOptimum(world, 1.0).values[static_cast<std::size_t>(world.startCell())]);
    owns += own.back();
  }
  for (std::size_t i = 0; i < s.fleet.missions.size(); ++i) {
    options.push_back(everyRoute(s, radio, s.fleet.missions[i], bound - (owns - own[i])));
  }
  // The own optima of the UAVs after i: what the rest must cost at least.
  std::vector<double> rest(own.size() + 1, 0.0);
  for (std::size_t i = own.size(); i-- > 0;) rest[i] = rest[i + 1] + own[i];
  Joint joint;
  std::vector<TimedRoute> chosen;
  std::function<void(std::size_t, double)> pick = [&](std::size_t i, double cost) {
    if (i == options.size()) {
      ++joint.combinations;
      if (conflicts(chosen, s).empty()) joint.cheapest = std::min(joint.cheapest, cost);
      return;
    }
    for (const TimedRoute& r : options[i]) {
      if (cost + r.cost + rest[i + 1] > bound + 1e-9) continue;
      chosen.push_back(r);
      pick(i + 1, cost + r.cost);
      chosen.pop_back();
    }
  };
  pick(0, 0.0);
  return joint;
}

double summed(const FleetPlan& p) {
  double c = 0.0;
  for (const TimedRoute& r : p.routes) c += r.cost;
  return c;
}

Scenario tinyFleet(int count, int seed) {
  return parseScenario(
      "name: tiny\narea: {width_m: 400, height_m: 400, cell_size_m: 100}\n"
      "sites: [{name: A, x_m: 150, y_m: 150}]\n"
      "channel: {reliable_zone: {max_distance_m: 120}}\n"
      "fleet:\n  separation_m: 60\n  generate: {count: " +
          std::to_string(count) + ", seed: " + std::to_string(seed) + ", min_trip_m: 200}\n",
      "tiny.yaml");
}

// Drawn fleets of 2 and 3 on 4 x 4 cells of 100 m whose optimum costs at most 0.6 over
// the UAVs' own optima (the enumeration grows fast with that slack), six of them where
// planning one UAV after the other costs more than the optimum.
TEST(FleetCbs, EqualsTheExhaustiveJointOptimumOnTinyMaps) {
  int better_than_prioritised = 0;
  const std::pair<int, int> fleets[] = {{2, 2}, {2, 3},  {2, 11}, {2, 21}, {3, 3},
                                        {3, 7}, {3, 11}, {3, 16}, {3, 18}, {3, 25}};
  for (const auto& [count, seed] : fleets) {
    const Scenario s = tinyFleet(count, seed);
    const RadioMap radio = buildRadioMap(s, *makeChannelModel(s));
    const FleetPlan cbs = planFleetCbs(s, radio);
    ASSERT_TRUE(cbs.proven_optimal) << "seed " << seed << ": " << cbs.note;
    EXPECT_TRUE(conflicts(cbs.routes, s).empty()) << "seed " << seed;
    const Joint joint = exhaustive(s, radio, summed(cbs));
    EXPECT_GT(joint.combinations, 0) << "seed " << seed;
    EXPECT_NEAR(joint.cheapest, summed(cbs), 1e-9) << "seed " << seed;
    EXPECT_NEAR(cbs.lower_bound, summed(cbs), 1e-9);
    const double prioritised = summed(planFleetPrioritised(s, radio));
    EXPECT_GE(prioritised, summed(cbs) - 1e-9) << "seed " << seed;
    better_than_prioritised += prioritised > summed(cbs) + 1e-9;
  }
  EXPECT_EQ(better_than_prioritised, 6);
}

TEST(FleetCbs, StoppedByItsNodeLimitItReturnsTheIncumbentWithAProvenLowerBound) {
  const Scenario s = loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper_fleet.yaml");
  const RadioMap radio = buildRadioMap(s, *makeChannelModel(s));
  const FleetPlan cbs = planFleetCbs(s, radio, {3, 60.0});
  const FleetPlan prioritised = planFleetPrioritised(s, radio);
  EXPECT_FALSE(cbs.proven_optimal);
  EXPECT_EQ(cbs.note.rfind("stopped at 3 nodes", 0), 0u) << cbs.note;
  EXPECT_EQ(summed(cbs), summed(prioritised));  // the incumbent: nothing better found yet
  EXPECT_TRUE(conflicts(cbs.routes, s).empty());
  // The bound lies between the independent optima's sum and the plan.
  EXPECT_GE(cbs.lower_bound, summed(planFleetIndependent(s, radio)) - 1e-9);
  EXPECT_LE(cbs.lower_bound, summed(cbs) + 1e-9);
}

}  // namespace
}  // namespace skyroute
