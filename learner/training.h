// One training run: a learner and a seed against the world, episode after episode,
// giving the learning curve and the greedy path; and the same result shape for the
// exact optimum, so reports treat every algorithm alike.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "learner/q_table.h"
#include "learner/rollout.h"
#include "sim_world/grid_world.h"

namespace skyroute {

// One point of the learning curve.
struct EpisodeRecord {
  int episode = 0;
  double episode_return = 0.0;
  int steps = 0;
  double coverage_reliability = 0.0;
  double epsilon = 0.0;
  bool reached_goal = false;
};

struct RunResult {
  std::string algorithm;
  std::uint64_t seed = 0;
  std::vector<EpisodeRecord> curve;  // empty for the exact optimum
  Rollout greedy;                    // the learned (or optimal) policy flown once
  std::optional<QTable> q_table;     // learners only
};

// The algorithm name of the exact planner in --algo.
inline constexpr const char* kOptimalName = "optimal";

// Trains learner `algorithm` for scenario.learning.episodes episodes. Adds one to
// `episodes_done` after every episode when given (for progress displays).
RunResult trainLearner(const std::string& algorithm, const Scenario& scenario, GridWorld world,
                       std::uint64_t seed, std::atomic<long long>* episodes_done = nullptr);

// The exact optimum (value iteration) as a run; the seed only labels it.
RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed);

}  // namespace skyroute
