// The world side of the lockstep protocol: one GridWorld per slot. begin() applies a
// batch of actions and says which cells the channel must report on; finish() takes the
// channel's report and gives the batch of observations.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/lockstep.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class WorldBatch {
 public:
  // `seeds[i]` is the seed slot i resets with.
  WorldBatch(const GridWorld& prototype, std::vector<std::uint64_t> seeds);

  std::size_t slots() const { return worlds_.size(); }
  // The seeds the slots reset with from now on (one per slot).
  void reseed(std::vector<std::uint64_t> seeds) { seeds_ = std::move(seeds); }

  // Throws std::invalid_argument for a batch of the wrong size or an action outside
  // the action set (the process counts and drops such messages before this).
  LinkQuery begin(const ActionBatch& actions);
  ObservationBatch finish(const LinkReport& report);

 private:
  std::vector<GridWorld> worlds_;
  std::vector<std::uint64_t> seeds_;
  std::vector<std::int32_t> pending_;  // the actions of the tick in progress
  std::uint32_t tick_ = 0;
};

// Slot `slot` of a batch as the Observation the world made (its links point into the
// batch; no mdp_state), the batch's worlds flying to `goal` (the scenario's).
Observation observationOf(const ObservationBatch& batch, std::size_t slot, const Grid& grid,
                          Cell goal);

}  // namespace skyroute
