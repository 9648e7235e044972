#include "planner/fleet_cbs.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <queue>
#include <set>
#include <tuple>

#include "planner/shortest_path.h"
#include "planner/space_time_search.h"

namespace skyroute {
namespace {

// A forbidden motion: from, to, and its start in milliseconds (every UAV's times are
// sums of its own move times, so a motion is named exactly by them).
using MotionKey = std::tuple<int, int, long long>;
MotionKey keyOf(const MotionStep& step) {
  return {step.from, step.to, std::llround(step.t0 * 1000.0)};
}

class ForbiddenMotions : public Airspace {
 public:
  explicit ForbiddenMotions(const std::set<MotionKey>& keys) : keys_(keys) {}
  bool blocked(const MotionStep& step, const Motion&) const override {
    return keys_.count(keyOf(step)) > 0;
  }

 private:
  const std::set<MotionKey>& keys_;
};

// One UAV's own world, as the low level plans it.
struct Agent {
  Agent(const Scenario& scenario, const Mission& m, const GridWorld& base)
      : mission(m),
        s(missionScenario(scenario, m)),
        world(missionWorld(base, m)),
        values(solveExactOptimum(world, 1.0).values) {}
  Mission mission;
  Scenario s;
  GridWorld world;
  std::vector<double> values;
};

struct Conflict {
  int a = -1, b = -1;
  MotionStep step_a, step_b;
};

struct TreeNode {
  std::vector<std::shared_ptr<const TimedRoute>> routes;
  std::vector<std::set<MotionKey>> forbidden;  // per UAV
  double cost = 0.0;
  int conflicting_pairs = 0;
  Conflict first;  // the earliest conflict, when conflicting_pairs > 0
};

class ConflictBasedSearch {
 public:
  ConflictBasedSearch(const Scenario& scenario, const RadioMap& radio, const CbsLimits& limits)
      : scenario_(scenario), radio_(radio), limits_(limits) {
    if (scenario.fleet.missions.empty()) return;
    const GridWorld base(missionScenario(scenario, scenario.fleet.missions.front()), radio);
    for (const Mission& m : scenario.fleet.missions)
      agents_.push_back(std::make_unique<Agent>(scenario, m, base));
  }

  FleetPlan run() {
    FleetPlan plan;
    plan.algorithm = kFleetCbsName;
    try {
      incumbent_ = planFleetPrioritised(scenario_, radio_).routes;
      incumbent_cost_ = summed(incumbent_);
    } catch (const InputError&) {
      incumbent_cost_ = std::numeric_limits<double>::infinity();  // none: search for one
    }
    TreeNode root;
    root.forbidden.resize(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i)
      root.routes.push_back(replan(i, root.forbidden[i]));
    finish(root);
    const auto started = std::chrono::steady_clock::now();
    push(std::move(root));
    while (!open_.empty()) {
      const TreeNode node = pop();
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (node.cost >= incumbent_cost_) return done(plan, incumbent_cost_, "proven optimal");
      if (node.conflicting_pairs == 0) {
        store(node);
        return done(plan, node.cost, "proven optimal");
      }
      if (nodes_ >= limits_.max_nodes || elapsed >= limits_.time_limit_s) {
        if (incumbent_.empty())
          throw InputError("fleet_cbs: found no conflict-free plan within its limits");
        char why[160];
        std::snprintf(why, sizeof why, "stopped at %lld nodes after %.1f s", nodes_, elapsed);
        return done(plan, node.cost, why);
      }
      split(node);
    }
    if (incumbent_.empty()) throw InputError("fleet_cbs: the fleet has no conflict-free plan");
    return done(plan, incumbent_cost_, "proven optimal");
  }

 private:
  std::shared_ptr<const TimedRoute> replan(std::size_t i, const std::set<MotionKey>& forbidden) {
    const Agent& a = *agents_[i];
    return std::make_shared<const TimedRoute>(planInSpaceTime(
        a.s, a.world, radio_, a.values, a.mission, ForbiddenMotions(forbidden), expansions_));
  }

  static double summed(const std::vector<TimedRoute>& routes) {
    double cost = 0.0;
    for (const TimedRoute& r : routes) cost += r.cost;
    return cost;
  }

  // The node's cost and its earliest conflict.
  void finish(TreeNode& node) const {
    node.cost = 0.0;
    std::vector<std::vector<Motion>> motions;
    std::vector<std::vector<MotionStep>> steps;
    for (const auto& r : node.routes) {
      node.cost += r->arrived ? r->cost : std::numeric_limits<double>::infinity();
      motions.push_back(motionsOf(*r, scenario_));
      steps.push_back(motionStepsOf(*r, scenario_));
    }
    node.conflicting_pairs = 0;
    double earliest = std::numeric_limits<double>::infinity();
    const FleetSpec& f = scenario_.fleet;
    for (std::size_t i = 0; i < motions.size(); ++i) {
      for (std::size_t j = i + 1; j < motions.size(); ++j) {
        bool pair = false;
        for (std::size_t x = 0; x < motions[i].size(); ++x) {
          for (std::size_t y = 0; y < motions[j].size(); ++y) {
            const Motion& a = motions[i][x];
            const Motion& b = motions[j][y];
            if (b.t0 > a.t1) break;
            if (closestDistance(a, b, f.vertical_separation_m) >= f.separation_m) continue;
            pair = true;
            const double start = std::max(a.t0, b.t0);
            if (start < earliest) {
              earliest = start;
              node.first = {static_cast<int>(i), static_cast<int>(j), steps[i][x], steps[j][y]};
            }
          }
        }
        node.conflicting_pairs += pair;
      }
    }
  }

  void split(const TreeNode& node) {
    for (const auto& [agent, step] : {std::make_pair(node.first.a, node.first.step_a),
                                      std::make_pair(node.first.b, node.first.step_b)}) {
      TreeNode child = node;
      const std::size_t i = static_cast<std::size_t>(agent);
      child.forbidden[i].insert(keyOf(step));
      child.routes[i] = replan(i, child.forbidden[i]);
      if (!child.routes[i]->arrived) continue;  // no route left to this UAV
      finish(child);
      if (child.conflicting_pairs == 0 && child.cost < incumbent_cost_) store(child);
      push(std::move(child));
    }
  }

  void store(const TreeNode& node) {
    incumbent_.clear();
    for (const auto& r : node.routes) incumbent_.push_back(*r);
    incumbent_cost_ = node.cost;
  }

  void push(TreeNode node) {
    ++nodes_;
    const std::size_t index = tree_.size();
    open_.push({node.cost, node.conflicting_pairs, index});
    tree_.push_back(std::make_unique<TreeNode>(std::move(node)));
  }
  TreeNode pop() {
    const std::size_t index = std::get<2>(open_.top());
    open_.pop();
    TreeNode node = std::move(*tree_[index]);
    tree_[index].reset();
    return node;
  }

  FleetPlan done(FleetPlan& plan, double lower_bound, const std::string& why) {
    plan.routes = incumbent_;
    plan.proven_optimal = why == "proven optimal";
    plan.lower_bound = std::min(lower_bound, incumbent_cost_);
    plan.search_nodes = nodes_;
    plan.expansions = expansions_;
    plan.note = why;
    return plan;
  }

  const Scenario& scenario_;
  const RadioMap& radio_;
  const CbsLimits limits_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<TimedRoute> incumbent_;
  double incumbent_cost_ = 0.0;
  long long nodes_ = 0, expansions_ = 0;
  std::vector<std::unique_ptr<TreeNode>> tree_;
  using Entry = std::tuple<double, int, std::size_t>;  // cost, conflicting pairs, order
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

}  // namespace

FleetPlan planFleetCbs(const Scenario& scenario, const RadioMap& radio, const CbsLimits& limits) {
  return ConflictBasedSearch(scenario, radio, limits).run();
}

}  // namespace skyroute
