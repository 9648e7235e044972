// The map figures: a coverage heatmap of one field quantity with the map's furniture
// (reliable-zone outlines, sites, no-fly cells, take-off and destination, km axes, a
// scale bar, a colour bar), and the same map with every algorithm's greedy path over
// the RSRP heatmap, as the paper's Fig. 4.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "viz_render/render_input.h"

namespace skyroute {

struct FieldLayer {
  std::string quantity;                        // "RSRP"
  std::string unit;                            // "dBm"
  const std::vector<float>* values = nullptr;  // one of RenderInput::coverage's fields
};

// The pixel geometry of a map figure, so tests can find a site or a cell in the image.
struct MapGeometry {
  cv::Rect plot;  // the map inside the figure
  double px_per_m = 0.0;
  cv::Rect colour_bar;     // the gradient, highest value at the top
  double field_min = 0.0;  // the colour bar's ends: the data range of the field
  double field_max = 0.0;
  cv::Rect legend;  // paths figure only

  cv::Point toPixel(Point p) const;
};

// Returns the image; `geometry`, when given, receives where things were drawn.
cv::Mat drawCoverageMap(const RenderInput& input, const FieldLayer& layer,
                        const RenderOptions& options, MapGeometry* geometry = nullptr);
cv::Mat drawPathsMap(const RenderInput& input, const RenderOptions& options,
                     MapGeometry* geometry = nullptr);

}  // namespace skyroute
