#include "planner/fleet_planner.h"

#include <limits>

#include "common/parallel.h"
#include "common/state_moves.h"
#include "planner/exact_optimum.h"
#include "planner/resumable_values.h"
#include "planner/shortest_path.h"
#include "planner/space_time_search.h"
#include "sim_world/grid_world.h"

namespace skyroute {
namespace {

// Each UAV's search exact for its first 100,000 expansions (about 0.4 s here), then
// weighted 1.5: on a crowded sky a few UAVs meet plateaus of equal routes an exact search
// must exhaust (docs/fleet.md); their routes cost at most 1.5 times their cheapest clear
// one and say so (TimedRoute::search_weight).
constexpr SpaceTimeBudget kPrioritisedBudget{100'000, 1.5};

// A path flown from `departure_s`, each move taking the world's flight time.
TimedRoute timedPath(const Scenario& s, const GridWorld& world, const Mission& m,
                     const Rollout& rollout) {
  TimedRoute r;
  r.id = m.id;
  r.arrived = rollout.stats.reached_goal;
  r.cost = -rollout.stats.episode_return;
  r.departure_s = m.departure_s;
  double t = rollout.path.empty() ? m.departure_s
                                  : takeOffMotion(s, rollout.path.front(), m.departure_s).t1;
  for (std::size_t i = 0; i < rollout.path.size(); ++i) {
    const int state = worldState(s.grid, rollout.path[i]);
    if (i > 0) {
      const int from = worldState(s.grid, rollout.path[i - 1]);
      for (int a = 0; a < world.actionCount(); ++a) {
        const Transition& tr = world.transition(from, a);
        if (!tr.invalid && tr.next == state) {
          t += world.flightSeconds(tr);
          break;
        }
      }
    }
    r.steps.push_back({rollout.path[i], t});
  }
  return r;
}

}  // namespace

Scenario missionScenario(const Scenario& scenario, const Mission& m) {
  Scenario s = scenario;
  s.start = m.start;
  s.goal = m.goal;
  s.start_layer = m.start.z;
  s.start.z = s.goal.z = 0;
  s.rewards.handover = s.rewards.rlf = 0.0;  // a fleet plans on cells
  return s;
}

void aimWorld(GridWorld& world, const Mission& m) {
  Cell start = m.start;
  start.z = 0;
  world.retarget(start, m.start.z, m.goal);
}

GridWorld missionWorld(const GridWorld& base, const Mission& m) {
  GridWorld world = base;
  aimWorld(world, m);
  return world;
}

std::vector<double> missionOptima(const Scenario& scenario, const GridWorld& base,
                                  const std::vector<Mission>& missions) {
  std::vector<double> optimum;
  GridWorld world = base;
  for (const Mission& m : missions) {
    aimWorld(world, m);
    optimum.push_back(
        planOptimal(missionScenario(scenario, m), world, 1).greedy.stats.episode_return);
  }
  return optimum;
}

FleetPlan planFleetIndependent(const Scenario& scenario, const RadioMap& radio) {
  FleetPlan plan;
  plan.algorithm = kFleetIndependentName;
  const std::vector<Mission>& missions = scenario.fleet.missions;
  if (missions.empty()) return plan;
  const GridWorld base(missionScenario(scenario, missions.front()), radio);
  plan.routes.resize(missions.size());
  // Each UAV's optimum on its own, so on every core (a world turned from mission to
  // mission each): the same routes on any number of threads.
  parallelBlocks(
      static_cast<int>(missions.size()),
      [&](int begin, int end) {
        GridWorld world = base;
        for (int i = begin; i < end; ++i) {
          const Mission& m = missions[static_cast<std::size_t>(i)];
          const Scenario s = missionScenario(scenario, m);
          aimWorld(world, m);
          plan.routes[static_cast<std::size_t>(i)] =
              timedPath(s, world, m, planOptimal(s, world, 1).greedy);
        }
      },
      16);
  return plan;
}

FleetPlan planFleetPrioritised(const Scenario& scenario, const RadioMap& radio) {
  FleetPlan plan;
  plan.algorithm = kFleetPrioritisedName;
  Reservations reserved(scenario, scenario.grid.cellSize() / scenario.speed_mps);
  if (scenario.fleet.missions.empty()) return plan;
  GridWorld world(missionScenario(scenario, scenario.fleet.missions.front()), radio);
  ResumableValues values(world);
  for (const Mission& m : scenario.fleet.missions) {
    const Scenario s = missionScenario(scenario, m);
    aimWorld(world, m);
    // The heuristic's values as far as the search asks (a fraction of a big map).
    TimedRoute route = values.aim()
                           ? planInSpaceTime(s, world, radio, values, m, reserved, plan.expansions,
                                             kPrioritisedBudget)
                           : planInSpaceTime(s, world, radio, solveExactOptimum(world, 1.0).values,
                                             m, reserved, plan.expansions);
    if (!route.arrived) {
      throw InputError("fleet_prioritised: mission " + m.id +
                       " finds no route clear of the UAVs planned before it within its step "
                       "limit and 2,000,000 expansions (exact for the first 100,000, then "
                       "weighted)");
    }
    reserved.add(route);
    plan.routes.push_back(std::move(route));
  }
  return plan;
}

}  // namespace skyroute
