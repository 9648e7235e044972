#include "planner/fleet_planner.h"

#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

#include "planner/exact_optimum.h"
#include "planner/shortest_path.h"
#include "sim_world/flight_energy.h"
#include "sim_world/grid_world.h"

namespace skyroute {
namespace {

constexpr long long kMaxExpansions = 2'000'000;  // about 200 MB of nodes

int stateOf(const Scenario& s, Cell c) {
  return c.z * s.grid.cellCount() + s.grid.index(c);
}
Cell cellOf(const Scenario& s, int state) {
  Cell c = s.grid.cellAt(state % s.grid.cellCount());
  c.z = state / s.grid.cellCount();
  return c;
}

// The motions of earlier UAVs, bucketed by time so a move asks only those it overlaps.
class Reservations {
 public:
  Reservations(const Scenario& s, double bucket_s) : scenario_(s), bucket_s_(bucket_s) {}
  void add(const TimedRoute& route) {
    for (const Motion& m : motionsOf(route, scenario_)) {
      motions_.push_back(m);
      for (long long b = bucket(m.t0); b <= bucket(m.t1); ++b)
        buckets_[b].push_back(motions_.size() - 1);
    }
  }
  bool conflicts(const Motion& m) const {
    const double separation = scenario_.fleet.separation_m;
    for (long long b = bucket(m.t0); b <= bucket(m.t1); ++b) {
      const auto it = buckets_.find(b);
      if (it == buckets_.end()) continue;
      for (std::size_t k : it->second) {
        if (closestDistance(m, motions_[k], scenario_.fleet.vertical_separation_m) < separation)
          return true;
      }
    }
    return false;
  }

 private:
  long long bucket(double t) const { return static_cast<long long>(std::floor(t / bucket_s_)); }
  const Scenario& scenario_;
  double bucket_s_;
  std::vector<Motion> motions_;
  std::map<long long, std::vector<std::size_t>> buckets_;
};

// One UAV by A* over (state, time).
class SpaceTimeSearch {
 public:
  SpaceTimeSearch(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                  const std::vector<double>& values, const Reservations& reserved)
      : s_(s),
        world_(world),
        radio_(radio),
        values_(values),
        reserved_(reserved),
        wait_s_(s.grid.cellSize() / s.speed_mps),
        ground_hold_cost_(s.fleet.ground_hold_cost.value_or(-s.rewards.reliable_move)),
        hover_kj_(FlightEnergy(s).hoverJoules(wait_s_) / 1000.0) {}

  TimedRoute plan(const Mission& m, long long& expansions) {
    const double horizon = m.departure_s + world_.maxSteps() * std::sqrt(2.0) * wait_s_;
    push(kOnTheGround, m.departure_s, 0.0, -1);
    while (!open_.empty()) {
      const auto [f, minus_g, index] = open_.top();
      open_.pop();
      const Node node = nodes_[static_cast<std::size_t>(index)];
      if (node.closed) continue;
      nodes_[static_cast<std::size_t>(index)].closed = true;
      if (++expansions > kMaxExpansions) break;
      if (node.time_s > horizon) continue;
      if (node.state == kOnTheGround) {
        takeOff(index, node);
      } else if (world_.isGoal(node.state)) {
        // Lands when the descent is clear, else hovers over the destination.
        if (!reserved_.conflicts(landingMotion(s_, cellOf(s_, node.state), node.time_s)))
          return routeTo(index, m);
        wait(index, node);
      } else {
        expand(index, node);
      }
    }
    TimedRoute none;
    none.id = m.id;
    none.departure_s = m.departure_s;
    return none;
  }

 private:
  // The UAV before its take-off, over which it waits for free (it is not in the air).
  static constexpr int kOnTheGround = -1;
  struct Node {
    int state;
    double time_s, g;
    int parent;
    bool closed = false;
  };
  // f, -g, node: a min-heap on f, and among equal f the deepest first, so that the free
  // waits on the ground are taken only when the routes from earlier departures are spent.
  using Entry = std::tuple<double, double, int>;

  double heuristic(int state) const {
    if (state == kOnTheGround) state = world_.startCell();
    return -values_[static_cast<std::size_t>(state)];
  }
  Point centre(int state) const { return s_.grid.center(cellOf(s_, state)); }
  double height(int state) const {
    return s_.altitudes_m[static_cast<std::size_t>(state / s_.grid.cellCount())];
  }

  // A hover for wait_s_ in `state`'s cell: a move into it, its hover energy and outage.
  double waitCost(int state) const {
    const CellLink link = radio_.cellLink(state);
    const RewardTable& r = s_.rewards;
    double reward = link.reliable ? r.reliable_move : r.move;
    if (r.energy_per_kj != 0.0) reward += r.energy_per_kj * hover_kj_;
    if (r.outage_per_s != 0.0) reward += r.outage_per_s * link.outage_probability * wait_s_;
    return -reward;
  }

  void takeOff(int index, const Node& node) {
    push(kOnTheGround, node.time_s + wait_s_, node.g + ground_hold_cost_, index);
    const Motion climb = takeOffMotion(s_, cellOf(s_, world_.startCell()), node.time_s);
    if (!reserved_.conflicts(climb)) push(world_.startCell(), climb.t1, node.g, index);
  }

  void push(int state, double time_s, double g, int parent) {
    const auto key = std::make_pair(state, std::llround(time_s * 1000.0));
    const auto it = index_.find(key);
    if (it != index_.end() && nodes_[static_cast<std::size_t>(it->second)].g <= g) return;
    nodes_.push_back({state, time_s, g, parent});
    const int index = static_cast<int>(nodes_.size() - 1);
    index_[key] = index;
    open_.push({g + heuristic(state), -g, index});
  }

  bool free(const Node& node, int next, double t1) const {
    const double za = height(node.state), zb = height(next);
    const Motion m{centre(node.state), centre(next), node.time_s, t1, std::min(za, zb),
                   std::max(za, zb)};
    return !reserved_.conflicts(m);
  }

  void wait(int index, const Node& node) {
    const double t1 = node.time_s + wait_s_;
    if (free(node, node.state, t1)) push(node.state, t1, node.g + waitCost(node.state), index);
  }

  void expand(int index, const Node& node) {
    for (int a = 0; a < world_.actionCount(); ++a) {
      const Transition& t = world_.transition(node.state, a);
      if (t.invalid ||
          (values_[static_cast<std::size_t>(t.next)] == -std::numeric_limits<double>::infinity()))
        continue;
      const double t1 = node.time_s + world_.flightSeconds(t);
      if (free(node, t.next, t1)) push(t.next, t1, node.g - t.reward, index);
    }
    wait(index, node);
  }



  TimedRoute routeTo(int index, const Mission& m) const {
    TimedRoute r;
    r.id = m.id;
    r.arrived = true;
    r.cost = nodes_[static_cast<std::size_t>(index)].g;
    for (int k = index; k >= 0; k = nodes_[static_cast<std::size_t>(k)].parent) {
      const Node& n = nodes_[static_cast<std::size_t>(k)];
      if (n.state == kOnTheGround) {
        r.departure_s = n.time_s;
        break;  // the last wait on the ground: the departure
      }
      r.steps.insert(r.steps.begin(), {cellOf(s_, n.state), n.time_s});
    }
    return r;
  }

  const Scenario& s_;
  const GridWorld& world_;
  const RadioMap& radio_;
  const std::vector<double>& values_;
  const Reservations& reserved_;
  const double wait_s_, ground_hold_cost_, hover_kj_;
  std::vector<Node> nodes_;
  std::map<std::pair<int, long long>, int> index_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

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
    const int state = stateOf(s, rollout.path[i]);
    if (i > 0) {
      const int from = stateOf(s, rollout.path[i - 1]);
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

FleetPlan planFleetIndependent(const Scenario& scenario, const RadioMap& radio) {
  FleetPlan plan;
  plan.algorithm = kFleetIndependentName;
  for (const Mission& m : scenario.fleet.missions) {
    const Scenario s = missionScenario(scenario, m);
    const GridWorld world(s, radio);
    plan.routes.push_back(timedPath(s, world, m, planOptimal(s, world, 1).greedy));
  }
  return plan;
}

FleetPlan planFleetPrioritised(const Scenario& scenario, const RadioMap& radio) {
  FleetPlan plan;
  plan.algorithm = kFleetPrioritisedName;
  Reservations reserved(scenario, scenario.grid.cellSize() / scenario.speed_mps);
  for (const Mission& m : scenario.fleet.missions) {
    const Scenario s = missionScenario(scenario, m);
    const GridWorld world(s, radio);
    const OptimalPlan single = solveExactOptimum(world, 1.0);
    SpaceTimeSearch search(s, world, radio, single.values, reserved);
    TimedRoute route = search.plan(m, plan.expansions);
    if (!route.arrived) {
      throw InputError("fleet_prioritised: mission " + m.id +
                       " finds no route clear of the UAVs planned before it within its step "
                       "limit and 2,000,000 expansions");
    }
    reserved.add(route);
    plan.routes.push_back(std::move(route));
  }
  return plan;
}

}  // namespace skyroute
