// The paper's experiment on scenarios/paper.yaml: the learned Q-learning route is within
// 1% of the exact optimum, and Q-learning ends ahead of SARSA, as the paper reports.
#include <cmath>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "common/seeds.h"
#include "learner/training.h"

namespace skyroute {
namespace {

TEST(PaperScenario, QLearningIsWithinOnePercentOfTheOptimumAndAheadOfSarsa) {
  const Scenario scenario =
      loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const GridWorld world(scenario, radio);
  const double optimal = planOptimal(scenario, world, 0).greedy.stats.episode_return;

  double q_sum = 0.0, sarsa_sum = 0.0;
  const auto seeds = parseSeedList("1-30");
  for (std::uint64_t seed : seeds) {
    const RunResult q = trainLearner("qlearning", scenario, world, seed);
    const RunResult sarsa = trainLearner("sarsa", scenario, world, seed);
    ASSERT_TRUE(q.greedy.stats.reached_goal) << "seed " << seed;
    ASSERT_TRUE(sarsa.greedy.stats.reached_goal) << "seed " << seed;
    EXPECT_LE(q.greedy.stats.episode_return, optimal + 1e-9) << "seed " << seed;
    q_sum += q.greedy.stats.episode_return;
    sarsa_sum += sarsa.greedy.stats.episode_return;
  }
  const double q_mean = q_sum / static_cast<double>(seeds.size());
  const double sarsa_mean = sarsa_sum / static_cast<double>(seeds.size());
  EXPECT_GE(q_mean, optimal - 0.01 * std::fabs(optimal));
  EXPECT_GT(q_mean, sarsa_mean);
}

}  // namespace
}  // namespace skyroute
