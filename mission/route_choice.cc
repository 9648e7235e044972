#include "mission/route_choice.h"

#include <cmath>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "planner/exact_optimum.h"

namespace skyroute {
namespace {

std::vector<const RunResult*> runsOf(const RunContents& run, const std::string& algorithm) {
  std::vector<const RunResult*> runs;
  for (const auto& [key, result] : run.policies)
    if (key.first == algorithm) runs.push_back(&result);
  return runs;
}

ChosenRoute sharedRoute(const std::vector<const RunResult*>& runs, const std::string& algorithm) {
  int sharing = 0;
  const RunResult* chosen = mostSharedPath(runs, sharing);
  return {chosen->greedy.path,
          {algorithm, std::to_string(chosen->seed),
           "the greedy path of " + std::to_string(sharing) + " of " + std::to_string(runs.size()) +
               " seeds",
           ""}};
}

}  // namespace

ChosenRoute chooseRoute(const RunContents& run, const std::string& algorithm,
                        std::optional<std::uint64_t> seed) {
  ChosenRoute chosen;
  if (algorithm == kOptimalName) {
    std::vector<Cell> path;
    if (run.optimum) {
      path = run.optimum->greedy.path;
    } else {  // a train --out folder of learners only: the optimum is computed again
      if (!run.scenario) throw UsageError(run.path + " holds no exact optimum and no scenario");
      const auto model = makeChannelModel(*run.scenario);
      const RadioMap radio = buildRadioMap(*run.scenario, *model);
      path = planOptimal(*run.scenario, GridWorld(*run.scenario, radio), 0).greedy.path;
    }
    chosen = {path, {kOptimalName, "all", "the exact optimum, the same for every seed", ""}};
  } else if (algorithm == kBestLearnedName) {
    std::optional<ChosenRoute> best;
    double best_return = -INFINITY;
    for (const std::string& a : run.algorithms) {
      const auto runs = runsOf(run, a);
      if (a == kOptimalName || runs.empty()) continue;
      int sharing = 0;
      const double r = mostSharedPath(runs, sharing)->greedy.stats.episode_return;
      if (!best || r > best_return) best = sharedRoute(runs, a), best_return = r;
    }
    if (!best) throw UsageError(run.path + " holds no learner's policy");
    chosen = *best;
  } else if (seed) {
    const auto it = run.policies.find({algorithm, *seed});
    if (it == run.policies.end()) {
      throw UsageError(run.path + " holds no policy of " + algorithm + " for seed " +
                       std::to_string(*seed));
    }
    chosen = {it->second.greedy.path,
              {algorithm, std::to_string(*seed), "the seed's greedy path", ""}};
  } else {
    const auto runs = runsOf(run, algorithm);
    if (runs.empty()) {
      std::string have;
      for (const auto& a : run.algorithms) have += (have.empty() ? "" : ", ") + a;
      throw UsageError(run.path + " holds no policy of '" + algorithm + "' (it has: " + have +
                       (run.optimum ? ", and best" : "") + ")");
    }
    chosen = sharedRoute(runs, algorithm);
  }
  chosen.labels.channel_model = run.channel_model;
  return chosen;
}

}  // namespace skyroute
