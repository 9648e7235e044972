// The paper's MDP: a UAV on a grid flies from the take-off cell to the destination,
// paid by reward Table I, with Gymnasium-like semantics: reset(seed) gives the first
// observation, step(action) gives observation, reward, terminated, truncated.
//
//      y ^   . . . . . . . . G      S take-off, G destination, # no-fly (invalid),
//        |   . . ( o ) . # # .      (o) reliable zone around a site (500 m, 85 m)
//        |   . . . . . . # # .
//        |   S . . . ( o ) . .      A move off the grid or into a no-fly cell costs
//        +------------------> x     `invalid` and leaves the UAV where it was.
//
// Rewards of a move to cell c: `goal` if c is the destination (the episode terminates),
// else `reliable_move` if c's centre is in the reliable zone, else `move`; move costs
// scale with the move's length in cells (a diagonal is sqrt(2)). The episode is
// truncated after `episode.max_steps` steps. The world is deterministic, as the paper's;
// reset takes a seed so stochastic variants keep the same interface.
//
// Every (cell, action) outcome is precomputed once, so a step is a table look-up: the
// exact planner reads the same table, which is what makes it the optimum of this MDP.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/actions.h"
#include "common/radio_map.h"
#include "common/run_result.h"
#include "common/scenario.h"

namespace skyroute {

class DiscIndex;
class FlightEnergy;

struct Observation {
  int cell = 0;  // grid index of the UAV's cell
  // The state the exact optimum plans on: the cell, or with rewards.handover / rlf the
  // (cell, serving cell) entry of the radio map's mobility legs (common/mobility_legs.h).
  int mdp_state = 0;
  Cell position;           // the same as column and row
  Cell goal;               // the destination of the episode's mission (its layer 0)
  int heading = -1;        // the last move that changed the cell (kMoves index), -1 before any
  double speed_mps = 0.0;  // flight speed after a move, 0 while it has not moved
  bool reliable = false;   // the cell's centre is in the reliable zone
  int serving_site = -1;
  const LinkMeasurement* links = nullptr;  // the nearest sites' links, nearest first
  int link_count = 0;
};

// What one (cell, action) does, precomputed.
struct Transition {
  int next = 0;                    // next state (the same one for an invalid move)
  double reward = 0.0;             // with the radio map's reliable flag of `next`
  double length_cells = 0.0;       // 1 or sqrt(2); 0 for an invalid move
  double length_m = 0.0;           // distance flown
  double reliable_length_m = 0.0;  // of which inside the reliable zone (eq. 4)
  bool reaches_goal = false;
  bool invalid = false;
  signed char climb = 0;  // +1 a climb to the next layer, -1 a descent (length_m the height)
  // The move's own propulsion energy (sim_world/flight_energy.h); a float keeps the
  // transition at 48 bytes.
  float energy_j = 0.0f;
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  // reached the destination
  bool truncated = false;   // hit the step limit first
  bool invalid = false;     // the move was refused
};

// The reward (Table I and the climb costs) of transition t when the channel says the
// next cell is (not) reliable.
// Table I's part of moveReward.
inline double tableReward(const RewardTable& rewards, const Transition& t, bool next_reliable) {
  if (t.invalid) return rewards.invalid;
  if (t.reaches_goal) return rewards.goal;
  if (t.climb != 0) return (t.climb > 0 ? rewards.climb_per_m : rewards.descend_per_m) * t.length_m;
  return (next_reliable ? rewards.reliable_move : rewards.move) * t.length_cells;
}
// The whole reward of transition t: Table I's, plus energy_per_kj x the move's kJ, plus
// outage_per_s x `next_outage_s`, the expected seconds in outage of the move (the
// destination's outage probability x the move's flight time).
inline double moveReward(const RewardTable& rewards, const Transition& t, bool next_reliable,
                         double next_outage_s = 0.0) {
  double reward = tableReward(rewards, t, next_reliable);
  if (t.invalid) return reward;
  // Without energy_per_kj or outage_per_s no sum is formed, so the paper's rewards keep
  // their bits.
  if (rewards.energy_per_kj != 0.0) {
    reward += rewards.energy_per_kj * (static_cast<double>(t.energy_j) / 1000.0);
  }
  if (rewards.outage_per_s != 0.0) reward += rewards.outage_per_s * next_outage_s;
  return reward;
}

// Totals of the episode so far; coverage reliability is eq. 4.
class GridWorld {
 public:
  GridWorld(const Scenario& scenario, const RadioMap& radio);
  // The same world for another take-off and destination (a fleet's missions over one
  // map): a copy of the transition table with only the moves into the old and the new
  // destination redone, instead of the whole table built again. Not with mobility legs,
  // which are a take-off's own (std::logic_error).
  GridWorld forMission(Cell start, int start_layer, Cell goal) const;
  // This world turned to another mission in place, the same world forMission gives: the
  // moves into the old and the new destination (from the cells around them) redone, the
  // table copied first only while copies of this world share it. A fleet planner going
  // through its missions one by one so copies one table, not one per mission.
  void retarget(Cell start, int start_layer, Cell goal);

  // What the world of `cells` cells and `actions` moves holds: a Transition per pair
  // and a no-fly flag per cell (shared by copies of the world).
  static std::uint64_t bytesFor(std::uint64_t cells, int actions) {
    return cells * (static_cast<std::uint64_t>(actions) * sizeof(Transition) + sizeof(char));
  }

  Observation reset(std::uint64_t seed);
  StepResult step(int action) { return complete(radio_.cellLink(propose(action))); }
  // The step's move refused (another UAV holds the airspace it would fly through,
  // fleet_learning/): the UAV stays where it is and pays as for a move into a no-fly
  // cell (rewards.invalid); the step counts towards max_steps.
  StepResult refuse();

  // The two halves of a step, for when the channel is another process: propose()
  // checks and applies the move and returns the cell the channel must report on;
  // complete() takes that report, pays the reward and observes. step() is both, with
  // the report read from the radio map. reset() is beginReset() + observeReset().
  int propose(int action);
  StepResult complete(const CellLink& link);
  int beginReset(std::uint64_t seed);
  Observation observeReset(const CellLink& link);

  // The reward of t into a cell the channel reports on as `next`.
  double reward(const Transition& t, const CellLink& next) const {
    return moveReward(rewards_, t, next.reliable, next.outage_probability * flightSeconds(t));
  }
  // How long the move takes: level at the flight speed, climbs and descents at the
  // vehicle's vertical speeds (sim_world/flight_energy.h); 0 for a refused move.
  double flightSeconds(const Transition& t) const {
    if (t.invalid) return 0.0;
    if (t.climb != 0) return t.length_m / (t.climb > 0 ? climb_mps_ : descent_mps_);
    return t.length_m / speed_mps_;
  }

  const EpisodeStats& stats() const { return stats_; }
  // The transition of the last completed step.
  const Transition& lastTransition() const { return *last_; }
  bool done() const { return done_; }

  // States: the grid's cells in every altitude layer (layer * cells + cell).
  int stateCount() const { return grid_.cellCount() * layers_; }
  int layerCount() const { return layers_; }
  // Over the destination, in any layer.
  bool isGoal(int state) const { return state % grid_.cellCount() == goal_; }
  Cell goal() const { return goal_cell_; }
  int actionCount() const { return action_count_; }
  int startCell() const { return start_; }
  int maxSteps() const { return max_steps_; }
  const Grid& grid() const { return grid_; }
  const RadioMap& radio() const { return radio_; }
  const RewardTable& rewards() const { return rewards_; }
  bool isNoFly(int cell) const { return model_->no_fly[static_cast<std::size_t>(cell)] != 0; }
  const Transition& transition(int cell, int action) const {
    return model_->table[static_cast<std::size_t>(cell) * static_cast<std::size_t>(action_count_) +
                         static_cast<std::size_t>(action)];
  }

 private:
  const RadioMap& radio_;
  Grid grid_;
  ActionSet actions_;
  int action_count_;
  int layers_;
  int start_;
  int goal_;
  Cell goal_cell_;  // goal_ as a cell: every observation carries it (no division a step)
  int max_steps_;
  double speed_mps_;
  double climb_mps_, descent_mps_;
  RewardTable rewards_;
  // The immutable part, shared by copies: a batch of 1024 worlds must not hold 1024
  // transition tables (that thrashed the caches and made a tick 80x slower).
  // A leg of the (cell, serving cell) MDP as a step reads it: one look-up.
  struct LegStep {
    int next = 0;         // the next entry
    double reward = 0.0;  // MobilityLegs::reward
  };
  struct Model {
    std::vector<char> no_fly;
    std::vector<Transition> table;
    std::vector<LegStep> legs;  // per entry x action; empty without mobility legs
  };
  std::shared_ptr<const Model> model_;
  const LegStep* legs_ = nullptr;  // model_->legs, or null without mobility legs
  void addLegs(const MobilityLegs& legs, Model& model) const;
  // The observation of the UAV in `cell` (the world's own, cell_), of MDP state entry_,
  // written in place: built in a temporary and copied, its fields' stores stalled the
  // copy's wide loads (a quarter of a batch's step).
  void observe(int cell, int heading, double speed_mps, const CellLink& link, Observation& o) const;
  void checkLegs(const MobilityLegs& legs, const Model& model) const;
  // A refused move: the UAV stays in `state` and pays `invalid`.
  Transition invalidTransition(int state) const;
  Transition planarTransition(int state, const Move& move, int next, const DiscIndex& zone,
                              const FlightEnergy& energy) const;
  Transition verticalTransition(int state, int next, bool up, double height_m,
                                const FlightEnergy& energy) const;

  int cell_ = 0;
  int entry_ = 0;  // with mobility legs: the (cell, serving cell) entry
  double pending_leg_reward_ = 0.0;
  int heading_ = -1;
  const Transition* pending_ = nullptr;  // proposed, not yet completed
  const Transition* last_ = nullptr;
  Transition refused_;  // refuse()'s: an invalid move where the UAV is
  bool done_ = true;
  EpisodeStats stats_;
};

}  // namespace skyroute
