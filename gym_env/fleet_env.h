// The fleet of a scenario's `fleet:` block (docs/fleet.md) as a multi-agent environment,
// for the Python module's PettingZoo-style parallel environment: every mission is an
// agent flying its own world (planner/fleet_planner.h's missionWorld: its take-off and
// destination), all agents moving at once, one move each per step. Observations are
// VectorEnv's (learner/deep_inputs.h) with the agent's own destination; rewards its
// world's. Simplified against the fleet planners, and said so in docs/python.md: a step
// is one move for everyone (departure times and the moves' different durations are not
// modelled), and separation is not enforced but reported: after every step, the pairs
// of agents in the air closer than fleet.separation_m (cell centres) and within
// fleet.vertical_separation_m of each other's height.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "learner/deep_inputs.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class FleetEnv {
 public:
  // Throws InputError for a scenario without missions.
  FleetEnv(const Scenario& scenario, const RadioMap& radio, std::uint64_t seed);

  int agents() const { return static_cast<int>(worlds_.size()); }
  const std::string& agentId(int agent) const;
  int observationSize() const { return inputs_.front().size(); }
  int actionCount() const { return worlds_.front().actionCount(); }
  void observationBounds(float* low, float* high) const { inputs_.front().bounds(low, high); }

  // Every agent to its take-off; agents() x observationSize() floats.
  void reset(std::optional<std::uint64_t> seed, float* observations);
  // One move of every agent still flying (actions[i] for agent i; ignored for an agent
  // whose episode has ended). Throws std::invalid_argument, nothing changed, for an
  // action outside the action set or a step before reset().
  void step(const std::int64_t* actions, float* observations, double* rewards,
            std::uint8_t* terminated, std::uint8_t* truncated);

  // Whether agent i still flies (its episode has not ended).
  bool flying(int agent) const { return flying_[static_cast<std::size_t>(agent)] != 0; }
  int cell(int agent) const { return cells_[static_cast<std::size_t>(agent)]; }
  // The pairs (i < j) of agents flying or just arrived that were closer than the
  // separation after the last step or reset.
  const std::vector<std::pair<int, int>>& conflicts() const { return conflicts_; }

 private:
  void observe(int agent, const Observation& o, float* observations);
  void findConflicts();

  const Scenario& scenario_;
  std::vector<GridWorld> worlds_;
  std::vector<DeepInputs> inputs_;
  std::vector<std::uint8_t> flying_;
  std::vector<int> cells_;   // per agent: grid index of its cell
  std::vector<int> layers_;  // and its layer
  std::vector<std::pair<int, int>> conflicts_;
  std::uint64_t seed_;
  bool started_ = false;
};

}  // namespace skyroute
