#include "fleet_learning/fleet_learning.h"

#include <memory>

#include "common/algorithm_table.h"
#include "common/error.h"
#include "common/seeds.h"
#include "fleet_learning/shared_sky.h"
#include "learner/algorithms.h"
#include "learner/learner.h"
#include "planner/fleet_interference.h"

namespace skyroute {
namespace {

// One UAV: its mission's scenario and world, and its learner, kept from turn to turn.
struct UavLearner {
  Scenario scenario;
  GridWorld world;
  std::uint64_t seed;
  std::unique_ptr<Learner> learner;
  int episodes = 0;  // flown so far, over all its turns
};

// The airspace the others' current routes hold.
Reservations othersOf(const Scenario& scenario, const std::vector<TimedRoute>& routes,
                      std::size_t u) {
  Reservations others(scenario, scenario.grid.cellSize() / scenario.speed_mps);
  for (std::size_t v = 0; v < routes.size(); ++v)
    if (v != u && !routes[v].steps.empty()) others.add(routes[v]);
  return others;
}

// Flies `count` episodes of `uav`'s learner in `sky`.
void train(UavLearner& uav, SharedSky& sky, int count) {
  for (int e = 0; e < count; ++e, ++uav.episodes) {
    int action = uav.learner->beginEpisode(0, uav.episodes, sky.begin(uav.seed));
    while (action >= 0) {
      const StepResult r = sky.step(action);
      action = uav.learner->observe(0, r.reward, r.observation, r.terminated, r.truncated);
    }
  }
}

// Its greedy route in `sky`: empty unless it landed with no hover the others flew into.
TimedRoute greedyRoute(const UavLearner& uav, SharedSky& sky) {
  Observation o = sky.begin(uav.seed);
  for (bool done = false; !done;) {
    const StepResult r = sky.step(uav.learner->greedyAction(o));
    o = r.observation;
    done = r.terminated || r.truncated;
  }
  return sky.route().arrived && !sky.conflicted() ? sky.route() : TimedRoute{};
}

// UAV u's turn; true when its route changed.
bool turn(const Scenario& scenario, const NetworkMap& network, std::vector<UavLearner>& uavs,
          std::size_t u, int episodes, std::vector<TimedRoute>& routes) {
  UavLearner& uav = uavs[u];
  const Mission& m = scenario.fleet.missions[u];
  const Reservations others = othersOf(scenario, routes, u);
  const std::vector<double> rates =
      networkPriceRates(scenario, network, routes, static_cast<int>(u));
  SharedSky sky(uav.scenario, uav.world, m, others, rates);
  train(uav, sky, episodes);
  TimedRoute candidate = greedyRoute(uav, sky);
  if (!candidate.arrived) return false;
  std::vector<TimedRoute> with = routes;
  with[u] = candidate;
  const double price =
      candidate.cost + networkPriceOf(scenario, network, with, static_cast<int>(u));
  if (routes[u].arrived) {
    const double current =
        routes[u].cost + networkPriceOf(scenario, network, routes, static_cast<int>(u));
    if (!(price < current)) return false;
  }
  routes[u] = std::move(candidate);
  return true;
}

}  // namespace

FleetPlan learnFleet(const Scenario& scenario, const RadioMap& radio, const NetworkMap& network,
                     const FleetLearningSpec& spec) {
  const AlgorithmRow* row = findAlgorithm(spec.algorithm);
  if (!row || row->kind != AlgorithmKind::kTabular)
    throw UsageError("--learner '" + spec.algorithm + "': a fleet learns with a tabular learner");
  FleetPlan plan;
  plan.algorithm = kFleetLearnedName;
  const std::vector<Mission>& missions = scenario.fleet.missions;
  if (missions.empty()) return plan;
  const GridWorld base(missionScenario(scenario, missions.front()), radio);
  std::vector<UavLearner> uavs;
  uavs.reserve(missions.size());  // each learner holds its UAV's scenario and world
  for (std::size_t u = 0; u < missions.size(); ++u) {
    const std::uint64_t seed = fleetLearnerSeed(spec.seed, static_cast<int>(u));
    uavs.push_back(
        {missionScenario(scenario, missions[u]), missionWorld(base, missions[u]), seed, nullptr});
    uavs.back().learner =
        makeLearner(spec.algorithm, uavs.back().scenario, uavs.back().world, seed);
  }
  const int episodes =
      spec.episodes_per_turn > 0 ? spec.episodes_per_turn : scenario.learning.episodes;
  plan.routes.assign(missions.size(), TimedRoute{});
  for (std::size_t u = 0; u < missions.size(); ++u) plan.routes[u].id = missions[u].id;
  for (int round = 0; round < scenario.fleet.interference.max_rounds; ++round) {
    FleetPlan::Round r;
    for (std::size_t u = 0; u < missions.size(); ++u)
      if (turn(scenario, network, uavs, u, episodes, plan.routes)) ++r.changed;
    r.summed_price = priceFleet(scenario, network, plan.routes);
    plan.rounds.push_back(r);
    if (r.changed == 0) break;
  }
  int landed = 0;
  for (const TimedRoute& route : plan.routes) landed += route.arrived ? 1 : 0;
  plan.note = "learned by " + spec.algorithm + " in turns: " +
              (plan.rounds.back().changed == 0
                   ? "no route changed in round " + std::to_string(plan.rounds.size())
                   : "routes still changing at fleet.interference.max_rounds") +
              "; " + std::to_string(landed) + " of " + std::to_string(missions.size()) +
              " UAVs landed";
  return plan;
}

}  // namespace skyroute
