#include <functional>
#include <limits>
#include <queue>

#include "common/error.h"
#include "fleet_learning/fleet_learning.h"
#include "fleet_learning/shared_sky.h"
#include "fleet_learning/uav_learner.h"
#include "planner/fleet_interference.h"

namespace skyroute {
namespace {

// Where a UAV in the air is now: it holds its cell until its next step says otherwise
// (the others cannot know it will leave).
struct Parked {
  bool in_air = false;
  Cell cell;
  double since_s = 0.0;
};

// UAV `self`'s view of the fleet: every motion flown but its own, and every other UAV in
// the air held where it is from the time it reached.
class OthersOf : public Airspace {
 public:
  OthersOf(const Scenario& scenario, const Reservations& all, const std::vector<Parked>& parked,
           int self)
      : scenario_(scenario), all_(all), parked_(parked), self_(self) {}
  bool blocked(const MotionStep&, const Motion& motion) const override {
    if (all_.blockedExcept(self_, motion)) return true;
    const FleetSpec& fleet = scenario_.fleet;
    for (std::size_t v = 0; v < parked_.size(); ++v) {
      const Parked& p = parked_[v];
      if (static_cast<int>(v) == self_ || !p.in_air) continue;
      const Motion held =
          cellMotion(scenario_, p.cell, p.cell, p.since_s, std::max(p.since_s, motion.t1));
      if (closestDistance(motion, held, fleet.vertical_separation_m) < fleet.separation_m)
        return true;
    }
    return false;
  }

 private:
  const Scenario& scenario_;
  const Reservations& all_;
  const std::vector<Parked>& parked_;
  int self_;
};

// One flight of the whole fleet at once: every UAV in the sky of the others' motions
// flown so far, the next step always the earliest UAV's (ties in mission order), each
// motion reserved for the others as it is flown (first come, first served).
class FleetFlight {
 public:
  FleetFlight(const Scenario& scenario, std::vector<UavLearner>& uavs,
              const std::vector<std::vector<double>>& rates)
      : uavs_(uavs),
        reserved_(scenario, scenario.grid.cellSize() / scenario.speed_mps),
        parked_(uavs.size()),
        shared_(uavs.size(), 0) {
    others_.reserve(uavs.size());
    skies_.reserve(uavs.size());
    for (std::size_t u = 0; u < uavs.size(); ++u) {
      others_.emplace_back(scenario, reserved_, parked_, static_cast<int>(u));
      skies_.emplace_back(uavs[u].scenario, uavs[u].world, scenario.fleet.missions[u], others_[u],
                          rates[u]);
    }
  }

  // Learning (each UAV's learner's next episode) or greedy; the routes flown.
  std::vector<TimedRoute> fly(bool learning) {
    using Next = std::pair<double, std::size_t>;
    std::priority_queue<Next, std::vector<Next>, std::greater<Next>> next;
    std::vector<int> action(uavs_.size(), -1);
    std::vector<bool> begun(uavs_.size(), false);
    for (std::size_t u = 0; u < uavs_.size(); ++u)
      next.push({uavs_[u].scenario.fleet.missions[u].departure_s, u});
    while (!next.empty()) {
      const std::size_t u = next.top().second;
      next.pop();
      UavLearner& uav = uavs_[u];
      SharedSky& sky = skies_[u];
      if (!begun[u]) {
        begun[u] = true;
        const Observation first = sky.begin(uav.seed);
        action[u] = learning ? uav.learner->beginEpisode(0, uav.episodes, first)
                             : uav.learner->greedyAction(first);
      } else {
        const StepResult r = sky.step(action[u]);
        const bool over = r.terminated || r.truncated;
        if (learning)
          action[u] = uav.learner->observe(0, r.reward, r.observation, r.terminated, r.truncated);
        else
          action[u] = over ? -1 : uav.learner->greedyAction(r.observation);
      }
      share(u);
      parked_[u] = {action[u] >= 0, sky.route().steps.back().cell, sky.time()};
      if (action[u] >= 0) next.push({sky.time(), u});
    }
    std::vector<TimedRoute> routes;
    for (std::size_t u = 0; u < uavs_.size(); ++u) {
      if (learning) ++uavs_[u].episodes;
      const SharedSky& sky = skies_[u];
      routes.push_back(sky.route());
      conflicted_ = conflicted_ || sky.conflicted();
    }
    return routes;
  }
  // Whether some UAV hovered where another flew in (a conflict no refusal could avoid).
  bool conflicted() const { return conflicted_; }

 private:
  // UAV u's motions flown since the last call, reserved for the others.
  void share(std::size_t u) {
    const std::vector<Motion>& motions = skies_[u].motions();
    for (; shared_[u] < motions.size(); ++shared_[u])
      reserved_.add(motions[shared_[u]], static_cast<int>(u));
  }

  std::vector<UavLearner>& uavs_;
  Reservations reserved_;  // every UAV's motions flown so far
  std::vector<Parked> parked_;
  std::vector<OthersOf> others_;  // UAV u's view of them
  std::vector<SharedSky> skies_;
  std::vector<std::size_t> shared_;
  bool conflicted_ = false;
};

bool sameCells(const TimedRoute& a, const TimedRoute& b) {
  if (a.steps.size() != b.steps.size() || a.arrived != b.arrived) return false;
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    if (a.steps[i].cell != b.steps[i].cell || a.steps[i].time_s != b.steps[i].time_s) return false;
  return true;
}

}  // namespace

FleetPlan learnFleetTogether(const Scenario& scenario, const RadioMap& radio,
                             const NetworkMap& network, const FleetLearningSpec& spec) {
  std::vector<UavLearner> uavs = makeUavLearners(scenario, radio, spec);
  FleetPlan plan;
  plan.algorithm = kFleetLearnedTogetherName;
  if (uavs.empty()) return plan;
  const int episodes =
      spec.episodes_per_turn > 0 ? spec.episodes_per_turn : scenario.learning.episodes;
  const int every = std::max(1, episodes / kTogetherEvaluations);
  std::vector<std::vector<double>> rates;
  for (const UavLearner& uav : uavs)
    rates.emplace_back(static_cast<std::size_t>(uav.world.stateCount()), 0.0);
  int evaluations = 0, clear_fleets = 0;
  std::vector<TimedRoute> last;
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < episodes; ++e) {
    FleetFlight(scenario, uavs, rates).fly(/*learning=*/true);
    if ((e + 1) % every != 0 && e + 1 != episodes) continue;
    FleetFlight greedy(scenario, uavs, rates);
    std::vector<TimedRoute> routes = greedy.fly(/*learning=*/false);
    bool clear = !greedy.conflicted();
    for (const TimedRoute& r : routes) clear = clear && r.arrived;
    clear = clear && conflicts(routes, scenario).empty();
    ++evaluations;
    FleetPlan::Round round;
    for (std::size_t u = 0; u < routes.size(); ++u)
      round.changed += last.size() == routes.size() && sameCells(last[u], routes[u]) ? 0 : 1;
    // The network's prices of the greedy fleet as it now flies: what every step pays next.
    for (std::size_t u = 0; u < routes.size(); ++u)
      rates[u] = networkPriceRates(scenario, network, routes, static_cast<int>(u));
    round.summed_price = priceFleet(scenario, network, routes);
    plan.rounds.push_back(round);
    last = routes;
    if (!clear) continue;
    ++clear_fleets;
    // The plan: the cheapest fleet that landed conflict-free, the latest among equals.
    if (round.summed_price <= best) {
      best = round.summed_price;
      plan.routes = std::move(routes);
    }
  }
  int landed = 0;
  for (const TimedRoute& route : last) landed += route.arrived ? 1 : 0;
  plan.note = "learned at once by " + spec.algorithm + ": " + std::to_string(clear_fleets) +
              " of " + std::to_string(evaluations) + " greedy fleets landed conflict-free (every " +
              std::to_string(every) + " episodes); the last: " + std::to_string(landed) + " of " +
              std::to_string(last.size()) + " UAVs landed";
  if (plan.routes.empty())
    throw InputError(std::string(kFleetLearnedTogetherName) + ": " + plan.note);
  return plan;
}

}  // namespace skyroute
