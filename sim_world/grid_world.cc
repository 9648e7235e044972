#include "sim_world/grid_world.h"

#include <string>

#include "common/disc_index.h"

namespace skyroute {

GridWorld::GridWorld(const Scenario& scenario, const RadioMap& radio)
    : radio_(radio),
      grid_(scenario.grid),
      action_count_(skyroute::actionCount(scenario.actions)),
      start_(scenario.grid.index(scenario.start)),
      goal_(scenario.grid.index(scenario.goal)),
      max_steps_(scenario.max_steps),
      speed_mps_(scenario.speed_mps),
      rewards_(scenario.rewards),
      model_(nullptr) {
  if (radio.grid.cellCount() != grid_.cellCount()) {
    throw std::invalid_argument("GridWorld: the radio map is for another grid");
  }
  auto model = std::make_shared<Model>();
  model->no_fly.assign(static_cast<std::size_t>(grid_.cellCount()), 0);
  for (Cell c : scenario.no_fly) model->no_fly[static_cast<std::size_t>(grid_.index(c))] = 1;
  const auto blocked = [&](int cell) { return model->no_fly[static_cast<std::size_t>(cell)] != 0; };

  model->table.resize(static_cast<std::size_t>(grid_.cellCount() * action_count_));
  const DiscIndex zone(radio.reliable_zone, grid_.cellSize(), {0.0, 0.0},
                       {grid_.cols() * grid_.cellSize(), grid_.rows() * grid_.cellSize()});
  for (int cell = 0; cell < grid_.cellCount(); ++cell) {
    const Cell from = grid_.cellAt(cell);
    for (int a = 0; a < action_count_; ++a) {
      const Move& move = kMoves[static_cast<std::size_t>(a)];
      const Cell to{from.x + move.dx, from.y + move.dy};
      Transition& t = model->table[static_cast<std::size_t>(cell * action_count_ + a)];
      if (!grid_.contains(to) || blocked(grid_.index(to))) {
        t = {cell, 0.0, 0.0, 0.0, 0.0, false, true};
        t.reward = reward(t, false);
        continue;
      }
      t.next = grid_.index(to);
      t.length_cells = move.length_cells;
      t.length_m = move.length_cells * grid_.cellSize();
      t.reliable_length_m = zone.lengthInside(grid_.center(from), grid_.center(to));
      t.reaches_goal = t.next == goal_;
      t.reward = reward(t, radio.isReliable(t.next));
    }
  }
  model_ = std::move(model);
}

Observation GridWorld::observe(int cell, int heading, double speed_mps,
                               const CellLink& link) const {
  Observation o;
  o.cell = cell;
  o.position = grid_.cellAt(cell);
  o.heading = heading;
  o.speed_mps = speed_mps;
  o.reliable = link.reliable;
  o.serving_site = link.serving_site;
  o.links = link.links;
  o.link_count = link.link_count;
  return o;
}

Observation GridWorld::reset(std::uint64_t seed) {
  return observeReset(radio_.cellLink(beginReset(seed)));
}

int GridWorld::beginReset(std::uint64_t /*seed: the paper's world is deterministic*/) {
  cell_ = start_;
  heading_ = -1;
  pending_ = nullptr;
  done_ = false;
  stats_ = EpisodeStats{};
  return cell_;
}

Observation GridWorld::observeReset(const CellLink& link) {
  return observe(cell_, heading_, 0.0, link);
}

int GridWorld::propose(int action) {
  if (done_) throw std::logic_error("GridWorld::step after the episode ended; call reset");
  if (action < 0 || action >= action_count_) {
    throw std::out_of_range("GridWorld::step: action " + std::to_string(action) +
                            " is outside the action set");
  }
  pending_ = &transition(cell_, action);
  cell_ = pending_->next;
  if (!pending_->invalid) heading_ = action;
  return cell_;
}

StepResult GridWorld::complete(const CellLink& link) {
  if (!pending_) throw std::logic_error("GridWorld::complete without a proposed move");
  const Transition& t = *pending_;
  last_ = pending_;
  pending_ = nullptr;
  StepResult result;
  result.reward = reward(t, link.reliable);
  ++stats_.steps;
  stats_.episode_return += result.reward;
  stats_.length_m += t.length_m;
  stats_.reliable_length_m += t.reliable_length_m;
  stats_.reached_goal = t.reaches_goal;

  result.observation = observe(cell_, heading_, t.invalid ? 0.0 : speed_mps_, link);
  result.terminated = t.reaches_goal;
  result.truncated = !t.reaches_goal && stats_.steps >= max_steps_;
  result.invalid = t.invalid;
  done_ = result.terminated || result.truncated;
  return result;
}

}  // namespace skyroute
