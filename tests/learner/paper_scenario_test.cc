// The paper's experiment on scenarios/paper.yaml: the learned Q-learning route is within
// 1% of the exact optimum, and Q-learning ends ahead of SARSA, as the paper reports.
#include <cmath>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_profile.h"
#include "common/seeds.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"
#include "sim_world/flight_energy.h"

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
  // Seeded, so exact: the optimum -12.3; Q-learning's mean -12.367 (within 0.6 % of it,
  // the paper's finding) and SARSA's -14.037 (it keeps a margin from the zone's edge).
  EXPECT_NEAR(optimal, -12.3, 1e-9);
  EXPECT_NEAR(q_sum, -371.0, 1e-9);
  EXPECT_NEAR(sarsa_sum, -421.1, 1e-9);
}

// scenarios/energy.yaml is paper.yaml with rewards.energy_per_kj and a 40 Wh battery: its
// exact optimum is another route, which needs less energy than the paper's optimum and
// fits the battery's 32 usable Wh, which the paper's route does not.
TEST(PaperScenario, EnergyInTheRewardGivesAnOptimumOfLessEnergy) {
  const auto optimumOf = [](const std::string& file) {
    const Scenario scenario = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + file);
    const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
    const GridWorld world(scenario, radio);
    return planOptimal(scenario, world, 0).greedy.path;
  };
  const std::vector<Cell> paper = optimumOf("paper.yaml"), energy = optimumOf("energy.yaml");
  EXPECT_NE(paper, energy);
  const Scenario with_battery =
      loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/energy.yaml");
  const FlightEnergy flight(with_battery);
  const PathEnergy paper_j = flight.ofPath(paper), energy_j = flight.ofPath(energy);
  EXPECT_LT(energy_j.joules, paper_j.joules);
  EXPECT_EQ(paper.size(), 53u);  // 52 steps
  EXPECT_EQ(energy.size(), 49u);
  EXPECT_TRUE(flight.overBattery(paper_j));
  EXPECT_FALSE(flight.overBattery(energy_j));
}

// scenarios/outage.yaml trains on the C2 link instead of the disc (rewards.outage_per_s,
// reliable_move = move): its exact optimum is another route, out of coverage for a
// smaller share of its flight and in fewer stretches than the paper's optimum, as the
// exact link profile measures it along the segments (its longest stretch is longer:
// the reward counts seconds at cell centres, docs/metrics.md).
TEST(PaperScenario, OutageInTheRewardGivesAnOptimumOfLessOutage) {
  const auto outageOf = [](const std::string& file, std::vector<Cell>& path) {
    const Scenario scenario = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + file);
    const auto model = makeChannelModel(scenario);
    const RadioMap radio = buildRadioMap(scenario, *model);
    const GridWorld world(scenario, radio);
    path = planOptimal(scenario, world, 0).greedy.path;
    return outageMetrics(scenario, linkProfile(scenario, *model, path));
  };
  std::vector<Cell> paper_path, outage_path;
  const OutageMetrics paper = outageOf("paper.yaml", paper_path);
  const OutageMetrics outage = outageOf("outage.yaml", outage_path);
  EXPECT_NE(paper_path, outage_path);
  EXPECT_LT(outage.share, paper.share);
  EXPECT_LT(outage.count, paper.count);
  EXPECT_NEAR(paper.share, 0.339, 5e-4);
  EXPECT_NEAR(outage.share, 0.337, 5e-4);
  EXPECT_EQ(outage_path.size(), 53u);  // 52 steps
}

}  // namespace
}  // namespace skyroute
