#include "planner/priced_values.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <utility>

namespace skyroute {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

}  // namespace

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

void PricedValues::aim(Rate rate, double landing_s) {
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
  rate_ = std::move(rate);
  // The moves the search relaxes: neither into nor out of the destination.
  heuristic_holds_ = true;
  least_cost_ = kUnreached;
  for (int s = 0; s < states; ++s) {
    if (world_.isGoal(s)) continue;
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      if (world_.isGoal(reversed_.from[static_cast<std::size_t>(k)].first)) continue;
      const double reward = reward_[static_cast<std::size_t>(k)];
      heuristic_holds_ = heuristic_holds_ && reward <= 0.0;
      least_cost_ = std::min(least_cost_, -reward);
    }
  }
  if (!heuristic_holds_ || least_cost_ == kUnreached) least_cost_ = 0.0;
  const Cell take_off = world_.grid().cellAt(world_.startCell() % plane);
  take_off_x_ = take_off.x;
  take_off_y_ = take_off.y;
  cost_.assign(static_cast<std::size_t>(states), kUnreached);
  settled_.assign(static_cast<std::size_t>(states), 0);
  settled_count_ = 0;
  frontier_.clear();
  // The destination's states settled at their landing; each state with a move into the
  // destination starts at its cheapest such move.
  for (int s = goal_; goal_ >= 0 && s < states; s += plane) {
    cost_[static_cast<std::size_t>(s)] = landing_s * rate_(s);
    settled_[static_cast<std::size_t>(s)] = 1;
  }
  for (int s = goal_; goal_ >= 0 && s < states; s += plane)
    settle(s, cost_[static_cast<std::size_t>(s)]);
  if (heuristic_holds_) return;
  // Label correction over every state: a move may lower a settled state's cost.
  while (!frontier_.empty()) {
    const auto [estimate, cost, cell] = pop();
    if (cost > cost_[static_cast<std::size_t>(cell)]) continue;
    settle(cell, cost);
  }
  settled_.assign(static_cast<std::size_t>(states), 1);
}

double PricedValues::estimate(double cost, int state) const {
  const Cell c = world_.grid().cellAt(state % world_.grid().cellCount());
  return cost + least_cost_ * std::max(std::abs(c.x - take_off_x_), std::abs(c.y - take_off_y_));
}

void PricedValues::push(double cost, int state) {
  frontier_.emplace_back(estimate(cost, state), cost, state);
  std::push_heap(frontier_.begin(), frontier_.end(), std::greater<>());
}

std::tuple<double, double, int> PricedValues::pop() {
  std::pop_heap(frontier_.begin(), frontier_.end(), std::greater<>());
  const std::tuple<double, double, int> cheapest = frontier_.back();
  frontier_.pop_back();
  return cheapest;
}

// Relaxes the moves into `cell` at its cost (those out of the destination aside).
void PricedValues::settle(int cell, double cost) {
  const std::size_t row = static_cast<std::size_t>(cell);
  for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
    const std::size_t move = static_cast<std::size_t>(k);
    const int from = reversed_.from[move].first;
    if (world_.isGoal(from) || (heuristic_holds_ && settled_[static_cast<std::size_t>(from)]))
      continue;
    const double edge = -reward_[move] + 0.5 * seconds_[move] * (rate_(from) + rate_(cell));
    double& known = cost_[static_cast<std::size_t>(from)];
    if (cost + edge >= known) continue;
    known = cost + edge;
    push(known, from);
  }
}

void PricedValues::settleUntil(int state) {
  while (!settled_[static_cast<std::size_t>(state)] && !frontier_.empty()) {
    const auto [estimate, cost, cell] = pop();
    const std::size_t c = static_cast<std::size_t>(cell);
    if (settled_[c] || cost != cost_[c]) continue;
    settled_[c] = 1;
    ++settled_count_;
    settle(cell, cost);
  }
}

double PricedValues::value(int state) {
  settleUntil(state);
  return -cost_[static_cast<std::size_t>(state)];
}

}  // namespace skyroute
