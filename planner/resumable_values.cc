#include "planner/resumable_values.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>

namespace skyroute {
namespace {

constexpr double kUnreached = -std::numeric_limits<double>::infinity();

}  // namespace

ResumableValues::ResumableValues(const GridWorld& world)
    : world_(world),
      reversed_(reverseMoves(
          world, [&](int s) { return !world.isNoFly(s); },
          [](const Transition&) { return true; })) {
  // Every move but those into the destination (out of it too: a later mission flies
  // them), checked once; aim() checks the moves into a former destination, the only
  // others whose reward a retarget changes.
  for (int s = 0; s < world.stateCount() && shortest_; ++s)
    if (!world.isGoal(s)) shortest_ = movesIntoCostNothingPositive(s);
  reward_.resize(reversed_.from.size());
  for (int s = 0; s < world.stateCount(); ++s) refreshRewardsInto(s);
}

void ResumableValues::refreshRewardsInto(int state) {
  const std::size_t row = static_cast<std::size_t>(state);
  for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
    const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
    const Transition& t = world_.transition(from, action);
    reward_[static_cast<std::size_t>(k)] = t.reward;
    if (!t.reaches_goal) least_cost_ = std::min(least_cost_, std::max(0.0, -t.reward));
  }
}

bool ResumableValues::movesIntoCostNothingPositive(int state) const {
  const std::size_t row = static_cast<std::size_t>(state);
  for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
    const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
    const Transition& t = world_.transition(from, action);
    if (!t.reaches_goal && t.reward > 0.0) return false;
  }
  return true;
}

bool ResumableValues::aim() {
  const int cells = world_.stateCount();
  const int plane = world_.grid().cellCount();
  if (goal_ >= 0) {
    for (int s = goal_; s < cells; s += plane) {
      refreshRewardsInto(s);  // moves into the former destination are moves again
      if (shortest_ && !world_.isGoal(s)) shortest_ = movesIntoCostNothingPositive(s);
    }
  }
  for (int s = 0; s < cells; ++s) {
    if (world_.isGoal(s)) {
      goal_ = s % plane;
      break;
    }
  }
  for (int s = goal_; s < cells; s += plane) refreshRewardsInto(s);
  if (!shortest_) return false;
  values_.assign(static_cast<std::size_t>(cells), kUnreached);
  settled_.assign(static_cast<std::size_t>(cells), 0);
  settled_count_ = 0;
  frontier_.clear();
  const Cell take_off = world_.grid().cellAt(world_.startCell() % plane);
  take_off_x_ = take_off.x;
  take_off_y_ = take_off.y;
  // The destination is 0, a no-fly cell is never entered (0, as value iteration has it),
  // a state with a move into the destination starts at its best such move's reward.
  for (int s = goal_; s < cells; s += plane) {
    values_[static_cast<std::size_t>(s)] = 0.0;
    settled_[static_cast<std::size_t>(s)] = 1;
  }
  for (int s = goal_; s < cells; s += plane) {
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
      const Transition& t = world_.transition(from, action);
      if (world_.isGoal(from) || !t.reaches_goal) continue;
      double& v = values_[static_cast<std::size_t>(from)];
      if (t.reward > v) v = t.reward;
    }
  }
  for (int s = goal_; s < cells; s += plane) {
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      const int from = reversed_.from[static_cast<std::size_t>(k)].first;
      if (!world_.isGoal(from)) push(values_[static_cast<std::size_t>(from)], from);
    }
  }
  return true;
}

double ResumableValues::costFromTakeOffAtLeast(int state) const {
  const Cell c = world_.grid().cellAt(state % world_.grid().cellCount());
  const double step = std::isfinite(least_cost_) ? least_cost_ : 0.0;
  return step * std::max(std::abs(c.x - take_off_x_), std::abs(c.y - take_off_y_));
}

void ResumableValues::push(double value, int state) {
  frontier_.emplace_back(value - costFromTakeOffAtLeast(state), value, state);
  std::push_heap(frontier_.begin(), frontier_.end());
}

void ResumableValues::settleUntil(int state) {
  while (!settled_[static_cast<std::size_t>(state)] && !frontier_.empty()) {
    std::pop_heap(frontier_.begin(), frontier_.end());
    const auto [priority, value, cell] = frontier_.back();
    frontier_.pop_back();
    const std::size_t c = static_cast<std::size_t>(cell);
    if (settled_[c] || value != values_[c]) continue;
    settled_[c] = 1;
    ++settled_count_;
    for (int k = reversed_.index[c]; k < reversed_.index[c + 1]; ++k) {
      const int from = reversed_.from[static_cast<std::size_t>(k)].first;
      // Settled already (the destination's states among them: their own moves lead
      // nowhere): no move can raise its value, with every move costing.
      if (settled_[static_cast<std::size_t>(from)]) continue;
      // r + V(s'), the very sum value iteration forms.
      const double candidate = reward_[static_cast<std::size_t>(k)] + value;
      double& v = values_[static_cast<std::size_t>(from)];
      if (candidate > v) {
        v = candidate;
        push(candidate, from);
      }
    }
  }
}

double ResumableValues::value(int state) {
  if (world_.isNoFly(state)) return 0.0;
  settleUntil(state);
  return values_[static_cast<std::size_t>(state)];
}

}  // namespace skyroute
