#include "viz_render/curve_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/stats.h"
#include "viz_render/canvas.h"

namespace skyroute {

namespace {

constexpr double kFigureUnits = 1000.0;
constexpr double kAspect = 0.9;
constexpr double kLeft = 78, kRight = 24, kTop = 52, kBottom = 58, kBetween = 70;
constexpr double kTextSize = 11, kTitleSize = 14;

}  // namespace

std::vector<double> movingAverage(const std::vector<double>& values, int window) {
  std::vector<double> out(values.size());
  double sum = 0.0;
  for (std::size_t e = 0; e < values.size(); ++e) {
    sum += values[e];
    if (e >= static_cast<std::size_t>(window)) sum -= values[e - static_cast<std::size_t>(window)];
    out[e] =
        sum / static_cast<double>(std::min<std::size_t>(e + 1, static_cast<std::size_t>(window)));
  }
  return out;
}

int smoothingWindow(int episodes) {
  return std::max(1, episodes / 50);
}

CurveSummary summariseCurves(const CurvesToDraw& curves, int window) {
  CurveSummary s;
  if (curves.returns_by_seed.empty()) return s;
  std::size_t episodes = curves.returns_by_seed.front().size();
  for (const auto& seed : curves.returns_by_seed) episodes = std::min(episodes, seed.size());
  std::vector<std::vector<double>> smooth;
  for (const auto& seed : curves.returns_by_seed) {
    smooth.push_back(
        movingAverage(std::vector<double>(seed.begin(), seed.begin() + episodes), window));
  }
  std::vector<double> raw_at(curves.returns_by_seed.size()), smooth_at(smooth.size());
  for (std::size_t e = 0; e < episodes; ++e) {
    for (std::size_t k = 0; k < smooth.size(); ++k) {
      raw_at[k] = curves.returns_by_seed[k][e];
      smooth_at[k] = smooth[k][e];
    }
    double raw_sum = 0.0;
    for (const double v : raw_at) raw_sum += v;
    s.raw_mean.push_back(raw_sum / static_cast<double>(raw_at.size()));
    const MeanInterval m = meanInterval95(smooth_at);
    s.smooth_mean.push_back(m.mean);
    s.band_low.push_back(m.mean - m.half_width);
    s.band_high.push_back(m.mean + m.half_width);
  }
  return s;
}

cv::Point CurveGeometry::toPixel(double episode, double value) const {
  const double fx = x_max > x_min ? (episode - x_min) / (x_max - x_min) : 0.0;
  const double fy = y_max > y_min ? (value - y_min) / (y_max - y_min) : 0.5;
  // Values outside the range are pinned to the plot's edge (the raw curve may leave it).
  return {
      plot.x + static_cast<int>(std::lround(std::clamp(fx, 0.0, 1.0) * (plot.width - 1))),
      plot.y + static_cast<int>(std::lround((1.0 - std::clamp(fy, 0.0, 1.0)) * (plot.height - 1)))};
}

namespace {

// The value range from episode index `from` on: every smoothed band and the optimum.
void fitRange(CurveGeometry& g, const std::vector<CurveSummary>& summaries,
              std::optional<double> optimum, std::size_t from) {
  double lo = optimum.value_or(0.0), hi = lo;
  bool any = optimum.has_value();
  for (const CurveSummary& s : summaries) {
    for (std::size_t e = from; e < s.band_low.size(); ++e) {
      lo = any ? std::min(lo, s.band_low[e]) : s.band_low[e];
      hi = any ? std::max(hi, s.band_high[e]) : s.band_high[e];
      any = true;
    }
  }
  const double margin = std::max(1e-6, (hi - lo) * 0.06);
  g.y_min = lo - margin;
  g.y_max = hi + margin;
}

void drawPanel(Canvas& c, const CurveGeometry& g, const RenderInput& input,
               const std::vector<CurveSummary>& summaries) {
  drawTicks(
      c, TickSide::kBelow, g.x_min, g.x_max, 8, kTextSize,
      [&](double t) { return g.toPixel(t, g.y_min); },
      [&](cv::Point p) {
        c.line({p.x, g.plot.y}, p, colour::kLightGrey, 1);
      });
  const int ticks_reach = drawTicks(
      c, TickSide::kLeft, g.y_min, g.y_max, 6, kTextSize,
      [&](double t) { return g.toPixel(g.x_min, t); },
      [&](cv::Point p) {
        c.line(p, {g.plot.br().x, p.y}, colour::kLightGrey, 1);
      });
  const auto first = static_cast<std::size_t>(std::max(0.0, g.x_min - 1.0));
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const CurveSummary& s = summaries[i];
    const cv::Scalar line_colour = seriesColour(input.curves[i].colour_index);
    std::vector<cv::Point> raw, smooth, band;
    for (std::size_t e = first; e < s.raw_mean.size(); ++e) {
      const double x = static_cast<double>(e + 1);
      raw.push_back(g.toPixel(x, s.raw_mean[e]));
      smooth.push_back(g.toPixel(x, s.smooth_mean[e]));
      band.push_back(g.toPixel(x, s.band_high[e]));
    }
    for (std::size_t e = s.raw_mean.size(); e-- > first;) {
      band.push_back(g.toPixel(static_cast<double>(e + 1), s.band_low[e]));
    }
    // Faint raw mean under a translucent band under the strong moving average.
    Canvas faint(c.width(), c.height(), c.unit());
    c.image().copyTo(faint.image());
    faint.polyline(raw, line_colour, 1);
    cv::addWeighted(faint.image(), 0.35, c.image(), 0.65, 0.0, c.image());
    if (input.curves[i].returns_by_seed.size() > 1) c.fillTranslucent(band, line_colour, 0.25);
    c.polyline(smooth, line_colour, 2.6);
  }
  if (input.optimal_return) {
    const cv::Point a = g.toPixel(g.x_min, *input.optimal_return);
    const cv::Point b = g.toPixel(g.x_max, *input.optimal_return);
    c.dashedPolyline({a, b}, colour::kBlack, 1.8, 9);
    // Above the line, or below it when the line runs along the top of the panel.
    const int label_y =
        a.y - c.px(kTextSize + 12) < g.plot.y ? a.y + c.px(kTextSize + 8) : a.y - c.px(8);
    c.text(formatted("exact optimum %.2f", *input.optimal_return), {b.x - c.px(6), label_y},
           kTextSize, colour::kBlack, Anchor::kRight, true);
  }
  c.rectangle(g.plot, colour::kBlack, 1.2);
  leftAxisTitle(c, "return", g.plot, 60, ticks_reach, kTextSize);
}

void drawLegend(Canvas& c, const CurveGeometry& g, const RenderInput& input) {
  const int rows = static_cast<int>(input.curves.size());
  if (rows == 0) return;
  const std::string note = "faint: per-episode mean; band: 95% across seeds";
  int text_width = c.textSize(note, kTextSize * 0.85).width;
  std::vector<std::string> labels;
  for (const CurvesToDraw& curves : input.curves) {
    const std::size_t seeds = curves.returns_by_seed.size();
    labels.push_back(curves.label + " (" + std::to_string(seeds) +
                     (seeds == 1 ? " seed)" : " seeds)"));
    text_width = std::max(text_width, c.textSize(labels.back(), kTextSize).width + c.px(46));
  }
  const int width = text_width + c.px(22);
  const int height = c.px(22.0 * (rows + 1) + 6);
  const cv::Rect legend(g.plot.br().x - width - c.px(12), g.plot.br().y - height - c.px(12), width,
                        height);
  c.rectangle(legend, colour::kWhite, -1);
  c.rectangle(legend, colour::kGrey, 1);
  for (int i = 0; i < rows; ++i) {
    const CurvesToDraw& curves = input.curves[static_cast<std::size_t>(i)];
    const int y = legend.y + c.px(22.0 * i + 16);
    c.line({legend.x + c.px(10), y}, {legend.x + c.px(46), y}, seriesColour(curves.colour_index),
           2.6);
    c.text(labels[static_cast<std::size_t>(i)], {legend.x + c.px(56), y + c.px(kTextSize / 2)},
           kTextSize, colour::kBlack);
  }
  c.text(note, {legend.x + c.px(10), legend.y + c.px(22.0 * rows + 18)}, kTextSize * 0.85,
         colour::kGrey);
}

}  // namespace

cv::Mat drawLearningCurves(const RenderInput& input, const RenderOptions& options,
                           CurveFigureGeometry* geometry) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const int height = static_cast<int>(std::lround(options.width_px * kAspect));
  Canvas c(options.width_px, height, unit);

  int episodes = 0;
  for (const CurvesToDraw& curves : input.curves) {
    for (const auto& seed : curves.returns_by_seed) {
      episodes = std::max(episodes, static_cast<int>(seed.size()));
    }
  }
  const int window = smoothingWindow(episodes);
  std::vector<CurveSummary> summaries;
  for (const CurvesToDraw& curves : input.curves) {
    summaries.push_back(summariseCurves(curves, window));
  }

  const int plot_x = c.px(kLeft);
  const int plot_width = options.width_px - plot_x - c.px(kRight);
  const int full_height = static_cast<int>(std::lround((height - c.px(kTop)) * 0.52));
  CurveFigureGeometry fig;
  fig.full.plot = {plot_x, c.px(kTop), plot_width, full_height};
  fig.full.x_min = 0.0;
  fig.full.x_max = std::max(1, episodes);
  fitRange(fig.full, summaries, input.optimal_return, 0);
  const int zoom_top = fig.full.plot.br().y + c.px(kBetween);
  fig.zoom.plot = {plot_x, zoom_top, plot_width, height - zoom_top - c.px(kBottom)};
  fig.zoom.x_min = std::floor(episodes / 2.0);
  fig.zoom.x_max = fig.full.x_max;
  fitRange(fig.zoom, summaries, input.optimal_return, static_cast<std::size_t>(fig.zoom.x_min));

  drawPanel(c, fig.full, input, summaries);
  drawLegend(c, fig.full, input);
  drawPanel(c, fig.zoom, input, summaries);
  c.text("second half of training, zoomed", {plot_x, zoom_top - c.px(10)}, kTextSize,
         colour::kBlack, Anchor::kLeft, false, true);
  c.text("episode", {plot_x + plot_width / 2, fig.zoom.plot.br().y + c.px(42)}, kTextSize,
         colour::kBlack, Anchor::kCentre);
  c.text(input.scenario.name + ": return per episode, moving average over " +
             std::to_string(window) + (window == 1 ? " episode" : " episodes"),
         {plot_x, c.px(30)}, kTitleSize, colour::kBlack, Anchor::kLeft, false, true);
  if (geometry) *geometry = fig;
  return c.image();
}

}  // namespace skyroute
