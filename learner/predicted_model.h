// What a model-based learner predicts of a move it has not tried (learning.model:
// predicted), the tabular form of SNARM's simulated flights through a learned radio map
// (Zeng, Xu, Jin & Zhang, IEEE TWC 2021). What it uses is what the UAV knows of itself
// and of its mission: the grid, its moves and altitude layers, the destination and the
// reward table; it never reads the world's transition table or radio map.
//   - Where a move leads: the move itself; off the grid it is refused (the UAV stays and
//     pays `invalid`). No-fly cells are not known until a move into one is tried.
//   - Whether the next cell is reliable: the radio estimate, what the nearest cell
//     measured so far in the same layer observed (the nearest-measured-neighbour rule;
//     the nearest by squared distance in cells, reached by a wavefront from each new
//     measurement through the cells it takes over; unreliable before any measurement).
// A tried move's own outcome always overrides the prediction (LearnedModel).
#pragma once

#include <cstdint>
#include <vector>

#include "common/actions.h"
#include "common/scenario.h"
#include "learner/learned_model.h"

namespace skyroute {

class RadioEstimate {
 public:
  RadioEstimate(const Grid& grid, int layers);

  // Records that state `state` (layer * cells + cell) was observed (un)reliable; adds
  // to `flipped` every state whose predicted reliability changed. A state is measured
  // once (the world is deterministic).
  void measure(int state, bool reliable, std::vector<int>& flipped);
  bool predictedReliable(int state) const {
    return reliable_[static_cast<std::size_t>(state)] != 0;
  }
  bool measured(int state) const { return distance_[static_cast<std::size_t>(state)] == 0; }
  std::uint64_t memoryBytes() const;

 private:
  Grid grid_;
  std::vector<std::int64_t> distance_;  // squared distance in cells to the nearest measured
  std::vector<char> reliable_;
  std::vector<int> frontier_;  // scratch of measure()
};

class PredictedModel {
 public:
  explicit PredictedModel(const Scenario& scenario);

  // The predicted outcome of (state, action), on the scenario's own rewards.
  LearnedModel::Outcome predict(int state, int action) const;
  // Appends every (state, action) pair, as LearnedModel::pair numbers it, whose
  // predicted move leads into `state` (refused moves lead back into their own state);
  // none from over the destination, where no move is made.
  void predecessors(int state, std::vector<int>& pairs) const;

  // The destination in every layer.
  std::vector<int> goalStates() const;

  RadioEstimate& radio() { return radio_; }
  const RadioEstimate& radio() const { return radio_; }
  int actions() const { return actions_; }

 private:
  Grid grid_;
  ActionSet set_;
  int actions_;
  int layers_;
  std::vector<double> altitudes_m_;
  RewardTable rewards_;
  int goal_;
  RadioEstimate radio_;
};

}  // namespace skyroute
