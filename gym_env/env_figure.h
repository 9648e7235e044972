// The picture of a batch of environments, for the Python module's render(): the
// scenario's map over its RSRP heatmap (viz_render/map_figure.h's paths figure: sites,
// reliable zones, no-fly cells, take-off and destination) with the path each of the
// first kDrawnEnvs environments has flown so far in its episode, as an RGB image.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cellular_channel/channel_model.h"
#include "gym_env/vector_env.h"
#include "viz_render/render_input.h"

namespace skyroute {

class EnvFigure {
 public:
  static constexpr int kDrawnEnvs = 8;  // more would hide the map under the legend

  EnvFigure(const Scenario& scenario, const ChannelModel& model, int width_px = 800);
  // 8-bit RGB, height x width x 3, of trails[i] for environment i.
  cv::Mat draw(const std::vector<VectorEnv::Trail>& trails) const;

 private:
  RenderInput input_;
  RenderOptions options_;
};

}  // namespace skyroute
