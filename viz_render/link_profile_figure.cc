#include "viz_render/link_profile_figure.h"

#include <algorithm>
#include <cmath>

#include "viz_render/canvas.h"

namespace skyroute {
namespace {

constexpr double kFigureUnits = 1000.0;  // as the other figures: layout in units of width/1000
constexpr double kLeft = 70, kRight = 30, kTop = 62, kPanel = 95, kGap = 14, kPathGap = 40;
constexpr double kBottom = 46, kTextSize = 11, kTitleSize = 14;

// The range of `values` over every trace, padded to whole steps of 10.
void rangeOf(const RenderInput& input, std::vector<double> LinkTrace::*values,
             std::optional<double> threshold, double& lo, double& hi) {
  lo = INFINITY, hi = -INFINITY;
  for (const PathToDraw& path : input.paths) {
    for (double v : path.link.*values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (threshold) lo = std::min(lo, *threshold), hi = std::max(hi, *threshold);
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  lo = 10.0 * std::floor(lo / 10.0), hi = 10.0 * std::ceil(hi / 10.0);
  if (hi <= lo) hi = lo + 10.0;
}

}  // namespace

bool hasLinkTraces(const RenderInput& input) {
  return std::any_of(input.paths.begin(), input.paths.end(),
                     [](const PathToDraw& p) { return !p.link.flown_m.empty(); });
}

cv::Point LinkProfileGeometry::toPixel(const cv::Rect& panel, double flown_m, double value,
                                       double lo, double hi) const {
  const double v = std::clamp(value, lo, hi);
  return {
      panel.x + static_cast<int>(std::lround(flown_m / longest_m * (panel.width - 1))),
      panel.y + static_cast<int>(std::lround((1.0 - (v - lo) / (hi - lo)) * (panel.height - 1)))};
}

LinkProfileGeometry linkProfileGeometry(const RenderInput& input, const RenderOptions& options) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const auto px = [&](double units) { return static_cast<int>(std::lround(units * unit)); };
  LinkProfileGeometry g;
  const OutageSpec& outage = input.scenario.metrics.outage;
  rangeOf(input, &LinkTrace::rsrp_dbm, outage.rsrp_dbm, g.rsrp_lo, g.rsrp_hi);
  rangeOf(input, &LinkTrace::sinr_db, outage.sinr_db, g.sinr_lo, g.sinr_hi);
  double y = kTop;
  for (const PathToDraw& path : input.paths) {
    if (path.link.flown_m.empty()) continue;
    g.longest_m = std::max(g.longest_m, path.link.flown_m.back());
    const int width = options.width_px - px(kLeft) - px(kRight);
    g.rsrp_panels.emplace_back(px(kLeft), px(y), width, px(kPanel));
    g.sinr_panels.emplace_back(px(kLeft), px(y + kPanel + kGap), width, px(kPanel));
    y += 2 * kPanel + kGap + kPathGap;
  }
  return g;
}

namespace {

void drawPanel(Canvas& c, const LinkProfileGeometry& g, const cv::Rect& panel,
               const PathToDraw& path, const std::vector<double>& values, double lo, double hi,
               std::optional<double> threshold, const std::string& axis) {
  const auto at = [&](double flown, double v) { return g.toPixel(panel, flown, v, lo, hi); };
  for (const auto& [from, to] : path.link.reliable) {
    const cv::Point a = at(from, hi), b = at(to, lo);
    c.fillTranslucent({a, {b.x, a.y}, b, {a.x, b.y}}, colour::kBluishGreen, 0.22);
  }
  const int ticks_reach = drawTicks(
      c, TickSide::kLeft, lo, hi, 4, kTextSize, [&](double v) { return at(0.0, v); },
      [&](cv::Point p) {
        c.line(p, {panel.br().x, p.y}, colour::kLightGrey, 1);
      });
  if (threshold) {
    c.dashedPolyline({at(0.0, *threshold), at(g.longest_m, *threshold)}, colour::kVermillion, 2.2,
                     6.0);
  }
  std::vector<cv::Point> points;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i])) points.push_back(at(path.link.flown_m[i], values[i]));
  c.polyline(points, seriesColour(path.colour_index), 2.0);
  // A handover: a black triangle hanging from the top edge; a failure: a vermillion one.
  const auto mark = [&](double flown_m, const cv::Scalar& colour) {
    const cv::Point top = at(flown_m, hi);
    c.fillTranslucent(
        {top + cv::Point(-c.px(5), 0), top + cv::Point(c.px(5), 0), top + cv::Point(0, c.px(8))},
        colour, 1.0);
  };
  for (double h : path.link.handovers_m) mark(h, colour::kBlack);
  for (double f : path.link.failures_m) mark(f, colour::kVermillion);
  c.rectangle(panel, colour::kBlack, 1.2);
  leftAxisTitle(c, axis, panel, 48, ticks_reach, kTextSize);
}

}  // namespace

cv::Mat drawLinkProfile(const RenderInput& input, const RenderOptions& options) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const LinkProfileGeometry g = linkProfileGeometry(input, options);
  const int bottom = g.sinr_panels.empty() ? static_cast<int>(std::lround(kTop * unit))
                                           : g.sinr_panels.back().br().y;
  Canvas c(options.width_px, bottom + static_cast<int>(std::lround(kBottom * unit)), unit);
  const OutageSpec& outage = input.scenario.metrics.outage;
  std::size_t k = 0;
  for (const PathToDraw& path : input.paths) {
    if (path.link.flown_m.empty()) continue;
    const cv::Rect& rsrp = g.rsrp_panels[k];
    const cv::Rect& sinr = g.sinr_panels[k++];
    c.text(path.label, {rsrp.x, rsrp.y - c.px(6)}, kTextSize, seriesColour(path.colour_index),
           Anchor::kLeft, false, true);
    drawPanel(c, g, rsrp, path, path.link.rsrp_dbm, g.rsrp_lo, g.rsrp_hi, outage.rsrp_dbm,
              "RSRP (dBm)");
    drawPanel(c, g, sinr, path, path.link.sinr_db, g.sinr_lo, g.sinr_hi, outage.sinr_db,
              "SINR (dB)");
    drawTicks(c, TickSide::kBelow, 0.0, g.longest_m / 1000.0, 8, kTextSize, [&](double km) {
      return g.toPixel(sinr, km * 1000.0, g.sinr_lo, g.sinr_lo, g.sinr_hi);
    });
  }
  c.text(input.scenario.name + ": the C2 link along each route (" + input.channel_model + ")",
         {c.px(kLeft), c.px(22)}, kTitleSize, colour::kBlack, Anchor::kLeft);
  c.text("shaded: reliable coverage; dashed: outage threshold; triangles: handovers",
         {c.px(kLeft), c.px(40)}, kTextSize, colour::kGrey, Anchor::kLeft);
  c.text("distance flown (km)", {options.width_px / 2, c.height() - c.px(10)}, kTextSize,
         colour::kBlack, Anchor::kCentre);
  return c.image();
}

}  // namespace skyroute
