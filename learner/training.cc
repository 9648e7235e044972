#include "learner/training.h"

#include <cstdio>

#include <unistd.h>

#include "common/error.h"

#include "learner/algorithms.h"
#include "sim_world/rollout.h"

namespace skyroute {

EpisodeRecord episodeRecord(int episode, const EpisodeStats& stats, double epsilon) {
  return {episode, stats.episode_return, stats.steps, stats.coverageReliability(),
          epsilon, stats.reached_goal};
}

EpisodeRecord flyEpisode(Learner& learner, GridWorld& world, std::uint64_t seed, int episode,
                         const StepObserver& on_step) {
  Observation obs = world.reset(seed);
  int action = learner.beginEpisode(0, episode, obs);
  while (action >= 0) {
    if (on_step) on_step(obs, action);
    const StepResult step = world.step(action);
    obs = step.observation;
    action = learner.observe(0, step.reward, step.observation, step.terminated, step.truncated);
  }
  return episodeRecord(episode, world.stats(), learner.explorationRate(0));
}

void finishRun(RunResult& result, const Learner& learner, GridWorld& world) {
  result.greedy = rollout(
      world, [&](const Observation& o) { return learner.greedyAction(o); }, result.seed);
  result.state_values = learner.stateValues();
  result.weights = learner.weights();
}

RunResult trainLearner(const std::string& algorithm, const Scenario& scenario, GridWorld world,
                       std::uint64_t seed, std::atomic<long long>* episodes_done,
                       const EpisodeObserver& on_episode) {
  std::unique_ptr<Learner> learner = makeLearner(algorithm, scenario, world, seed);
  RunResult result;
  result.algorithm = algorithm;
  result.seed = seed;
  result.curve.reserve(static_cast<std::size_t>(scenario.learning.episodes));
  for (int episode = 0; episode < scenario.learning.episodes; ++episode) {
    result.curve.push_back(flyEpisode(*learner, world, seed, episode));
    if (episodes_done) episodes_done->fetch_add(1, std::memory_order_relaxed);
    if (on_episode) on_episode(result.curve.back(), *learner);
  }
  finishRun(result, *learner, world);
  return result;
}

std::uint64_t trainingBytes(const Scenario& scenario, const std::vector<LearnerSlot>& runs) {
  const int actions = actionCount(scenario.actions);
  const std::uint64_t cells = static_cast<std::uint64_t>(scenario.grid.cellCount()) *
                              static_cast<std::uint64_t>(scenario.altitudes_m.size());
  const StateEncoder encoder(scenario.learning.state, static_cast<int>(cells), actions);
  const auto states = static_cast<std::uint64_t>(encoder.stateCount());
  const std::uint64_t per_run =
      2 * static_cast<std::uint64_t>(scenario.learning.episodes) * sizeof(EpisodeRecord) +
      states * static_cast<std::uint64_t>(actions) * sizeof(double) + cells * sizeof(double);
  std::uint64_t bytes = 0;
  for (const LearnerSlot& run : runs) {
    bytes += per_run;
    bytes += learnerModelBytes(run.algorithm, scenario, states, static_cast<int>(cells), actions);
  }
  const int neighbours =
      std::min(scenario.channel.neighbours, static_cast<int>(scenario.sites.size()));
  return bytes + RadioMap::bytesFor(cells, neighbours) + GridWorld::bytesFor(cells, actions);
}

std::uint64_t checkTrainingFits(const Scenario& scenario, const std::vector<LearnerSlot>& runs) {
  const std::uint64_t needed = trainingBytes(scenario, runs);
  const auto pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const std::uint64_t machine =
      pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
  if (machine > 0 && needed > machine) {
    throw UsageError(
        "the run needs at least " + std::to_string(needed / 1000000000) + " GB (" +
        std::to_string(runs.size()) + " learner runs of " +
        std::to_string(scenario.learning.episodes) +
        " episodes with their tables and models, and the map), more than this "
        "machine's " +
        std::to_string(machine / 1000000000) +
        " GB: fewer episodes or seeds (a deep learner: a smaller learning.deep.replay_size)");
  }
  return needed;
}

std::string trainingMemoryNote(std::uint64_t bytes, std::size_t learner_runs, int episodes) {
  char amount[32];
  const double b = static_cast<double>(bytes);
  if (b < 1e6) {
    std::snprintf(amount, sizeof amount, "%.1f kB", b / 1e3);
  } else if (b < 1e9) {
    std::snprintf(amount, sizeof amount, "%.1f MB", b / 1e6);
  } else {
    std::snprintf(amount, sizeof amount, "%.1f GB", b / 1e9);
  }
  return std::string("about ") + amount + " for " + std::to_string(learner_runs) +
         " learner runs of " + std::to_string(episodes) +
         " episodes (learning curves, tables and models, radio map and transitions)";
}

}  // namespace skyroute
