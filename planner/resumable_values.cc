#include "planner/resumable_values.h"

#include <cstddef>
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
  if (goal_ >= 0) {
    for (int s = goal_; s < cells && shortest_; s += world_.grid().cellCount())
      if (!world_.isGoal(s)) shortest_ = movesIntoCostNothingPositive(s);
  }
  for (int s = 0; s < cells; ++s) {
    if (world_.isGoal(s)) {
      goal_ = s % world_.grid().cellCount();
      break;
    }
  }
  if (!shortest_) return false;
  values_.assign(static_cast<std::size_t>(cells), kUnreached);
  settled_.assign(static_cast<std::size_t>(cells), 0);
  settled_count_ = 0;
  frontier_ = {};
  // The destination is 0, a no-fly cell is never entered (0, as value iteration has it),
  // a state with a move into the destination starts at its best such move's reward.
  for (int s = goal_; s < cells; s += world_.grid().cellCount()) {
    values_[static_cast<std::size_t>(s)] = 0.0;
    settled_[static_cast<std::size_t>(s)] = 1;
  }
  for (int s = goal_; s < cells; s += world_.grid().cellCount()) {
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
      const Transition& t = world_.transition(from, action);
      if (world_.isGoal(from) || !t.reaches_goal) continue;
      double& v = values_[static_cast<std::size_t>(from)];
      if (t.reward > v) v = t.reward;
    }
  }
  for (int s = goal_; s < cells; s += world_.grid().cellCount()) {
    const std::size_t row = static_cast<std::size_t>(s);
    for (int k = reversed_.index[row]; k < reversed_.index[row + 1]; ++k) {
      const int from = reversed_.from[static_cast<std::size_t>(k)].first;
      if (!world_.isGoal(from)) frontier_.push({values_[static_cast<std::size_t>(from)], from});
    }
  }
  return true;
}

void ResumableValues::settleUntil(int state) {
  while (!settled_[static_cast<std::size_t>(state)] && !frontier_.empty()) {
    const auto [value, cell] = frontier_.top();
    frontier_.pop();
    const std::size_t c = static_cast<std::size_t>(cell);
    if (settled_[c] || value != values_[c]) continue;
    settled_[c] = 1;
    ++settled_count_;
    for (int k = reversed_.index[c]; k < reversed_.index[c + 1]; ++k) {
      const auto [from, action] = reversed_.from[static_cast<std::size_t>(k)];
      if (world_.isGoal(from)) continue;  // the destination's own moves lead nowhere
      // r + V(s'), the very sum value iteration forms.
      const double candidate = world_.transition(from, action).reward + value;
      double& v = values_[static_cast<std::size_t>(from)];
      if (candidate > v) {
        v = candidate;
        frontier_.push({candidate, from});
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
