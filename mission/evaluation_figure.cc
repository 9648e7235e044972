#include <filesystem>

#include "cellular_channel/coverage_sampler.h"
#include "mission/evaluation.h"
#include "results/run_figures.h"
#include "viz_render/map_figure.h"
#include "viz_render/render.h"

namespace skyroute {

std::string drawEvaluation(const Evaluation& e, const std::string& directory, int width_px) {
  const auto model = makeChannelModel(e.scenario);
  RenderInput input;
  input.scenario = e.scenario;
  input.channel_model = model->name();
  input.coverage = sampleCoverage(e.scenario, *model, coverageSpacing(e.scenario, 0.0));
  const auto pathOf = [](const std::string& label, int colour, const RouteMetrics& r) {
    PathToDraw path;
    path.label = label;
    path.colour_index = colour;
    path.length_km = r.length_m / 1000.0;
    path.coverage_reliability = r.coverageReliability();
    path.reached_goal = true;
    path.handovers = r.mobility.handovers;
    return path;
  };
  if (e.optimum) {
    input.paths.push_back(pathOf("exact optimum", -1, e.optimum_metrics));
    input.paths.back().cells = e.optimum->greedy.path;
  }
  input.paths.push_back(pathOf("mission", 0, e.metrics));
  input.paths.back().points = e.vertices;
  RenderOptions options;
  options.width_px = width_px;
  std::filesystem::create_directories(directory);
  const std::string path = (std::filesystem::path(directory) / "evaluation.png").string();
  writePng(drawPathsMap(input, options, nullptr), path);
  return path;
}

}  // namespace skyroute
