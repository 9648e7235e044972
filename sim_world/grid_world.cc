#include "sim_world/grid_world.h"

#include <string>

#include "common/disc_index.h"
#include "common/state_moves.h"
#include "sim_world/flight_energy.h"

namespace skyroute {

GridWorld::GridWorld(const Scenario& scenario, const RadioMap& radio)
    : radio_(radio),
      grid_(scenario.grid),
      actions_(scenario.actions),
      action_count_(skyroute::actionCount(scenario.actions)),
      layers_(static_cast<int>(scenario.altitudes_m.size())),
      start_(scenario.start_layer * scenario.grid.cellCount() +
             scenario.grid.index(scenario.start)),
      goal_(scenario.grid.index(scenario.goal)),
      goal_cell_(scenario.grid.cellAt(goal_)),
      max_steps_(scenario.max_steps),
      speed_mps_(scenario.speed_mps),
      climb_mps_(scenario.vehicle.climb_mps),
      descent_mps_(scenario.vehicle.descent_mps),
      rewards_(scenario.rewards),
      model_(nullptr) {
  if (radio.grid.cellCount() != grid_.cellCount() || radio.layers != layers_) {
    throw std::invalid_argument("GridWorld: the radio map is for another grid");
  }
  auto model = std::make_shared<Model>();
  model->no_fly = noFlyStates(scenario);
  const FlightEnergy energy(scenario);
  model->table.resize(static_cast<std::size_t>(stateCount()) *
                      static_cast<std::size_t>(action_count_));
  for (int layer = 0; layer < layers_; ++layer) {
    const DiscIndex zone(radio.zoneOf(layer), grid_.cellSize(), {0.0, 0.0},
                         {grid_.cols() * grid_.cellSize(), grid_.rows() * grid_.cellSize()});
    const double climb_m =
        layer + 1 < layers_ ? scenario.altitudes_m[layer + 1] - scenario.altitudes_m[layer] : 0.0;
    const double descent_m =
        layer > 0 ? scenario.altitudes_m[layer] - scenario.altitudes_m[layer - 1] : 0.0;
    for (int cell = 0; cell < grid_.cellCount(); ++cell) {
      const int state = layer * grid_.cellCount() + cell;
      for (int a = 0; a < action_count_; ++a) {
        Transition& t = model->table[static_cast<std::size_t>(state) * action_count_ + a];
        const Vertical vertical = verticalMove(actions_, a);
        if (vertical != Vertical::kNone) {
          const bool up = vertical == Vertical::kClimb;
          const double height_m = up ? climb_m : descent_m;
          t = verticalTransition(state, moveTarget(scenario, model->no_fly, state, a), up, height_m,
                                 energy);
          continue;
        }
        t = planarTransition(state, kMoves[static_cast<std::size_t>(a)],
                             moveTarget(scenario, model->no_fly, state, a), zone, energy);
      }
    }
  }
  if (!radio.legs.empty()) addLegs(radio.legs, *model);
  model_ = std::move(model);
  legs_ = model_->legs.empty() ? nullptr : model_->legs.data();
}

GridWorld GridWorld::forMission(Cell start, int start_layer, Cell goal) const {
  GridWorld world = *this;
  world.retarget(start, start_layer, goal);
  return world;
}

void GridWorld::retarget(Cell start, int start_layer, Cell goal) {
  if (legs_)
    throw std::logic_error("GridWorld::forMission: the mobility legs are a take-off's own");
  // Every Model is made non-const (make_shared<Model>), so the one this world alone
  // holds may be changed; one shared with copies is copied first.
  if (model_.use_count() > 1) model_ = std::make_shared<Model>(*model_);
  Model& model = const_cast<Model&>(*model_);
  const int old_goal = goal_;
  start_ = start_layer * grid_.cellCount() + grid_.index(start);
  goal_ = grid_.index(goal);
  goal_cell_ = grid_.cellAt(goal_);
  const int cells = grid_.cellCount();
  const int layers = stateCount() / cells;
  // A planar move goes one cell at most (common/actions.h), and a climb never reaches
  // the destination: the moves into a cell start in the 3 x 3 cells around it.
  for (const int target : {old_goal, goal_}) {
    const Cell centre = grid_.cellAt(target);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell from{centre.x + dx, centre.y + dy};
        if (!grid_.contains(from)) continue;
        for (int z = 0; z < layers; ++z) {
          const auto state = static_cast<std::size_t>(z * cells + grid_.index(from));
          for (int a = 0; a < action_count_; ++a) {
            Transition& t = model.table[state * static_cast<std::size_t>(action_count_) +
                                        static_cast<std::size_t>(a)];
            if (t.invalid || t.climb != 0) continue;
            const int to = t.next % cells;
            if (to != old_goal && to != goal_) continue;
            t.reaches_goal = to == goal_;
            t.reward = reward(t, radio_.cellLink(t.next));
          }
        }
      }
    }
  }
  pending_ = last_ = nullptr;
  done_ = true;
}

void GridWorld::addLegs(const MobilityLegs& legs, Model& model) const {
  checkLegs(legs, model);
  model.legs.reserve(legs.next.size());
  for (int e = 0; e < legs.entryCount(); ++e) {
    for (int a = 0; a < action_count_; ++a)
      model.legs.push_back({legs.next[legs.leg(e, a)], legs.reward(rewards_, e, a)});
  }
}

// The legs must be of this world: the same action set, the take-off first, and every
// leg's next entry over the state this world's move reaches.
void GridWorld::checkLegs(const MobilityLegs& legs, const Model& model) const {
  const auto entries = static_cast<std::size_t>(legs.entryCount());
  const auto fail = [](const std::string& why) {
    throw std::invalid_argument("GridWorld: the mobility legs are for another world: " + why);
  };
  if (legs.actions != action_count_) fail("another action set");
  if (legs.serving.size() != entries || legs.next.size() != entries * legs.actions ||
      legs.handovers.size() != legs.next.size() || legs.failures.size() != legs.next.size())
    fail("columns of different lengths");
  if (legs.state[0] != start_) fail("the first entry is not the take-off");
  for (std::size_t e = 0; e < entries; ++e) {
    const int state = legs.state[e];
    if (state < 0 || state >= stateCount()) fail("a state outside the grid");
    for (int a = 0; a < action_count_; ++a) {
      const int next = legs.next[legs.leg(static_cast<int>(e), a)];
      if (next < 0 || static_cast<std::size_t>(next) >= entries) fail("a next entry out of range");
      const int expected =
          isGoal(state) ? state
                        : model.table[static_cast<std::size_t>(state) * action_count_ + a].next;
      if (legs.state[static_cast<std::size_t>(next)] != expected)
        fail("entry " + std::to_string(e) + "'s move " + std::to_string(a) + " leads elsewhere");
    }
  }
}

Transition GridWorld::invalidTransition(int state) const {
  Transition t{state, 0.0, 0.0, 0.0, 0.0, false, true};
  t.reward = reward(t, CellLink{});
  return t;
}

Transition GridWorld::planarTransition(int state, const Move& move, int next, const DiscIndex& zone,
                                       const FlightEnergy& energy) const {
  if (next < 0) return invalidTransition(state);
  const int cells = grid_.cellCount();
  const Cell from = grid_.cellAt(state % cells), to = grid_.cellAt(next % cells);
  Transition t;
  t.next = next;
  t.length_cells = move.length_cells;
  t.length_m = move.length_cells * grid_.cellSize();
  t.reliable_length_m = zone.lengthInside(grid_.center(from), grid_.center(to));
  t.reaches_goal = grid_.index(to) == goal_;
  t.energy_j = static_cast<float>(energy.levelJoules(t.length_m));
  t.reward = reward(t, radio_.cellLink(t.next));
  return t;
}

Transition GridWorld::verticalTransition(int state, int next, bool up, double height_m,
                                         const FlightEnergy& energy) const {
  Transition t;
  if (next < 0 || height_m <= 0.0) return invalidTransition(state);
  t.next = next;
  t.length_m = height_m;
  t.climb = up ? 1 : -1;
  t.energy_j =
      static_cast<float>(up ? energy.climbJoules(height_m) : energy.descentJoules(height_m));
  // The share of the climb in the reliable zone: the mean of the two layers' flags at
  // the cell's centre (the trapezoid rule; the zone is known at the layers only).
  t.reliable_length_m =
      height_m * 0.5 *
      ((radio_.isReliable(state) ? 1.0 : 0.0) + (radio_.isReliable(next) ? 1.0 : 0.0));
  t.reward = reward(t, radio_.cellLink(next));
  return t;
}

void GridWorld::observe(int cell, int heading, double speed_mps, const CellLink& link,
                        Observation& o) const {
  o.cell = cell;
  o.mdp_state = entry_;
  // No division for the layer on a map of one layer.
  const int cells = grid_.cellCount();
  const int layer = cell < cells ? 0 : cell / cells;
  o.position = grid_.cellAt(cell - layer * cells);
  o.position.z = layer;
  o.goal = goal_cell_;
  o.heading = heading;
  o.speed_mps = speed_mps;
  o.reliable = link.reliable;
  o.serving_site = link.serving_site;
  o.links = link.links;
  o.link_count = link.link_count;
}

Observation GridWorld::reset(std::uint64_t seed) {
  return observeReset(radio_.cellLink(beginReset(seed)));
}

int GridWorld::beginReset(std::uint64_t /*seed: the paper's world is deterministic*/) {
  cell_ = start_;
  entry_ = legs_ ? 0 : start_;
  heading_ = -1;
  pending_ = nullptr;
  done_ = false;
  stats_ = EpisodeStats{};
  return cell_;
}

Observation GridWorld::observeReset(const CellLink& link) {
  Observation o;
  observe(cell_, heading_, 0.0, link, o);
  return o;
}

int GridWorld::propose(int action) {
  if (done_) throw std::logic_error("GridWorld::step after the episode ended; call reset");
  if (action < 0 || action >= action_count_) {
    throw std::out_of_range("GridWorld::step: action " + std::to_string(action) +
                            " is outside the action set");
  }
  pending_ = &transition(cell_, action);
  cell_ = pending_->next;
  if (legs_) {
    const LegStep& leg =
        legs_[static_cast<std::size_t>(entry_) * action_count_ + static_cast<std::size_t>(action)];
    pending_leg_reward_ = leg.reward;
    entry_ = leg.next;
  } else {
    entry_ = cell_;  // without mobility legs the MDP's state is the cell
  }
  if (!pending_->invalid) heading_ = action;
  return cell_;
}

StepResult GridWorld::refuse() {
  if (done_) throw std::logic_error("GridWorld::refuse after the episode ended; call reset");
  refused_ = invalidTransition(cell_);
  pending_ = &refused_;
  pending_leg_reward_ = 0.0;
  return complete(radio_.cellLink(cell_));
}

StepResult GridWorld::complete(const CellLink& link) {
  if (!pending_) throw std::logic_error("GridWorld::complete without a proposed move");
  const Transition& t = *pending_;
  last_ = pending_;
  pending_ = nullptr;
  StepResult result;
  result.reward = reward(t, link);
  if (legs_) result.reward += pending_leg_reward_;
  ++stats_.steps;
  stats_.episode_return += result.reward;
  stats_.length_m += t.length_m;
  stats_.reliable_length_m += t.reliable_length_m;
  stats_.reached_goal = t.reaches_goal;

  observe(cell_, heading_, t.invalid ? 0.0 : speed_mps_, link, result.observation);
  result.terminated = t.reaches_goal;
  result.truncated = !t.reaches_goal && stats_.steps >= max_steps_;
  result.invalid = t.invalid;
  done_ = result.terminated || result.truncated;
  return result;
}

}  // namespace skyroute
