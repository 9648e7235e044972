#include "viz_render/series_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "viz_render/canvas.h"

namespace skyroute {
namespace {

constexpr double kFigureUnits = 1000.0;
constexpr double kAspect = 0.5;
constexpr double kLeft = 78, kRight = 24, kTop = 60, kBottom = 58;
constexpr double kTextSize = 11, kTitleSize = 14;

// The data's ranges, the limit inside them, y from 0 when all values are positive.
SeriesGeometry fit(const SeriesChart& chart) {
  SeriesGeometry g;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : chart.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  }
  if (chart.limit) y0 = std::min(y0, *chart.limit), y1 = std::max(y1, *chart.limit);
  if (!std::isfinite(x0)) x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  if (y0 > 0.0) y0 = 0.0;
  if (x1 <= x0) x1 = x0 + 1.0;
  if (y1 <= y0) y1 = y0 + 1.0;
  if (chart.y_max && *chart.y_max > y0) y1 = std::min(y1, *chart.y_max);
  g.x_min = x0, g.x_max = x1, g.y_min = y0, g.y_max = y1 + 0.05 * (y1 - y0);
  return g;
}

void drawLegend(Canvas& c, const SeriesChart& chart, const SeriesGeometry& g) {
  int y = g.plot.y + c.px(18);
  const int x = g.plot.br().x - c.px(170);
  for (const Series& s : chart.series) {
    c.line({x, y - c.px(4)}, {x + c.px(24), y - c.px(4)}, seriesColour(s.colour_index), 2.5);
    c.text(s.label, {x + c.px(30), y}, kTextSize, colour::kBlack, Anchor::kLeft, true);
    y += c.px(18);
  }
}

}  // namespace

cv::Point SeriesGeometry::toPixel(double x, double y) const {
  return {plot.x + static_cast<int>(std::lround((x - x_min) / (x_max - x_min) * plot.width)),
          plot.br().y - static_cast<int>(std::lround((y - y_min) / (y_max - y_min) * plot.height))};
}

cv::Mat drawSeriesChart(const SeriesChart& chart, const RenderOptions& options,
                        SeriesGeometry* geometry) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const int height = static_cast<int>(std::lround(options.width_px * kAspect));
  Canvas c(options.width_px, height, unit);
  SeriesGeometry g = fit(chart);
  g.plot = {c.px(kLeft), c.px(kTop), options.width_px - c.px(kLeft) - c.px(kRight),
            height - c.px(kTop) - c.px(kBottom)};
  const auto gridline_x = [&](cv::Point p) {
    c.line({p.x, g.plot.y}, {p.x, g.plot.br().y}, colour::kLightGrey, 1.0);
  };
  const auto gridline_y = [&](cv::Point p) {
    c.line({g.plot.x, p.y}, {g.plot.br().x, p.y}, colour::kLightGrey, 1.0);
  };
  drawTicks(
      c, TickSide::kBelow, g.x_min, g.x_max, 8, kTextSize,
      [&](double v) { return cv::Point(g.toPixel(v, g.y_min).x, g.plot.br().y); }, gridline_x);
  const int reach = drawTicks(
      c, TickSide::kLeft, g.y_min, g.y_max, 6, kTextSize,
      [&](double v) { return cv::Point(g.plot.x, g.toPixel(g.x_min, v).y); }, gridline_y);
  c.rectangle(g.plot, colour::kBlack, 1.0);
  if (chart.limit) {
    const int y = g.toPixel(g.x_min, *chart.limit).y;
    c.dashedPolyline({{g.plot.x, y}, {g.plot.br().x, y}}, colour::kVermillion, 1.5, 6.0);
    c.text(chart.limit_label, {g.plot.x + c.px(6), y - c.px(5)}, kTextSize, colour::kVermillion,
           Anchor::kLeft, true);
  }
  for (const Series& s : chart.series) {
    std::vector<cv::Point> run;  // a stretch without gaps
    const auto flush = [&] {
      if (run.size() > 1) c.polyline(run, seriesColour(s.colour_index), 2.0);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      run.push_back(g.toPixel(s.x[i], std::min(s.y[i], g.y_max)));
    }
    flush();
  }
  drawLegend(c, chart, g);
  c.text(chart.x_title, {g.plot.x + g.plot.width / 2, g.plot.br().y + c.px(42)}, kTextSize,
         colour::kBlack, Anchor::kCentre);
  leftAxisTitle(c, chart.y_title, g.plot, 50, reach, kTextSize);
  c.text(chart.title, {g.plot.x, c.px(30)}, kTitleSize, colour::kBlack, Anchor::kLeft, false, true);
  if (geometry) *geometry = g;
  return c.image();
}

}  // namespace skyroute
