#include "planner/fleet_interference.h"

#include <atomic>
#include <map>
#include <optional>
#include <utility>

#include "common/parallel.h"
#include "planner/fleet_network.h"
#include "planner/network_instants.h"
#include "planner/network_rates.h"
#include "planner/priced_values.h"
#include "planner/space_time_search.h"

namespace skyroute {
namespace {

// What the shared network charges one UAV for its motions, the others' routes fixed.
class NetworkPrice : public MotionCost {
 public:
  // `sampled`: the routes' states; `own`: the instants of the others while `uav` is in
  // the air; `fleet`: the whole fleet's (planner/network_instants.h).
  NetworkPrice(const Scenario& scenario, const NetworkMap& map,
               const std::vector<TimedRoute>& routes, int uav, const SampledStates& sampled,
               SampleInstants& own, SampleInstants& fleet)
      : scenario_(scenario),
        map_(map),
        sampled_(sampled),
        uav_(uav),
        own_(own),
        fleet_(fleet),
        sample_s_(scenario.fleet.network.sample_s),
        nobody_(shareNetwork(map, {})) {  // the ground load alone
    double others_end = 0.0;
    for (std::size_t v = 0; v < routes.size(); ++v) {
      if (static_cast<int>(v) == uav || routes[v].steps.empty()) continue;
      const std::vector<Motion> motions = motionsOf(routes[v], scenario);
      others_end = std::max(others_end, motions.back().t1);
    }
    instants_.assign(flightSamples(sample_s_, others_end), nullptr);
  }

  double cost(const MotionStep& step, double t1) const override {
    const FleetInterferenceSpec& prices = scenario_.fleet.interference;
    double price = 0.0;
    for (long long k = firstSampleAt(step.t0, sample_s_); sampleTime(k) < t1; ++k) {
      price += sample_s_ * ratePerSecond(prices, addedAt(k, stateDuring(step, t1, sampleTime(k))));
    }
    return price;
  }

  // The others' network averaged over their flights (every sample until the last of them
  // lands): what the planning prices a second in the air beside.
  PricingInstant othersOnAverage() const { return meanInstant(map_, othersOverTheirFlights()); }

  // The price of a whole route, summed as the A* sums it (motion by motion, in order).
  double priceOf(const TimedRoute& route) const {
    const std::vector<MotionStep> steps = motionStepsOf(route, scenario_);
    const std::vector<Motion> motions = motionsOf(route, scenario_);
    double price = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) price += cost(steps[i], motions[i].t1);
    return price;
  }

 private:
  double sampleTime(long long k) const { return static_cast<double>(k) * sample_s_; }

  const AddedUav& addedAt(long long k, int state) const {
    const auto key = std::make_pair(k, state);
    const auto it = added_.find(key);
    if (it != added_.end()) return it->second;
    return added_.emplace(key, AddedUavs(map_, othersAt(k)).at(state)).first->second;
  }

  bool ownAt(long long k) const { return sampled_.at(static_cast<std::size_t>(uav_), k) >= 0; }

  SampleInstants& storeAt(long long k) const { return ownAt(k) ? own_ : fleet_; }

  // The others' instant at sample k: kept from when it was last asked with the same
  // states, else solved (and kept).
  const PricingInstant& othersAt(long long k) const {
    if (static_cast<std::size_t>(k) >= instants_.size()) return nobody_;
    const PricingInstant*& at = instants_[static_cast<std::size_t>(k)];
    if (at) return *at;
    std::vector<int> states = sampled_.airborneAt(k, uav_);
    SampleInstants& store = storeAt(k);
    at = store.find(k, states);
    if (!at) at = &store.store(k, states, solve(states));
    return *at;
  }

  PricingInstant solve(const std::vector<int>& states) const {
    return PricingInstant(shareNetwork(map_, states, InstantParts::kForPricing));
  }

  // The others' instant at every sample of their flights, as othersAt gives each, in one
  // pass: those not kept solved on every core, each load fixed point on its own; the
  // same bits.
  std::vector<const PricingInstant*> othersOverTheirFlights() const {
    std::vector<long long> missing;
    std::vector<std::vector<int>> states;
    for (long long k = 0; static_cast<std::size_t>(k) < instants_.size(); ++k) {
      const PricingInstant*& at = instants_[static_cast<std::size_t>(k)];
      if (at) continue;
      std::vector<int> airborne = sampled_.airborneAt(k, uav_);
      at = storeAt(k).find(k, airborne);
      if (at) continue;
      missing.push_back(k);
      states.push_back(std::move(airborne));
    }
    std::vector<PricingInstant> solved(missing.size());
    parallelItems(static_cast<int>(missing.size()), [&](int i) {
      const std::size_t at = static_cast<std::size_t>(i);
      solved[at] = solve(states[at]);
    });
    for (std::size_t i = 0; i < missing.size(); ++i) {
      const long long k = missing[i];
      instants_[static_cast<std::size_t>(k)] =
          &storeAt(k).store(k, std::move(states[i]), std::move(solved[i]));
    }
    return instants_;
  }

  const Scenario& scenario_;
  const NetworkMap& map_;
  const SampledStates& sampled_;
  const int uav_;
  SampleInstants& own_;
  SampleInstants& fleet_;
  const double sample_s_;
  const PricingInstant nobody_;
  // Per sample of the others' flights, its instant (in own_ or fleet_) once asked.
  mutable std::vector<const PricingInstant*> instants_;
  mutable std::map<std::pair<long long, int>, AddedUav> added_;
};

// The planning price: each second in the air at its state's rate (a move's time half at
// each end), so that PricedValues (planner/priced_values.h) is its exact cost-to-go in
// free airspace.
class StaticPrice : public MotionCost {
 public:
  explicit StaticPrice(const RatesBeside& rates) : rates_(rates) {}
  double cost(const MotionStep& step, double t1) const override {
    const double d = t1 - step.t0;
    if (step.from == kOnTheGround) return d * rate(step.to);
    if (step.to == kLanded) return d * rate(step.from);
    return 0.5 * d * (rate(step.from) + rate(step.to));
  }

 private:
  double rate(int state) const { return rates_(state); }
  const RatesBeside& rates_;
};

bool sameRoute(const TimedRoute& a, const TimedRoute& b) {
  if (a.departure_s != b.departure_s || a.steps.size() != b.steps.size()) return false;
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    if (a.steps[i].cell != b.steps[i].cell || a.steps[i].time_s != b.steps[i].time_s) return false;
  return true;
}

// Every route's network price under the others as they now are, and the summed price.
// Each route's on its own, so on every core: a route asks the others' instants while it is
// in the air (its own to solve); the whole fleet's, shared across the responses, are not
// shared between the threads (each keeps its own).
double priceAll(const Scenario& scenario, const NetworkMap& map, std::vector<TimedRoute>& routes,
                FleetInstants& instants) {
  std::vector<double> prices(routes.size());
  parallelItems(static_cast<int>(routes.size()), [&](int u) {
    const std::size_t at = static_cast<std::size_t>(u);
    SampleInstants fleet;
    prices[at] = NetworkPrice(scenario, map, routes, u, instants.sampled, instants.own[at], fleet)
                     .priceOf(routes[at]);
  });
  double summed = 0.0;
  for (std::size_t u = 0; u < routes.size(); ++u) {
    routes[u].network_cost = prices[u];
    summed += routes[u].cost + prices[u];
  }
  return summed;
}

// The airspace of every route but one UAV's: `fleet` holds each route's motions as its
// UAV's own.
class OthersThan : public Airspace {
 public:
  OthersThan(const Reservations& fleet, int uav) : fleet_(fleet), uav_(uav) {}
  bool blocked(const MotionStep&, const Motion& motion) const override {
    return fleet_.blockedExcept(uav_, motion);
  }

 private:
  const Reservations& fleet_;
  const int uav_;
};

// What the rounds keep between the responses: the pricing's states and instants, every
// route's reservations.
struct RoundsMemory {
  RoundsMemory(const Scenario& scenario, const std::vector<TimedRoute>& routes)
      : instants(scenario, routes),
        airspace(scenario, scenario.grid.cellSize() / scenario.speed_mps) {
    for (std::size_t u = 0; u < routes.size(); ++u) airspace.add(routes[u], static_cast<int>(u));
  }
  void changed(std::size_t u, const TimedRoute& route) {
    instants.sampled.update(u, route);
    airspace.remove(static_cast<int>(u));
    airspace.add(route, static_cast<int>(u));
  }
  FleetInstants instants;
  Reservations airspace;
};

// One UAV's best response to the others; true when it took a cheaper route.
bool respond(const Scenario& scenario, const RadioMap& radio, const NetworkMap& map,
             GridWorld& world, PricedValues& priced, std::size_t u, FleetPlan& plan,
             RoundsMemory& memory, int next) {
  const Mission& m = scenario.fleet.missions[u];
  const Scenario s = missionScenario(scenario, m);
  aimWorld(world, m);
  FleetInstants& instants = memory.instants;
  const OthersThan others(memory.airspace, static_cast<int>(u));
  const NetworkPrice price(scenario, map, plan.routes, static_cast<int>(u), instants.sampled,
                           instants.own[u], instants.fleet);
  const RatesBeside rates(map, price.othersOnAverage(), scenario.fleet.interference);
  // What follows runs on one core; on the other the next responder's instants, then this
  // response's rates along its way.
  std::optional<OnTheOtherCore> ahead;
  ahead.emplace([&, next](const std::atomic<bool>& stop) {
    if (next >= 0 && static_cast<std::size_t>(next) != u)
      solveAhead(map, instants.sampled, instants.own[static_cast<std::size_t>(next)],
                 static_cast<std::size_t>(next), stop);
    if (!stop.load()) rates.priceAhead(wayOrder(scenario, m, map.states), stop);
  });
  const Motion landing = landingMotion(scenario, m.goal, 0.0);
  priced.aim([&rates](int state) { return rates(state); }, landing.t1 - landing.t0);
  const StaticPrice planning(rates);
  TimedRoute& current = plan.routes[u];
  const double current_price = current.cost + price.priceOf(current);
  TimedRoute candidate =
      planInSpaceTime(s, world, radio, priced, m, others, plan.expansions, &planning);
  if (!candidate.arrived || sameRoute(candidate, current)) return false;
  candidate.network_cost = price.priceOf(candidate);  // in time, as the current one's
  if (!(candidate.cost + candidate.network_cost < current_price)) return false;
  current = std::move(candidate);
  ahead.reset();  // before the states it reads change
  memory.changed(u, current);
  return true;
}

// The turns of the best responses: a UAV none of whose others changed its route since
// its own last response is not asked again, since the same inputs give the same search
// and so the same answer (no change: its route is that answer or was kept against it).
class Turns {
 public:
  explicit Turns(std::size_t uavs) : changed_at_(uavs, -1), responded_at_(uavs, -1) {}
  bool due(std::size_t u) const {
    if (responded_at_[u] < 0) return true;
    for (std::size_t v = 0; v < changed_at_.size(); ++v)
      if (v != u && changed_at_[v] > responded_at_[u]) return true;
    return false;
  }
  // The first UAV due after `u` (round after round), -1 for none.
  int nextDue(std::size_t u) const {
    for (std::size_t i = 1; i <= changed_at_.size(); ++i) {
      const std::size_t v = (u + i) % changed_at_.size();
      if (due(v)) return static_cast<int>(v);
    }
    return -1;
  }
  void responded(std::size_t u, bool changed) {
    responded_at_[u] = ++turn_;
    if (changed) changed_at_[u] = turn_;
  }

 private:
  std::vector<long long> changed_at_, responded_at_;
  long long turn_ = 0;
};

}  // namespace

std::vector<double> networkPriceRates(const Scenario& scenario, const NetworkMap& network,
                                      const std::vector<TimedRoute>& routes, int uav) {
  FleetInstants instants(scenario, routes);
  const NetworkPrice price(scenario, network, routes, uav, instants.sampled,
                           instants.own[static_cast<std::size_t>(uav)], instants.fleet);
  return RatesBeside(network, price.othersOnAverage(), scenario.fleet.interference).all();
}

double networkPriceOf(const Scenario& scenario, const NetworkMap& network,
                      const std::vector<TimedRoute>& routes, int uav) {
  FleetInstants instants(scenario, routes);
  return NetworkPrice(scenario, network, routes, uav, instants.sampled,
                      instants.own[static_cast<std::size_t>(uav)], instants.fleet)
      .priceOf(routes[static_cast<std::size_t>(uav)]);
}

double priceFleet(const Scenario& scenario, const NetworkMap& network,
                  std::vector<TimedRoute>& routes) {
  FleetInstants instants(scenario, routes);
  return priceAll(scenario, network, routes, instants);
}

FleetPlan planFleetInterference(const Scenario& scenario, const RadioMap& radio,
                                const NetworkMap& network) {
  FleetPlan plan = planFleetPrioritised(scenario, radio);
  plan.algorithm = kFleetInterferenceName;
  if (plan.routes.empty()) return plan;
  GridWorld world(missionScenario(scenario, scenario.fleet.missions.front()), radio);
  PricedValues priced(world);
  RoundsMemory memory(scenario, plan.routes);
  Turns turns(plan.routes.size());
  for (int round = 0; round < scenario.fleet.interference.max_rounds; ++round) {
    FleetPlan::Round r;
    for (std::size_t u = 0; u < plan.routes.size(); ++u) {
      if (!turns.due(u)) continue;
      const bool changed =
          respond(scenario, radio, network, world, priced, u, plan, memory, turns.nextDue(u));
      turns.responded(u, changed);
      if (changed) ++r.changed;
    }
    // Unchanged routes keep the prices the last round gave them.
    r.summed_price = round > 0 && r.changed == 0
                         ? plan.rounds.back().summed_price
                         : priceAll(scenario, network, plan.routes, memory.instants);
    plan.rounds.push_back(r);
    if (r.changed == 0) break;
  }
  plan.note = plan.rounds.back().changed == 0
                  ? "best responses settled after " + std::to_string(plan.rounds.size()) + " rounds"
                  : "stopped at fleet.interference.max_rounds with routes still changing";
  return plan;
}

}  // namespace skyroute
