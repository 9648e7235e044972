#include "viz_render/front_figure.h"

#include <algorithm>
#include <cmath>

#include "viz_render/canvas.h"

namespace skyroute {
namespace {

constexpr double kFigureUnits = 1000.0;
constexpr double kLeft = 70, kRight = 20, kTop = 50, kBottom = 56, kGap = 80, kHeight = 420;
constexpr double kTextSize = 11, kTitleSize = 14, kMarker = 5;

std::vector<cv::Point> octagon(cv::Point centre, int radius) {
  std::vector<cv::Point> points;
  for (int k = 0; k < 8; ++k) {
    const double angle = M_PI / 8.0 + k * M_PI / 4.0;
    points.emplace_back(centre.x + static_cast<int>(std::lround(radius * std::cos(angle))),
                        centre.y + static_cast<int>(std::lround(radius * std::sin(angle))));
  }
  return points;
}

void drawSeries(Canvas& c, const FrontGeometry& g, const FrontSeries& series) {
  const cv::Scalar colour = seriesColour(series.colour_index);
  const std::vector<FrontPoint>& points = series.points;
  if (series.curve) {  // in the sweep's order: the optimum as the swept values change
    std::vector<cv::Point> line;
    for (const FrontPoint& p : points) line.push_back(g.toPixel(p.x, p.y));
    c.polyline(line, colour, 2.0);
  }
  for (const FrontPoint& p : points) {
    if (p.x_half > 0)
      c.line(g.toPixel(p.x - p.x_half, p.y), g.toPixel(p.x + p.x_half, p.y), colour, 1.2);
    if (p.y_half > 0)
      c.line(g.toPixel(p.x, p.y - p.y_half), g.toPixel(p.x, p.y + p.y_half), colour, 1.2);
    const std::vector<cv::Point> marker = octagon(g.toPixel(p.x, p.y), c.px(kMarker));
    if (p.dominated) {
      std::vector<cv::Point> closed = marker;
      closed.push_back(marker.front());
      c.fillTranslucent(marker, colour::kWhite, 1.0);
      c.polyline(closed, colour, 1.5);
    } else {
      c.fillTranslucent(marker, colour, 1.0);
    }
  }
}

}  // namespace

cv::Point FrontGeometry::toPixel(double x, double y) const {
  return {panel.x + static_cast<int>(std::lround((x - x_lo) / (x_hi - x_lo) * (panel.width - 1))),
          panel.y + static_cast<int>(
                        std::lround((1.0 - (y - y_lo) / (y_hi - y_lo)) * (panel.height - 1)))};
}

FrontGeometry frontGeometry(const std::vector<FrontPlot>& plots, std::size_t index,
                            const RenderOptions& options) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const auto px = [&](double units) { return static_cast<int>(std::lround(units * unit)); };
  const int count = static_cast<int>(plots.size());
  const int width = (options.width_px - px(kLeft) - px(kRight) - (count - 1) * px(kGap)) / count;
  FrontGeometry g;
  g.panel = cv::Rect(px(kLeft) + static_cast<int>(index) * (width + px(kGap)), px(kTop), width,
                     px(kHeight));
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const FrontSeries& s : plots[index].series) {
    for (const FrontPoint& p : s.points) {
      x_lo = std::min(x_lo, p.x - p.x_half), x_hi = std::max(x_hi, p.x + p.x_half);
      y_lo = std::min(y_lo, p.y - p.y_half), y_hi = std::max(y_hi, p.y + p.y_half);
    }
  }
  if (!(x_lo < x_hi)) x_lo = (std::isfinite(x_lo) ? x_lo : 0.0) - 0.5, x_hi = x_lo + 1.0;
  if (!(y_lo < y_hi)) y_lo = (std::isfinite(y_lo) ? y_lo : 0.0) - 0.5, y_hi = y_lo + 1.0;
  const double x_pad = (x_hi - x_lo) / 20.0, y_pad = (y_hi - y_lo) / 20.0;
  g.x_lo = x_lo - x_pad, g.x_hi = x_hi + x_pad, g.y_lo = y_lo - y_pad, g.y_hi = y_hi + y_pad;
  return g;
}

cv::Mat drawFronts(const std::vector<FrontPlot>& plots, const std::string& title,
                   const RenderOptions& options) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  Canvas c(options.width_px, static_cast<int>(std::lround((kTop + kHeight + kBottom) * unit)),
           unit);
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const FrontGeometry g = frontGeometry(plots, i, options);
    drawTicks(
        c, TickSide::kBelow, g.x_lo, g.x_hi, 6, kTextSize,
        [&](double x) { return g.toPixel(x, g.y_lo); },
        [&](cv::Point p) {
          c.line(p, {p.x, g.panel.y}, colour::kLightGrey, 1);
        });
    const int ticks_reach = drawTicks(
        c, TickSide::kLeft, g.y_lo, g.y_hi, 6, kTextSize,
        [&](double y) { return g.toPixel(g.x_lo, y); },
        [&](cv::Point p) {
          c.line(p, {g.panel.br().x, p.y}, colour::kLightGrey, 1);
        });
    // Learners first, the optimum's curve on top.
    for (std::size_t s = plots[i].series.size(); s-- > 0;) drawSeries(c, g, plots[i].series[s]);
    c.rectangle(g.panel, colour::kBlack, 1.2);
    c.text(plots[i].x_label, {g.panel.x + g.panel.width / 2, g.panel.br().y + c.px(40)}, kTextSize,
           colour::kBlack, Anchor::kCentre);
    leftAxisTitle(c, plots[i].y_label, g.panel, 52, ticks_reach, kTextSize);
  }
  // One legend for every panel, above them on the right, clear of the data.
  if (!plots.empty()) {
    int right = options.width_px - c.px(kRight);
    const auto& series = plots.front().series;
    for (std::size_t s = series.size(); s-- > 0;) {
      c.text(series[s].label, {right, c.px(40)}, kTextSize, seriesColour(series[s].colour_index),
             Anchor::kRight, false, true);
      right -= c.textSize(series[s].label, kTextSize, true).width + c.px(16);
    }
  }
  c.text(title, {c.px(kLeft), c.px(24)}, kTitleSize, colour::kBlack, Anchor::kLeft);
  c.text("hollow: dominated; bars: 95% intervals across seeds", {c.px(kLeft), c.px(40)}, kTextSize,
         colour::kGrey, Anchor::kLeft);
  return c.image();
}

}  // namespace skyroute
