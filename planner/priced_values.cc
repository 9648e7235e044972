#include "planner/priced_values.h"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace skyroute {

PricedValues::PricedValues(const GridWorld& world)
    : world_(world),
      reversed_(reverseMoves(
          world, [](int) { return true; }, [](const Transition&) { return true; })),
      reward_(reversed_.from.size()),
      seconds_(reversed_.from.size()) {
  for (int s = 0; s < world.stateCount(); ++s) refreshInto(s);
}

void PricedValues::refreshInto(int state) {
  const std::size_t row = static_cast<std::size_t>(state);
  for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
    const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
    const Transition& t = world_.transition(from, action);
    reward_[static_cast<std::size_t>(k)] = t.reward;
    seconds_[static_cast<std::size_t>(k)] = world_.flightSeconds(t);
  }
}

std::vector<double> PricedValues::solve(const std::vector<double>& rates, double landing_s) {
  const int states = world_.stateCount(), plane = world_.grid().cellCount();
  if (goal_ >= 0)
    for (int s = goal_; s < states; s += plane) refreshInto(s);
  for (int s = 0; s < states; ++s) {
    if (world_.isGoal(s)) {
      goal_ = s % plane;
      break;
    }
  }
  if (goal_ >= 0)
    for (int s = goal_; s < states; s += plane) refreshInto(s);
  const auto rate = [&](int s) { return rates[static_cast<std::size_t>(s)]; };
  std::vector<double> cost(static_cast<std::size_t>(states),
                           std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int s = 0; s < states; ++s)
    if (world_.isGoal(s)) open.push({cost[static_cast<std::size_t>(s)] = landing_s * rate(s), s});
  while (!open.empty()) {
    const auto [c, s] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(s)]) continue;
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      const std::size_t move = static_cast<std::size_t>(k);
      const int from = reversed_.from[move].first;
      if (world_.isGoal(from)) continue;
      const double edge = -reward_[move] + 0.5 * seconds_[move] * (rate(from) + rate(s));
      if (c + edge >= cost[static_cast<std::size_t>(from)]) continue;
      open.push({cost[static_cast<std::size_t>(from)] = c + edge, from});
    }
  }
  std::vector<double> values(cost.size());
  for (std::size_t s = 0; s < cost.size(); ++s) values[s] = -cost[s];
  return values;
}

}  // namespace skyroute
