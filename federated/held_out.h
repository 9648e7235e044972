// How a learner generalises: its greedy routes on missions it may never have flown,
// against the exact optimum of each (planner/exact_optimum.h on the mission's own world):
// the share that reaches the destination, and the gap of their returns,
//   gap = 100 (return - optimum) / |optimum|  per cent (0 on the optimum, < 0 below it),
// over the missions reached.
#pragma once

#include <vector>

#include "common/fleet_spec.h"
#include "common/rng.h"
#include "common/run_result.h"
#include "common/scenario.h"

namespace skyroute {

struct HeldOutScore {
  int missions = 0;
  int reached = 0;
  double mean_gap_percent = 0.0;   // over the missions reached (0 when none)
  double worst_gap_percent = 0.0;  // of those
  int within_5_percent = 0;
};

// Of routes `flown[m]` against `optimum[m]`, the optimal return of mission m (as many).
HeldOutScore scoreHeldOut(const std::vector<Rollout>& flown, const std::vector<double>& optimum);

// Missions to learn from, and missions drawn apart from them to test on: `training`
// missions (ids T1, ...) at least `min_trip_m` long, then `held_out` (H1, ...) none of whose
// take-offs or destinations is a cell of a training mission, from the stream of
// `mission_seed` (common/mission_draw.h). Throws UsageError when the map cannot hold them.
struct MissionSplit {
  std::vector<Mission> training, held_out;
};
MissionSplit drawMissionSplit(const Scenario& scenario, int training, int held_out,
                              double min_trip_m, std::uint64_t mission_seed);
// The training missions dealt to `learners` learners in turn (the k-th, k + K-th, ...).
std::vector<std::vector<Mission>> dealMissions(const std::vector<Mission>& missions, int learners);

}  // namespace skyroute
