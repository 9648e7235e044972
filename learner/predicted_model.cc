#include "learner/predicted_model.h"

#include <limits>

#include "sim_world/grid_world.h"

namespace skyroute {

RadioEstimate::RadioEstimate(const Grid& grid, int layers)
    : grid_(grid),
      distance_(static_cast<std::size_t>(grid.cellCount()) * static_cast<std::size_t>(layers),
                std::numeric_limits<std::int64_t>::max()),
      reliable_(distance_.size(), 0) {}

void RadioEstimate::measure(int state, bool reliable, std::vector<int>& flipped) {
  if (measured(state)) return;
  const int cells = grid_.cellCount(), layer_start = state - state % cells;
  const Cell source = grid_.cellAt(state % cells);
  const auto take = [&](int s, std::int64_t d) {
    distance_[static_cast<std::size_t>(s)] = d;
    if ((reliable_[static_cast<std::size_t>(s)] != 0) != reliable) {
      reliable_[static_cast<std::size_t>(s)] = reliable ? 1 : 0;
      flipped.push_back(s);
    }
  };
  take(state, 0);
  frontier_.assign(1, state);
  // Breadth first through the cells this measurement is now the nearest of.
  for (std::size_t i = 0; i < frontier_.size(); ++i) {
    const Cell at = grid_.cellAt(frontier_[i] % cells);
    for (const Move& move : kMoves) {
      const Cell next{at.x + move.dx, at.y + move.dy};
      if (!grid_.contains(next)) continue;
      const std::int64_t dx = next.x - source.x, dy = next.y - source.y;
      const int s = layer_start + grid_.index(next);
      if (dx * dx + dy * dy >= distance_[static_cast<std::size_t>(s)]) continue;
      take(s, dx * dx + dy * dy);
      frontier_.push_back(s);
    }
  }
}

std::uint64_t RadioEstimate::memoryBytes() const {
  return distance_.capacity() * sizeof(std::int64_t) + reliable_.capacity() +
         frontier_.capacity() * sizeof(int);
}

PredictedModel::PredictedModel(const Scenario& scenario)
    : grid_(scenario.grid),
      set_(scenario.actions),
      actions_(actionCount(scenario.actions)),
      layers_(static_cast<int>(scenario.altitudes_m.size())),
      altitudes_m_(scenario.altitudes_m),
      rewards_(scenario.rewards),
      goal_(scenario.grid.index(scenario.goal)),
      radio_(scenario.grid, layers_) {}

LearnedModel::Outcome PredictedModel::predict(int state, int action) const {
  const int cells = grid_.cellCount(), layer = state / cells;
  Transition t;
  t.next = state;
  t.invalid = true;
  const Vertical vertical = verticalMove(set_, action);
  if (vertical != Vertical::kNone) {
    const int to = layer + static_cast<int>(vertical);
    if (to >= 0 && to < layers_) {
      t = Transition{};
      t.next = state + static_cast<int>(vertical) * cells;
      t.climb = static_cast<signed char>(vertical);
      t.length_m = std::abs(altitudes_m_[static_cast<std::size_t>(to)] -
                            altitudes_m_[static_cast<std::size_t>(layer)]);
    }
  } else {
    const Move& move = kMoves[static_cast<std::size_t>(action)];
    const Cell from = grid_.cellAt(state % cells), to{from.x + move.dx, from.y + move.dy};
    if (grid_.contains(to)) {
      t = Transition{};
      t.next = layer * cells + grid_.index(to);
      t.length_cells = move.length_cells;
      t.reaches_goal = grid_.index(to) == goal_;
    }
  }
  return {moveReward(rewards_, t, radio_.predictedReliable(t.next)), t.next, t.reaches_goal};
}

std::vector<int> PredictedModel::goalStates() const {
  std::vector<int> states;
  for (int layer = 0; layer < layers_; ++layer) states.push_back(layer * grid_.cellCount() + goal_);
  return states;
}

void PredictedModel::predecessors(int state, std::vector<int>& pairs) const {
  const int cells = grid_.cellCount(), layer = state / cells;
  const Cell at = grid_.cellAt(state % cells);
  // No move starts over the destination: the flight ends there.
  const auto add = [&](int from_state, int action) {
    if (from_state % cells != goal_) pairs.push_back(from_state * actions_ + action);
  };
  for (int action = 0; action < actions_; ++action) {
    const Vertical vertical = verticalMove(set_, action);
    if (vertical != Vertical::kNone) {
      const int from = layer - static_cast<int>(vertical);  // the layer it came from
      if (from >= 0 && from < layers_) add(state - static_cast<int>(vertical) * cells, action);
      const int to = layer + static_cast<int>(vertical);
      if (to < 0 || to >= layers_) add(state, action);  // refused
      continue;
    }
    const Move& move = kMoves[static_cast<std::size_t>(action)];
    const Cell from{at.x - move.dx, at.y - move.dy};
    if (grid_.contains(from)) add(layer * cells + grid_.index(from), action);
    if (!grid_.contains({at.x + move.dx, at.y + move.dy})) add(state, action);
  }
}

}  // namespace skyroute
