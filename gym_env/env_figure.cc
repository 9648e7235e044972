#include "gym_env/env_figure.h"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

#include "cellular_channel/coverage_sampler.h"
#include "viz_render/map_figure.h"

namespace skyroute {

EnvFigure::EnvFigure(const Scenario& scenario, const ChannelModel& model, int width_px) {
  input_.scenario = scenario;
  input_.channel_model = scenario.channel.model;
  input_.coverage = sampleCoverage(scenario, model, coverageSpacing(scenario, 0.0));
  options_.width_px = width_px;
}

cv::Mat EnvFigure::draw(const std::vector<VectorEnv::Trail>& trails) const {
  RenderInput input = input_;
  const std::size_t drawn = std::min<std::size_t>(trails.size(), kDrawnEnvs);
  for (std::size_t i = 0; i < drawn; ++i) {
    PathToDraw path;
    path.label = "env " + std::to_string(i);
    path.colour_index = static_cast<int>(i);
    const VectorEnv::Trail& trail = trails[i];
    path.cells = trail.cells;
    path.length_km = trail.length_m / 1000.0;
    path.coverage_reliability =
        trail.length_m > 0.0 ? trail.reliable_length_m / trail.length_m : 0.0;
    path.reached_goal = trail.reached_goal;
    input.paths.push_back(std::move(path));
  }
  cv::Mat rgb;
  cv::cvtColor(drawPathsMap(input, options_), rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace skyroute
