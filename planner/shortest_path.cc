#include "planner/shortest_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "planner/reversed_moves.h"

namespace skyroute {
namespace {

constexpr double kUnreached = -std::numeric_limits<double>::infinity();

// True when every move but those into the destination costs (reward <= 0).
template <class World>
bool isShortestPathProblem(const World& world) {
  for (int c = 0; c < world.stateCount(); ++c) {
    if (world.isGoal(c) || world.isNoFly(c)) continue;
    for (int a = 0; a < world.actionCount(); ++a) {
      const Transition& t = world.transition(c, a);
      if (!t.reaches_goal && t.reward > 0.0) return false;
    }
  }
  return true;
}

template <class World>
int stepsFromStart(const World& world, const std::vector<int>& policy) {
  int cell = world.startCell(), steps = 0;
  while (!world.isGoal(cell) && steps <= world.maxSteps()) {
    cell = world.transition(cell, policy[static_cast<std::size_t>(cell)]).next;
    ++steps;
  }
  return steps;
}

// What is still to fly from a cell along the chosen route: the tie-break's keys.
struct ToGo {
  double unreliable_m = 0.0;  // metres outside the reliable zone (eq. 4's complement)
  double length_m = 0.0;
};

// Two returns that differ by rounding only: the same moves summed in another order.
bool tiedReturns(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

// The policy: for every cell, among the moves of the best return (up to rounding), the
// one whose route flies the fewest metres outside the reliable zone, then the fewest
// metres, then the lowest action. Cells are taken in Dijkstra's settling order and a
// move counts only towards a cell settled before, so the policy never cycles, and the
// move that set the cell's value (Dijkstra's tree) is always among the candidates.
template <class World>
std::vector<int> tiedCoveredPolicy(const World& world, const std::vector<double>& values,
                                   const std::vector<int>& settled_order) {
  const std::size_t cells = values.size();
  std::vector<int> policy(cells, 0);
  std::vector<ToGo> to_go(cells);
  std::vector<char> done(cells, 0);
  for (int cell : settled_order) {
    const std::size_t c = static_cast<std::size_t>(cell);
    bool found = false;
    for (int a = 0; a < world.actionCount(); ++a) {
      const Transition& t = world.transition(cell, a);
      if (t.invalid || (!t.reaches_goal && !done[static_cast<std::size_t>(t.next)])) continue;
      const double value =
          t.reaches_goal ? t.reward : t.reward + values[static_cast<std::size_t>(t.next)];
      if (!tiedReturns(value, values[c])) continue;
      ToGo route{t.length_m - t.reliable_length_m, t.length_m};
      if (!t.reaches_goal) {
        route.unreliable_m += to_go[static_cast<std::size_t>(t.next)].unreliable_m;
        route.length_m += to_go[static_cast<std::size_t>(t.next)].length_m;
      }
      if (!found || std::tie(route.unreliable_m, route.length_m) <
                        std::tie(to_go[c].unreliable_m, to_go[c].length_m)) {
        policy[c] = a;
        to_go[c] = route;
        found = true;
      }
    }
    done[c] = 1;
  }
  return policy;
}

template <class World>
std::optional<OptimalPlan> shortestPath(const World& world, double gamma) {
  if (gamma != 1.0 || !isShortestPathProblem(world)) return std::nullopt;
  const int cells = world.stateCount(), actions = world.actionCount();
  OptimalPlan plan;
  plan.values.assign(static_cast<std::size_t>(cells), kUnreached);
  for (int c = 0; c < cells; ++c) {
    if (world.isGoal(c)) plan.values[static_cast<std::size_t>(c)] = 0.0;
  }
  // Max-heap on the value (min on the cost), ties by cell for a fixed order.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry> frontier;
  for (int c = 0; c < cells; ++c) {
    if (world.isGoal(c)) continue;
    if (world.isNoFly(c)) {
      plan.values[static_cast<std::size_t>(c)] = 0.0;  // never entered, as value iteration has it
      continue;
    }
    for (int a = 0; a < actions; ++a) {
      const Transition& t = world.transition(c, a);
      if (t.reaches_goal && t.reward > plan.values[static_cast<std::size_t>(c)])
        plan.values[static_cast<std::size_t>(c)] = t.reward;
    }
    if (plan.values[static_cast<std::size_t>(c)] != kUnreached)
      frontier.push({plan.values[static_cast<std::size_t>(c)], c});
  }
  const ReversedMoves reversed = reverseMoves(
      world, [&](int c) { return !world.isGoal(c) && !world.isNoFly(c); },
      [](const Transition& t) { return !t.reaches_goal; });
  std::vector<char> settled(static_cast<std::size_t>(cells), 0);
  std::vector<int> settled_order;
  while (!frontier.empty()) {
    const auto [value, cell] = frontier.top();
    frontier.pop();
    if (settled[static_cast<std::size_t>(cell)] ||
        value != plan.values[static_cast<std::size_t>(cell)])
      continue;
    settled[static_cast<std::size_t>(cell)] = 1;
    settled_order.push_back(cell);
    for (int k = reversed.index[static_cast<std::size_t>(cell)];
         k < reversed.index[static_cast<std::size_t>(cell) + 1]; ++k) {
      const auto [from, action] = reversed.from[static_cast<std::size_t>(k)];
      // r + V(s'), the very sum value iteration forms.
      const double candidate = world.transition(from, action).reward + value;
      if (candidate > plan.values[static_cast<std::size_t>(from)]) {
        plan.values[static_cast<std::size_t>(from)] = candidate;
        frontier.push({candidate, from});
      }
    }
  }
  plan.policy = tiedCoveredPolicy(world, plan.values, settled_order);
  plan.converged = true;
  if (plan.values[static_cast<std::size_t>(world.startCell())] == kUnreached) return std::nullopt;
  if (stepsFromStart(world, plan.policy) <= world.maxSteps()) return plan;
  return std::nullopt;  // the step limit binds: value iteration's optimum differs
}

template <class World>
OptimalPlan exactOptimum(const World& world, double gamma) {
  if (auto plan = shortestPath(world, gamma)) return std::move(*plan);
  return solveOptimal(world, gamma);
}

}  // namespace

std::optional<OptimalPlan> solveShortestPath(const GridWorld& world, double gamma) {
  return shortestPath(world, gamma);
}
std::optional<OptimalPlan> solveShortestPath(const LegMdp& mdp, double gamma) {
  return shortestPath(mdp, gamma);
}
OptimalPlan solveExactOptimum(const GridWorld& world, double gamma) {
  return exactOptimum(world, gamma);
}
OptimalPlan solveExactOptimum(const LegMdp& mdp, double gamma) {
  return exactOptimum(mdp, gamma);
}

}  // namespace skyroute
