#include "planner/space_time_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

#include "common/state_moves.h"
#include "planner/priced_values.h"
#include "planner/resumable_values.h"
#include "sim_world/flight_energy.h"

namespace skyroute {
namespace {

Cell cellOf(const Scenario& s, int state) {
  return cellOfState(s.grid, state);
}

}  // namespace

double hoverCost(const Scenario& s, const RadioMap& radio, int state) {
  const double wait_s = s.grid.cellSize() / s.speed_mps;
  const CellLink link = radio.cellLink(state);
  const RewardTable& r = s.rewards;
  double reward = link.reliable ? r.reliable_move : r.move;
  if (r.energy_per_kj != 0.0)
    reward += r.energy_per_kj * FlightEnergy(s).hoverJoules(wait_s) / 1000.0;
  if (r.outage_per_s != 0.0) reward += r.outage_per_s * link.outage_probability * wait_s;
  return -reward;
}

double groundHoldCost(const Scenario& s) {
  return s.fleet.ground_hold_cost.value_or(-s.rewards.reliable_move);
}

namespace {

// One UAV by A* over (state, time).
class SpaceTimeSearch {
 public:
  SpaceTimeSearch(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                  std::function<double(int)> value, const Airspace& airspace,
                  const MotionCost* extra, SpaceTimeBudget budget = {})
      : s_(s),
        world_(world),
        radio_(radio),
        value_(std::move(value)),
        airspace_(airspace),
        extra_(extra),
        budget_(budget),
        wait_s_(s.grid.cellSize() / s.speed_mps),
        ground_hold_cost_(groundHoldCost(s)) {}

  TimedRoute plan(const Mission& m, long long& expansions) {
    const double horizon = m.departure_s + world_.maxSteps() * std::sqrt(2.0) * wait_s_;
    long long expanded = 0;
    // On the ground the take-off's price is still ahead (at the departure's, for a
    // price that changes in time).
    const Motion climb = takeOffMotion(s_, cellOf(s_, world_.startCell()), m.departure_s);
    ground_h_ = -value_(world_.startCell()) +
                priced({kOnTheGround, world_.startCell(), m.departure_s}, climb.t1);
    push(kOnTheGround, m.departure_s, {0.0, 0.0}, -1);
    while (!open_.empty()) {
      const auto [f, minus_g, index] = open_.top();
      open_.pop();
      const Node node = nodes_[static_cast<std::size_t>(index)];
      if (node.closed) continue;
      nodes_[static_cast<std::size_t>(index)].closed = true;
      ++expansions;
      if (++expanded > kMaxSpaceTimeExpansions) break;  // this search's own limit
      if (expanded == budget_.exact_expansions && budget_.then_weight > 1.0) weigh();
      if (node.time_s > horizon) continue;
      if (node.state == kLanded) return routeTo(node.parent, m, node.g);
      if (node.state == kOnTheGround) {
        takeOff(index, node);
      } else if (world_.isGoal(node.state)) {
        // Lands when the descent is clear, else hovers over the destination.
        const MotionStep step{node.state, kLanded, node.time_s};
        const Motion landing = landingMotion(s_, cellOf(s_, node.state), node.time_s);
        if (!airspace_.blocked(step, landing)) {
          const double price = priced(step, landing.t1);
          if (price == 0.0) return routeTo(index, m, node.g);
          push(kLanded, landing.t1, node.g.plus(0.0, price), index);  // the cheapest first
        }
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
  // A cost so far: the MDP's (minus its return) and the extra prices, apart so that the
  // route reports its MDP cost exactly.
  struct Cost {
    double mdp = 0.0, extra = 0.0;
    double total() const { return mdp + extra; }
    Cost plus(double more_mdp, double more_extra) const {
      return {mdp + more_mdp, extra + more_extra};
    }
  };
  struct Node {
    int state;
    double time_s;
    Cost g;
    int parent;
    bool closed = false;
  };
  // f, -g, node: a min-heap on f, and among equal f the deepest first, so that the free
  // waits on the ground are taken only when the routes from earlier departures are spent.
  using Entry = std::tuple<double, double, int>;

  double heuristic(int state) const {
    if (state == kLanded) return 0.0;
    if (state == kOnTheGround) return ground_h_;
    return -value_(state);
  }
  // The order's estimate: g + h, or past the exact budget g + w h on costs without the
  // goal's reward (every route takes it once, on its move into the destination; those
  // costs are >= 0, so the route found costs at most w times the cheapest's).
  double estimate(int state, double g) const {
    if (weight_ == 1.0) return g + heuristic(state);
    const bool entered = state == kLanded || (state >= 0 && world_.isGoal(state));
    const double goal = s_.rewards.goal;
    return (entered ? g + goal : g) + weight_ * (entered ? 0.0 : heuristic(state) + goal);
  }
  // From exact to bounded: the open nodes ordered again by the weighted estimate.
  void weigh() {
    weight_ = budget_.then_weight;
    std::vector<Entry> open;
    for (const auto& [key, index] : index_) {
      const Node& n = nodes_[static_cast<std::size_t>(index)];
      if (!n.closed) open.push_back(entry(n.state, n.g.total(), index));
    }
    open_ = decltype(open_)(std::greater<Entry>(), std::move(open));
  }
  Entry entry(int state, double g, int index) const {
    const double f = estimate(state, g);
    // With extra prices, sums of equal routes' prices in other orders differ in their
    // last bits: f to a millionth, so that they tie and the deepest is taken first
    // rather than the whole plateau of equal routes.
    return {extra_ ? std::round(f * 1e6) / 1e6 : f, -g, index};
  }
  Point centre(int state) const { return s_.grid.center(cellOf(s_, state)); }
  double height(int state) const {
    return s_.altitudes_m[static_cast<std::size_t>(state / s_.grid.cellCount())];
  }

  double waitCost(int state) const { return hoverCost(s_, radio_, state); }

  double priced(const MotionStep& step, double t1) const {
    return extra_ ? extra_->cost(step, t1) : 0.0;
  }

  void takeOff(int index, const Node& node) {
    push(kOnTheGround, node.time_s + wait_s_, node.g.plus(ground_hold_cost_, 0.0), index);
    const Motion climb = takeOffMotion(s_, cellOf(s_, world_.startCell()), node.time_s);
    const MotionStep step{kOnTheGround, world_.startCell(), node.time_s};
    if (!airspace_.blocked(step, climb))
      push(world_.startCell(), climb.t1, node.g.plus(0.0, priced(step, climb.t1)), index);
  }

  void push(int state, double time_s, Cost g, int parent) {
    const auto key = std::make_pair(state, std::llround(time_s * 1000.0));
    const auto it = index_.find(key);
    if (it != index_.end() && nodes_[static_cast<std::size_t>(it->second)].g.total() <= g.total())
      return;
    nodes_.push_back({state, time_s, g, parent});
    const int index = static_cast<int>(nodes_.size() - 1);
    index_[key] = index;
    open_.push(entry(state, g.total(), index));
  }

  bool free(const Node& node, int next, double t1) const {
    const double za = height(node.state), zb = height(next);
    const Motion m{centre(node.state), centre(next),    node.time_s, t1,
                   std::min(za, zb),   std::max(za, zb)};
    return !airspace_.blocked({node.state, next, node.time_s}, m);
  }
  // The move's cost beyond `reward`, from `node` to `next` ending at `t1`.
  double moveCost(const Node& node, int next, double t1) const {
    return priced({node.state, next, node.time_s}, t1);
  }

  void wait(int index, const Node& node) {
    const double t1 = node.time_s + wait_s_;
    if (free(node, node.state, t1))
      push(node.state, t1, node.g.plus(waitCost(node.state), moveCost(node, node.state, t1)),
           index);
  }

  void expand(int index, const Node& node) {
    for (int a = 0; a < world_.actionCount(); ++a) {
      const Transition& t = world_.transition(node.state, a);
      if (t.invalid || value_(t.next) == -std::numeric_limits<double>::infinity()) continue;
      const double t1 = node.time_s + world_.flightSeconds(t);
      if (free(node, t.next, t1))
        push(t.next, t1, node.g.plus(-t.reward, moveCost(node, t.next, t1)), index);
    }
    wait(index, node);
  }

  // The route landing from node `index`, its cost `cost` (the landing's price included).
  TimedRoute routeTo(int index, const Mission& m, Cost cost) const {
    TimedRoute r;
    r.id = m.id;
    r.arrived = true;
    r.search_weight = weight_;
    r.cost = cost.mdp;
    r.network_cost = cost.extra;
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
  const std::function<double(int)> value_;  // the exact single-UAV values
  const Airspace& airspace_;
  const MotionCost* extra_;
  const SpaceTimeBudget budget_;
  double weight_ = 1.0;  // the heuristic's, budget_.then_weight past the exact budget
  const double wait_s_, ground_hold_cost_;
  double ground_h_ = 0.0;
  std::vector<Node> nodes_;
  std::map<std::pair<int, long long>, int> index_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

}  // namespace

Reservations::Reservations(const Scenario& s, double bucket_s)
    : scenario_(s),
      bucket_s_(bucket_s),
      // A move (at most a cell's diagonal) widened by the separation spans two tiles a side.
      tile_m_(2.0 * (s.fleet.separation_m + s.grid.cellSize())) {}

template <class Visit>
void Reservations::forEachKey(const Motion& m, double margin_m, Visit&& visit) const {
  // A tile index in 16 bits (maps of up to 32,768 tiles a side: a 32,768-tile side is
  // thousands of kilometres), the time bucket above them.
  const auto tile = [&](double x) {
    return static_cast<long long>(std::floor(x / tile_m_)) + (1LL << 15);
  };
  const long long x0 = tile(std::min(m.from.x, m.to.x) - margin_m),
                  x1 = tile(std::max(m.from.x, m.to.x) + margin_m),
                  y0 = tile(std::min(m.from.y, m.to.y) - margin_m),
                  y1 = tile(std::max(m.from.y, m.to.y) + margin_m);
  for (long long b = bucket(m.t0); b <= bucket(m.t1); ++b)
    for (long long x = x0; x <= x1; ++x)
      for (long long y = y0; y <= y1; ++y)
        // Shifted unsigned: a bucket before time 0 (a route reserved from before the
        // fleet's time 0) is a key too, not undefined behaviour.
        if (visit(static_cast<long long>((static_cast<unsigned long long>(b) << 32) |
                                         (static_cast<unsigned long long>(x) << 16) |
                                         static_cast<unsigned long long>(y))))
          return;  // the visitor has its answer
}

void Reservations::add(const TimedRoute& route, int owner) {
  for (const Motion& m : motionsOf(route, scenario_)) add(m, owner);
}

void Reservations::remove(int owner) {
  constexpr int kRemoved = -3;  // no asker's own: but the motion is in no bucket any more
  for (std::size_t k = 0; k < motions_.size(); ++k) {
    if (owners_[k] != owner) continue;
    forEachKey(motions_[k], scenario_.fleet.separation_m, [&](long long key) {
      std::vector<std::size_t>& filed = buckets_[key];
      filed.erase(std::remove(filed.begin(), filed.end(), k), filed.end());
      return false;
    });
    owners_[k] = kRemoved;
  }
}

void Reservations::add(const Motion& m, int owner) {
  motions_.push_back(m);
  owners_.push_back(owner);
  forEachKey(m, scenario_.fleet.separation_m, [&](long long key) {
    buckets_[key].push_back(motions_.size() - 1);
    return false;
  });
}

bool Reservations::blocked(const MotionStep&, const Motion& motion) const {
  return blockedExcept(-2, motion);
}

bool Reservations::blockedExcept(int owner, const Motion& motion) const {
  const double separation = scenario_.fleet.separation_m;
  bool found = false;
  forEachKey(motion, 0.0, [&](long long key) {
    const auto it = buckets_.find(key);
    if (it == buckets_.end()) return false;
    for (std::size_t k : it->second) {
      if (owners_[k] != owner &&
          closestDistance(motion, motions_[k], scenario_.fleet.vertical_separation_m) < separation)
        return found = true;
    }
    return false;
  });
  return found;
}

long long Reservations::bucket(double t) const {
  return static_cast<long long>(std::floor(t / bucket_s_));
}

TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           const std::vector<double>& values, const Mission& m,
                           const Airspace& airspace, long long& expansions,
                           const MotionCost* extra) {
  const auto value = [&values](int state) { return values[static_cast<std::size_t>(state)]; };
  return SpaceTimeSearch(s, world, radio, value, airspace, extra).plan(m, expansions);
}

TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           ResumableValues& values, const Mission& m, const Airspace& airspace,
                           long long& expansions, SpaceTimeBudget budget) {
  const auto value = [&values](int state) { return values.value(state); };
  return SpaceTimeSearch(s, world, radio, value, airspace, nullptr, budget).plan(m, expansions);
}

TimedRoute planInSpaceTime(const Scenario& s, const GridWorld& world, const RadioMap& radio,
                           PricedValues& values, const Mission& m, const Airspace& airspace,
                           long long& expansions, const MotionCost* extra) {
  const auto value = [&values](int state) { return values.value(state); };
  return SpaceTimeSearch(s, world, radio, value, airspace, extra).plan(m, expansions);
}

std::vector<MotionStep> motionStepsOf(const TimedRoute& route, const Scenario& scenario) {
  std::vector<MotionStep> steps;
  if (route.steps.empty()) return steps;
  const auto state = [&](const TimedCell& c) { return worldState(scenario.grid, c.cell); };
  steps.push_back({kOnTheGround, state(route.steps.front()), route.departure_s});
  for (std::size_t i = 1; i < route.steps.size(); ++i)
    steps.push_back({state(route.steps[i - 1]), state(route.steps[i]), route.steps[i - 1].time_s});
  if (route.arrived)
    steps.push_back({state(route.steps.back()), kLanded, route.steps.back().time_s});
  return steps;
}

}  // namespace skyroute
