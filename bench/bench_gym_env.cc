// The C++ step loop of the Python module's environments (gym_env/vector_env.h): random
// actions (a seeded std::mt19937) through a VectorEnv of --envs worlds of the scenario,
// --steps steps, timed --repetitions times; prints the median environment steps per
// second. bench/bench_python_envs.py runs it beside the Python figures, in the same run.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <random>
#include <vector>

#include "bench/city_scale_maps.h"
#include "cellular_channel/channel_model.h"
#include "gym_env/vector_env.h"

int main(int argc, char** argv) {
  CLI::App app{"Environment steps per second of the C++ VectorEnv loop (random actions)"};
  std::string scenario_path = SKYROUTE_SOURCE_DIR "/scenarios/paper.yaml";
  int envs = 1024, steps = 2000, repetitions = 5;
  app.add_option("--scenario", scenario_path, "Scenario file")->capture_default_str();
  app.add_option("--envs", envs, "Environments in the batch")->capture_default_str();
  app.add_option("--steps", steps, "Batch steps per repetition")->capture_default_str();
  app.add_option("--repetitions", repetitions, "Timed repetitions (the median is printed)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const skyroute::Scenario scenario = skyroute::loadScenario(scenario_path);
  const skyroute::RadioMap radio =
      skyroute::buildRadioMap(scenario, *skyroute::makeChannelModel(scenario));
  skyroute::VectorEnv env(scenario, radio, envs, 0);
  const std::size_t n = static_cast<std::size_t>(envs);
  std::vector<float> observations(n * static_cast<std::size_t>(env.observationSize()));
  std::vector<double> rewards(n);
  std::vector<std::uint8_t> terminated(n), truncated(n);
  std::vector<std::int64_t> actions(n);
  std::mt19937 rng(0);
  std::uniform_int_distribution<int> action(0, env.actionCount() - 1);
  env.reset(std::nullopt, observations.data());
  const double seconds = skyroute::bench::medianSeconds(repetitions, [&] {
    for (int t = 0; t < steps; ++t) {
      for (std::int64_t& a : actions) a = action(rng);
      env.step(actions.data(), observations.data(), rewards.data(), terminated.data(),
               truncated.data());
    }
  });
  std::printf("%.0f\n", static_cast<double>(envs) * steps / seconds);
  return 0;
}
