// A chart of series y(x) on shared axes: title, axis titles, nice ticks with gridlines,
// a legend, and an optional limit drawn as a dashed, labelled horizontal line (the
// fleet's separation under its closest approach over time). A series' NaN is a gap.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "viz_render/render_input.h"

namespace skyroute {

struct Series {
  std::string label;
  int colour_index = 0;  // seriesColour's
  std::vector<double> x, y;
};

struct SeriesChart {
  std::string title, x_title, y_title;
  std::vector<Series> series;
  std::optional<double> limit;
  std::string limit_label;
  std::optional<double> y_max;  // the axis's top: values above it are drawn on it
};

// The plot's rectangle and ranges, so tests can find a value in the image.
struct SeriesGeometry {
  cv::Rect plot;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  cv::Point toPixel(double x, double y) const;
};

cv::Mat drawSeriesChart(const SeriesChart& chart, const RenderOptions& options,
                        SeriesGeometry* geometry = nullptr);

}  // namespace skyroute
