#include "federated/held_out.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.h"
#include "common/mission_draw.h"

namespace skyroute {

HeldOutScore scoreHeldOut(const std::vector<Rollout>& flown, const std::vector<double>& optimum) {
  if (flown.size() != optimum.size())
    throw std::invalid_argument("scoreHeldOut: an optimum per route");
  HeldOutScore score;
  score.missions = static_cast<int>(flown.size());
  double sum = 0.0;
  for (std::size_t m = 0; m < flown.size(); ++m) {
    if (!flown[m].stats.reached_goal) continue;
    const double gap = 100.0 * (flown[m].stats.episode_return - optimum[m]) / std::fabs(optimum[m]);
    score.worst_gap_percent = score.reached == 0 ? gap : std::min(score.worst_gap_percent, gap);
    ++score.reached;
    sum += gap;
    score.within_5_percent += gap >= -5.0 ? 1 : 0;
  }
  if (score.reached > 0) score.mean_gap_percent = sum / score.reached;
  return score;
}

MissionSplit drawMissionSplit(const Scenario& scenario, int training, int held_out,
                              double min_trip_m, std::uint64_t mission_seed) {
  Rng rng(mission_seed, "federated.missions");
  MissionDraw draw;
  draw.count = training;
  draw.min_trip_m = min_trip_m;
  draw.id_prefix = "T";
  MissionSplit split;
  split.training = drawMissions(scenario, draw, rng);
  draw.count = held_out;
  draw.avoid = missionCells(split.training);
  draw.id_prefix = "H";
  split.held_out = drawMissions(scenario, draw, rng);
  if (static_cast<int>(split.training.size()) < training ||
      static_cast<int>(split.held_out.size()) < held_out)
    throw UsageError("cannot place " + std::to_string(training) + " missions and " +
                     std::to_string(held_out) + " held out on this map");
  return split;
}

std::vector<std::vector<Mission>> dealMissions(const std::vector<Mission>& missions, int learners) {
  std::vector<std::vector<Mission>> dealt(static_cast<std::size_t>(learners));
  for (std::size_t i = 0; i < missions.size(); ++i) dealt[i % dealt.size()].push_back(missions[i]);
  return dealt;
}

}  // namespace skyroute
