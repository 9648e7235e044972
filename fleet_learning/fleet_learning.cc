#include "fleet_learning/fleet_learning.h"

#include <memory>

#include "common/algorithm_table.h"
#include "common/error.h"
#include "common/seeds.h"
#include "fleet_learning/shared_sky.h"
#include "fleet_learning/uav_learner.h"
#include "learner/algorithms.h"
#include "learner/learner.h"
#include "planner/fleet_interference.h"

namespace skyroute {
namespace {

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

std::size_t landed(const std::vector<TimedRoute>& routes) {
  std::size_t count = 0;
  for (const TimedRoute& route : routes) count += route.arrived ? 1 : 0;
  return count;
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

std::vector<UavLearner> makeUavLearners(const Scenario& scenario, const RadioMap& radio,
                                        const FleetLearningSpec& spec) {
  const AlgorithmRow* row = findAlgorithm(spec.algorithm);
  if (!row || row->kind != AlgorithmKind::kTabular)
    throw UsageError("--learner '" + spec.algorithm + "': a fleet learns with a tabular learner");
  const std::vector<Mission>& missions = scenario.fleet.missions;
  std::vector<UavLearner> uavs;
  if (missions.empty()) return uavs;
  const GridWorld base(missionScenario(scenario, missions.front()), radio);
  uavs.reserve(missions.size());  // each learner holds its UAV's scenario and world
  for (std::size_t u = 0; u < missions.size(); ++u) {
    const std::uint64_t seed = fleetLearnerSeed(spec.seed, static_cast<int>(u));
    uavs.push_back(
        {missionScenario(scenario, missions[u]), missionWorld(base, missions[u]), seed, nullptr});
    uavs.back().learner =
        makeLearner(spec.algorithm, uavs.back().scenario, uavs.back().world, seed);
  }
  return uavs;
}

FleetPlan learnFleet(const Scenario& scenario, const RadioMap& radio, const NetworkMap& network,
                     const FleetLearningSpec& spec) {
  std::vector<UavLearner> uavs = makeUavLearners(scenario, radio, spec);
  FleetPlan plan;
  plan.algorithm = kFleetLearnedName;
  const std::vector<Mission>& missions = scenario.fleet.missions;
  if (missions.empty()) return plan;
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
    if (r.changed == 0 && landed(plan.routes) == missions.size()) break;
  }
  const std::size_t count = landed(plan.routes);
  plan.note = "learned by " + spec.algorithm + " in turns: " +
              (plan.rounds.back().changed == 0 && count == missions.size()
                   ? "no route changed in round " + std::to_string(plan.rounds.size())
                   : "routes still changing or missing at fleet.interference.max_rounds") +
              "; " + std::to_string(count) + " of " + std::to_string(missions.size()) +
              " UAVs landed";
  for (std::size_t u = 0; u < missions.size(); ++u) {
    if (!plan.routes[u].arrived) {
      throw InputError(std::string(kFleetLearnedName) + ": mission " + missions[u].id +
                       " found no route that lands clear of the others in " +
                       std::to_string(plan.rounds.size()) + " rounds of " +
                       std::to_string(episodes) + " episodes (" + plan.note + ")");
    }
  }
  return plan;
}

}  // namespace skyroute
