// The batched environment against the world stepped on its own (GridWorld::step, the
// radio map's answers read directly) and against the values of the corridor worked out
// by hand (tests/test_scenarios.h).
#include "gym_env/vector_env.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

struct Step {
  std::vector<float> observations;
  std::vector<double> rewards;
  std::vector<std::uint8_t> terminated, truncated;
};

Step stepOf(VectorEnv& env, const std::vector<std::int64_t>& actions) {
  Step s;
  const std::size_t n = static_cast<std::size_t>(env.numEnvs());
  s.observations.resize(n * static_cast<std::size_t>(env.observationSize()));
  s.rewards.resize(n);
  s.terminated.resize(n);
  s.truncated.resize(n);
  env.step(actions.data(), s.observations.data(), s.rewards.data(), s.terminated.data(),
           s.truncated.data());
  return s;
}

TEST(VectorEnv, EverySlotIsTheWorldSteppedOnItsOwnWithAutoreset) {
  const Scenario scenario = loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper.yaml");
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  constexpr int kEnvs = 3;
  VectorEnv env(scenario, radio, kEnvs, 1);
  const int size = env.observationSize();
  std::vector<float> batch(static_cast<std::size_t>(kEnvs * size)), own(size);
  env.reset(std::nullopt, batch.data());
  std::vector<GridWorld> worlds(kEnvs, GridWorld(scenario, radio));
  const DeepInputs inputs(scenario, worlds[0].stateCount(), worlds[0].actionCount());
  std::vector<bool> ended(kEnvs, false);
  for (GridWorld& w : worlds) w.reset(1);
  std::mt19937 rng(5);
  int episodes_ended = 0;
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::int64_t> actions;
    for (int i = 0; i < kEnvs; ++i) actions.push_back(static_cast<std::int64_t>(rng() % 4));
    const Step s = stepOf(env, actions);
    for (int i = 0; i < kEnvs; ++i) {
      GridWorld& w = worlds[static_cast<std::size_t>(i)];
      double reward = 0.0;
      bool terminated = false, truncated = false;
      Observation o;
      if (ended[static_cast<std::size_t>(i)]) {
        o = w.reset(1);
      } else {
        const StepResult r = w.step(static_cast<int>(actions[static_cast<std::size_t>(i)]));
        o = r.observation;
        reward = r.reward;
        terminated = r.terminated;
        truncated = r.truncated;
      }
      inputs.encode(o, own.data());
      for (int k = 0; k < size; ++k)
        ASSERT_EQ(s.observations[static_cast<std::size_t>(i * size + k)], own[k]) << t;
      ASSERT_EQ(s.rewards[static_cast<std::size_t>(i)], reward) << t;
      ASSERT_EQ(s.terminated[static_cast<std::size_t>(i)] != 0, terminated) << t;
      ASSERT_EQ(s.truncated[static_cast<std::size_t>(i)] != 0, truncated) << t;
      ended[static_cast<std::size_t>(i)] = terminated || truncated;
      episodes_ended += ended[static_cast<std::size_t>(i)] ? 1 : 0;
    }
  }
  EXPECT_GT(episodes_ended, 0);  // autoreset was exercised
}

TEST(VectorEnv, TheCorridorPaysTheHandComputedRewardsAndARefusedBatchChangesNothing) {
  const Scenario scenario = parseScenario(test::kCorridorYaml, "corridor.yaml");
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  VectorEnv env(scenario, radio, 2, 0, /*autoreset=*/false);
  std::vector<float> observations(static_cast<std::size_t>(2 * env.observationSize()));
  EXPECT_THROW(stepOf(env, {0, 0}), std::invalid_argument);  // before reset
  env.reset(std::nullopt, observations.data());
  EXPECT_THROW(stepOf(env, {0, 4}), std::invalid_argument);  // outside the 4 moves
  std::vector<double> east;
  for (int t = 0; t < 4; ++t) east.push_back(stepOf(env, {0, 2}).rewards[0]);
  EXPECT_EQ(east, (std::vector<double>{-1.0, -0.3, -1.0, 10.0}));
  EXPECT_THROW(stepOf(env, {0, 2}), std::invalid_argument);  // slot 0 ended, no autoreset
}

}  // namespace
}  // namespace skyroute
