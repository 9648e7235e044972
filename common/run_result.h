// What one run of an algorithm gives, as plain data: the learning curve, the greedy path
// flown after training with its metrics, and the learned state values. Learners, the exact
// planner, the messages and the result files all share this shape.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace skyroute {

// The algorithm name of the exact planner in --algo.
inline constexpr const char* kOptimalName = "optimal";
// --algo by default: the paper's comparison.
inline constexpr const char* kDefaultAlgorithms = "qlearning,sarsa,optimal";

// Metrics of one episode (eq. 4: coverage reliability is the reliable share of the length).
struct EpisodeStats {
  int steps = 0;
  double episode_return = 0.0;
  double length_m = 0.0;
  double reliable_length_m = 0.0;
  bool reached_goal = false;

  double coverageReliability() const { return length_m > 0.0 ? reliable_length_m / length_m : 0.0; }
};

// A fixed policy flown once: the path and its episode metrics.
struct Rollout {
  std::vector<Cell> path;  // from the take-off cell, one entry per step after it
  EpisodeStats stats;
};

// One point of the learning curve.
struct EpisodeRecord {
  int episode = 0;
  double episode_return = 0.0;
  int steps = 0;
  double coverage_reliability = 0.0;
  double epsilon = 0.0;
  bool reached_goal = false;
};

// What the learner announces of a run on the scenario topic, for whatever joins later
// (the recorder, the live renderer): the scenario as read and the run as asked for.
struct RunAnnouncement {
  std::string run_id;
  std::string source_file;
  std::string yaml;        // the scenario file as read
  std::string algorithms;  // comma-separated, as given
  std::vector<std::uint64_t> seeds;
  int parallel_envs = 0;  // as run (the command line may override the file)
};

struct RunResult {
  std::string algorithm;
  std::uint64_t seed = 0;
  std::vector<EpisodeRecord> curve;  // empty for the exact optimum
  Rollout greedy;                    // the learned (or optimal) policy flown once
  // A learner's estimate of V(s) for every state (layer * cells + cell); empty for the
  // exact optimum.
  std::vector<double> state_values;
  // A deep learner's network parameters, a state dict in torch.save's format (Learner::
  // weights); empty for the tabular learners and the optimum.
  std::string weights;
};

}  // namespace skyroute
