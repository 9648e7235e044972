// A batch of single-UAV environments stepped together in C++, with the semantics of
// Gymnasium's vector API (gymnasium.vector.VectorEnv, Gymnasium 1.0): the Python module
// (python/) is a thin wrapper of this class, and the benchmarks step it from C++.
//
// Each slot is one GridWorld of the scenario, stepped exactly as the lockstep steps it
// (sim_world/world_batch.h's begin/finish, cellular_channel/link_responder.h's answers
// from the radio map), so a scripted sequence of actions gives the bits of `train`.
// An observation is the deep learners' input vector (learner/deep_inputs.h: position
// code, destination offset, reliable flag, the neighbours' RSRP and RSRQ, the heading
// one-hot with learning.state: cell_heading), as float32.
//
// Autoreset as Gymnasium 1.0's default (next-step): the step after a slot's episode
// ended ignores that slot's action and resets it, returning its first observation with
// reward 0, neither terminated nor truncated. Without autoreset (the single environment)
// a step after the end is refused until reset().
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/lockstep.h"
#include "common/radio_map.h"
#include "common/scenario.h"
#include "learner/deep_inputs.h"
#include "sim_world/world_batch.h"

namespace skyroute {

class VectorEnv {
 public:
  // Slot i resets with seed + i (the paper's world is deterministic; the seed is kept
  // for the worlds that will not be).
  VectorEnv(const Scenario& scenario, const RadioMap& radio, int num_envs, std::uint64_t seed,
            bool autoreset = true);

  int numEnvs() const { return num_envs_; }
  int observationSize() const { return inputs_.size(); }
  int actionCount() const { return prototype_.actionCount(); }
  void observationBounds(float* low, float* high) const { inputs_.bounds(low, high); }

  // Every slot to its first observation (numEnvs() x observationSize() floats); a seed
  // replaces the one given at construction.
  void reset(std::optional<std::uint64_t> seed, float* observations);
  // One step of every slot; throws std::invalid_argument (nothing changed) for an action
  // outside the action set, a step before reset() or, without autoreset, after the end.
  void step(const std::int64_t* actions, float* observations, double* rewards,
            std::uint8_t* terminated, std::uint8_t* truncated);

  // The last step's batch as the world made it: cells, serving sites, lengths, flags.
  const ObservationBatch& lastBatch() const { return last_; }
  // Per slot, its episode so far: the cells flown, take-off first, and the metres.
  struct Trail {
    std::vector<Cell> cells;
    double length_m = 0.0, reliable_length_m = 0.0;
    bool reached_goal = false;
  };
  const std::vector<Trail>& trails() const { return trails_; }

 private:
  void exchange(ActionBatch batch, float* observations);

  const Scenario& scenario_;
  const RadioMap& radio_;
  GridWorld prototype_;
  DeepInputs inputs_;
  int num_envs_;
  bool autoreset_;
  std::optional<WorldBatch> worlds_;
  std::vector<std::uint8_t> ended_;  // per slot: its episode ended at the last step
  std::vector<Trail> trails_;
  ObservationBatch last_;
  std::uint32_t tick_ = 0;
};

}  // namespace skyroute
