#include "viz_render/profile_figure.h"

#include <algorithm>
#include <cmath>

#include "viz_render/canvas.h"

namespace skyroute {

namespace {
constexpr double kFigureUnits = 1000.0;  // as the map figures: layout in units of width/1000
constexpr double kLeft = 62, kRight = 118, kTop = 40, kBottom = 50, kPlotHeight = 170;
constexpr double kTextSize = 11, kTitleSize = 14;
}  // namespace

std::vector<std::pair<double, double>> altitudeProfile(const Scenario& scenario,
                                                       const std::vector<Cell>& cells) {
  std::vector<std::pair<double, double>> points;
  double flown_m = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0)
      flown_m += distance(scenario.grid.center(cells[i - 1]), scenario.grid.center(cells[i]));
    const auto layer = static_cast<std::size_t>(
        std::clamp(cells[i].z, 0, static_cast<int>(scenario.altitudes_m.size()) - 1));
    points.emplace_back(flown_m, scenario.altitudes_m[layer]);
  }
  return points;
}

cv::Mat drawAltitudeProfile(const RenderInput& input, const RenderOptions& options) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const int height = static_cast<int>(std::lround((kTop + kPlotHeight + kBottom) * unit));
  Canvas c(options.width_px, height, unit);
  const cv::Rect plot(c.px(kLeft), c.px(kTop), options.width_px - c.px(kLeft) - c.px(kRight),
                      c.px(kPlotHeight));
  const std::vector<double>& layers = input.scenario.altitudes_m;
  double longest_m = 1.0;
  std::vector<std::vector<std::pair<double, double>>> profiles;
  for (const PathToDraw& path : input.paths) {
    profiles.push_back(altitudeProfile(input.scenario, path.cells));
    if (!profiles.back().empty()) longest_m = std::max(longest_m, profiles.back().back().first);
  }
  const double lo = 0.0, hi = layers.back() * 1.15;
  const auto toPixel = [&](double flown_m, double altitude_m) {
    return cv::Point(plot.x + static_cast<int>(std::lround(flown_m / longest_m * (plot.width - 1))),
                     plot.y + static_cast<int>(std::lround((1.0 - (altitude_m - lo) / (hi - lo)) *
                                                           (plot.height - 1))));
  };
  drawTicks(c, TickSide::kBelow, 0.0, longest_m / 1000.0, 8, kTextSize,
            [&](double km) { return toPixel(km * 1000.0, lo); });
  // One gridline and label per layer: the heights a route can fly at.
  for (const double h : layers) {
    const cv::Point p = toPixel(0.0, h);
    c.line(p, {plot.br().x, p.y}, colour::kLightGrey, 1);
    c.text(formatted("%.0f m", h), {plot.x - c.px(6), p.y + c.px(4)}, kTextSize, colour::kBlack,
           Anchor::kRight);
  }
  for (std::size_t i = profiles.size(); i-- > 0;) {  // the first path drawn last, on top
    std::vector<cv::Point> points;
    for (const auto& [flown, altitude] : profiles[i]) points.push_back(toPixel(flown, altitude));
    const double width = std::max(2.0, 6.0 - 2.0 * static_cast<double>(i));
    c.polyline(points, seriesColour(input.paths[i].colour_index), width);
  }
  c.rectangle(plot, colour::kBlack, 1.2);
  c.text("distance flown over the ground (km)",
         {plot.x + plot.width / 2, plot.br().y + c.px(kBottom - 8)}, kTextSize, colour::kBlack,
         Anchor::kCentre);
  c.text(input.scenario.name + ": altitude along each path (above the take-off)",
         {plot.x, c.px(kTop - 14)}, kTitleSize, colour::kBlack, Anchor::kLeft);
  return c.image();
}

}  // namespace skyroute
