// The fleet environment on the corridor (tests/test_scenarios.h) by hand: A flies east
// from (0, 1) to (4, 1), B west the other way. After two moves both are in (2, 1), closer
// than the 100 m separation; one cell apart (100 m) they are not. Each pays -1, -0.3,
// -1, +10 and stops flying at the destination.
#include "gym_env/fleet_env.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

constexpr std::int64_t kEast = 0, kWest = 2;

Scenario twoWayCorridor() {
  return parseScenario(std::string(test::kCorridorYaml) +
                           "fleet:\n  missions:\n"
                           "    - {id: A, start: [0, 1], goal: [4, 1]}\n"
                           "    - {id: B, start: [4, 1], goal: [0, 1]}\n",
                       "fleet.yaml");
}

TEST(FleetEnv, TwoUavsMeetMidwayPayTheCorridorsRewardsAndStopAtTheirDestinations) {
  const Scenario scenario = twoWayCorridor();
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  FleetEnv env(scenario, radio, 0);
  ASSERT_EQ(env.agents(), 2);
  EXPECT_EQ(env.agentId(1), "B");
  std::vector<float> observations(static_cast<std::size_t>(2 * env.observationSize()));
  std::vector<double> rewards(2);
  std::vector<std::uint8_t> terminated(2), truncated(2);
  const std::int64_t actions[] = {kEast, kWest};
  EXPECT_THROW(
      env.step(actions, observations.data(), rewards.data(), terminated.data(), truncated.data()),
      std::invalid_argument);  // before reset
  env.reset(std::nullopt, observations.data());
  EXPECT_EQ(env.cell(0), 5);  // (0, 1)
  std::vector<std::vector<double>> paid(2);
  std::vector<std::size_t> conflicts;
  for (int t = 0; t < 4; ++t) {
    env.step(actions, observations.data(), rewards.data(), terminated.data(), truncated.data());
    for (std::size_t a = 0; a < 2; ++a) paid[a].push_back(rewards[a]);
    conflicts.push_back(env.conflicts().size());
  }
  const std::vector<double> corridor = {-1.0, -0.3, -1.0, 10.0};
  EXPECT_EQ(paid[0], corridor);
  EXPECT_EQ(paid[1], corridor);
  EXPECT_EQ(conflicts, (std::vector<std::size_t>{0, 1, 0, 0}));
  EXPECT_EQ(terminated, (std::vector<std::uint8_t>{1, 1}));
  EXPECT_FALSE(env.flying(0));
  EXPECT_FALSE(env.flying(1));
}

TEST(FleetEnv, AnActionOutsideTheSetIsRefusedAndChangesNothing) {
  const Scenario scenario = twoWayCorridor();
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  FleetEnv env(scenario, radio, 0);
  std::vector<float> observations(static_cast<std::size_t>(2 * env.observationSize()));
  std::vector<double> rewards(2);
  std::vector<std::uint8_t> terminated(2), truncated(2);
  env.reset(std::nullopt, observations.data());
  const std::int64_t bad[] = {kEast, 4};
  EXPECT_THROW(
      env.step(bad, observations.data(), rewards.data(), terminated.data(), truncated.data()),
      std::invalid_argument);
  EXPECT_EQ(env.cell(0), 5);  // A did not move either
  const Scenario alone = parseScenario(test::kCorridorYaml, "corridor.yaml");
  EXPECT_THROW(FleetEnv(alone, radio, 0), InputError);  // no missions
}

}  // namespace
}  // namespace skyroute
