#include "learner/training.h"

#include "learner/algorithms.h"
#include "learner/optimal_planner.h"

namespace skyroute {

RunResult trainLearner(const std::string& algorithm, const Scenario& scenario, GridWorld world,
                       std::uint64_t seed, std::atomic<long long>* episodes_done) {
  std::unique_ptr<Learner> learner = makeLearner(algorithm, scenario.learning, world, seed);
  RunResult result;
  result.algorithm = algorithm;
  result.seed = seed;
  result.curve.reserve(static_cast<std::size_t>(scenario.learning.episodes));

  for (int episode = 0; episode < scenario.learning.episodes; ++episode) {
    Observation obs = world.reset(seed);
    int action = learner->beginEpisode(0, episode, obs);
    while (action >= 0) {
      const StepResult step = world.step(action);
      action = learner->observe(0, step.reward, step.observation, step.terminated, step.truncated);
    }
    const EpisodeStats& stats = world.stats();
    result.curve.push_back({episode, stats.episode_return, stats.steps, stats.coverageReliability(),
                            learner->epsilon(0), stats.reached_goal});
    if (episodes_done) episodes_done->fetch_add(1, std::memory_order_relaxed);
  }

  result.greedy = rollout(
      world, [&](const Observation& o) { return learner->greedyAction(o); }, seed);
  result.q_table = learner->qTable();
  return result;
}

RunResult planOptimal(const Scenario& scenario, GridWorld world, std::uint64_t seed) {
  const OptimalPlan plan = solveOptimal(world, scenario.learning.gamma);
  RunResult result;
  result.algorithm = kOptimalName;
  result.seed = seed;
  result.greedy = rollout(
      world, [&](const Observation& o) { return plan.policy[static_cast<std::size_t>(o.cell)]; },
      seed);
  return result;
}

}  // namespace skyroute
