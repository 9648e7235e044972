#include "planner/optimal_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyroute {
namespace {

template <class World>
double actionValue(const World& world, const std::vector<double>& v, int cell, int action,
                   double gamma) {
  const Transition& t = world.transition(cell, action);
  return t.reaches_goal ? t.reward : t.reward + gamma * v[static_cast<std::size_t>(t.next)];
}

template <class World>
OptimalPlan iterateValues(const World& world, double gamma) {
  const int cells = world.stateCount();
  const int actions = world.actionCount();
  OptimalPlan plan;
  plan.values.assign(static_cast<std::size_t>(cells), 0.0);
  std::vector<double> next(plan.values.size(), 0.0);

  for (plan.sweeps = 0; plan.sweeps < world.maxSteps();) {
    double change = 0.0;
    for (int cell = 0; cell < cells; ++cell) {
      double best = -std::numeric_limits<double>::infinity();
      if (!world.isGoal(cell) && !world.isNoFly(cell)) {
        for (int a = 0; a < actions; ++a)
          best = std::max(best, actionValue(world, plan.values, cell, a, gamma));
      } else {
        best = 0.0;  // terminal, or never entered
      }
      change = std::max(change, std::fabs(best - plan.values[static_cast<std::size_t>(cell)]));
      next[static_cast<std::size_t>(cell)] = best;
    }
    plan.values.swap(next);
    ++plan.sweeps;
    if (change <= 1e-12) {
      plan.converged = true;
      break;
    }
  }

  plan.policy.assign(static_cast<std::size_t>(cells), 0);
  for (int cell = 0; cell < cells; ++cell) {
    int best = 0;
    for (int a = 1; a < actions; ++a) {
      if (actionValue(world, plan.values, cell, a, gamma) >
          actionValue(world, plan.values, cell, best, gamma))
        best = a;
    }
    plan.policy[static_cast<std::size_t>(cell)] = best;
  }
  return plan;
}

}  // namespace

OptimalPlan solveOptimal(const GridWorld& world, double gamma) {
  return iterateValues(world, gamma);
}
OptimalPlan solveOptimal(const LegMdp& mdp, double gamma) {
  return iterateValues(mdp, gamma);
}

}  // namespace skyroute
