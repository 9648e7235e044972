// Rendering the paper run (scenarios/paper.yaml, 30 seeds x 3000 episodes of two
// learners plus the optimum, as `make demo`): sampling the coverage field from the
// channel model, drawing each figure, and the whole set written as PNG.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "planner/exact_optimum.h"
#include "viz_render/curve_figure.h"
#include "viz_render/map_figure.h"
#include "viz_render/render.h"

namespace skyroute {
namespace {

const RenderInput& paperInput() {
  static const RenderInput input = [] {
    RenderInput in;
    in.scenario = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
    const auto model = makeChannelModel(in.scenario);
    in.channel_model = model->name();
    in.coverage = sampleCoverage(in.scenario, *model, 25.0);
    const RadioMap radio = buildRadioMap(in.scenario, *model);
    const RunResult optimum = planOptimal(in.scenario, GridWorld(in.scenario, radio), 0);
    int colour = 0;
    for (const char* label : {"exact optimum", "Q-learning", "SARSA"}) {
      PathToDraw path;
      path.label = label;
      path.colour_index = colour - 1;  // the optimum black, then the palette
      path.cells = optimum.greedy.path;
      path.length_km = optimum.greedy.stats.length_m / 1000.0;
      path.seeds_total = 30;
      for (int other = 0; other < 10; ++other) path.other_paths.push_back(optimum.greedy.path);
      in.paths.push_back(path);
      if (colour++ == 0) continue;
      CurvesToDraw curves{label, colour - 2, {}};
      for (int seed = 0; seed < 30; ++seed) {
        std::vector<double> returns(3000);
        for (int e = 0; e < 3000; ++e)
          returns[e] = -1400.0 * std::exp(-e / 300.0) - 12.3 - seed * 0.01;
        curves.returns_by_seed.push_back(returns);
      }
      in.curves.push_back(curves);
    }
    in.optimal_return = optimum.greedy.stats.episode_return;
    return in;
  }();
  return input;
}

void BM_SampleCoverage(benchmark::State& state) {
  const RenderInput& in = paperInput();
  const auto model = makeChannelModel(in.scenario);
  for (auto _ : state) benchmark::DoNotOptimize(sampleCoverage(in.scenario, *model, 25.0));
}

void BM_DrawCoverageMap(benchmark::State& state) {
  const RenderInput& in = paperInput();
  for (auto _ : state)
    benchmark::DoNotOptimize(drawCoverageMap(in, {"RSRP", "dBm", &in.coverage.rsrp}, {}));
}

void BM_DrawPathsMap(benchmark::State& state) {
  const RenderInput& in = paperInput();
  for (auto _ : state) benchmark::DoNotOptimize(drawPathsMap(in, {}));
}

void BM_DrawLearningCurves(benchmark::State& state) {
  const RenderInput& in = paperInput();
  for (auto _ : state) benchmark::DoNotOptimize(drawLearningCurves(in, {}));
}

// The five PNGs of `skyroute render`, including the coverage sampling and PNG encoding.
void BM_RenderAllFigures(benchmark::State& state) {
  const RenderInput& base = paperInput();
  const auto model = makeChannelModel(base.scenario);
  const std::string dir =
      (std::filesystem::temp_directory_path() / "skyroute_bench_render").string();
  for (auto _ : state) {
    RenderInput in = base;
    in.coverage = sampleCoverage(in.scenario, *model, 25.0);
    benchmark::DoNotOptimize(renderFigures(in, {}, dir));
  }
  std::filesystem::remove_all(dir);
}

// The radio map (every cell, every site) and the coverage raster of the paper's map under
// each channel model's scenario in scenarios/ (shadowing and interference as there).
}  // namespace
void BM_RadioMapAndCoverageByModel(benchmark::State& state, const std::string& model) {
  const Scenario scenario =
      loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + model + ".yaml");
  const auto channel = makeChannelModel(scenario);
  for (auto _ : state) {
    benchmark::DoNotOptimize(buildRadioMap(scenario, *channel));
    benchmark::DoNotOptimize(sampleCoverage(scenario, *channel, 25.0));
  }
}

namespace {
BENCHMARK(BM_SampleCoverage)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawCoverageMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawPathsMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawLearningCurves)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderAllFigures)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skyroute

int main(int argc, char** argv) {
  for (const char* model : {"paper", "empirical_fit", "tr36777_uma_av", "measured_map"}) {
    // measured_map reads shared/data beside the repository: benchmarked when present.
    if (std::string(model) == "measured_map" &&
        !std::filesystem::exists(std::string(SKYROUTE_SOURCE_DIR) +
                                 "/../shared/data/a2g_lte_drive_test")) {
      continue;
    }
    benchmark::RegisterBenchmark(("BM_RadioMapAndCoverage/" + std::string(model)).c_str(),
                                 skyroute::BM_RadioMapAndCoverageByModel, std::string(model))
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
