#include "viz_render/map_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "viz_render/canvas.h"

namespace skyroute {

namespace {

// Layout units per figure: the image is 1000 units wide at scale 1.
constexpr double kFigureUnits = 1000.0;
constexpr double kLeft = 62, kRight = 118, kTop = 52, kBottom = 58;
constexpr double kLegendRow = 24;
constexpr double kTextSize = 11, kTitleSize = 14;

struct MapFigure {
  Canvas canvas;
  MapGeometry geometry;
};

// Sizes the figure for the scenario's map; `legend_rows` extra rows below the map.
MapFigure layoutMap(const Scenario& scenario, const RenderOptions& options, int legend_rows) {
  const double unit = options.width_px / kFigureUnits * options.scale;
  const double width_m = scenario.grid.cols() * scenario.grid.cellSize();
  const double height_m = scenario.grid.rows() * scenario.grid.cellSize();
  MapGeometry g;
  const int left = static_cast<int>(std::lround(kLeft * unit));
  const int right = static_cast<int>(std::lround(kRight * unit));
  const int plot_width = std::max(16, options.width_px - left - right);
  g.px_per_m = plot_width / width_m;
  const int plot_height = std::max(8, static_cast<int>(std::lround(height_m * g.px_per_m)));
  g.plot = {left, static_cast<int>(std::lround(kTop * unit)), plot_width, plot_height};
  const int legend_height =
      legend_rows > 0 ? static_cast<int>(std::lround((legend_rows * kLegendRow + 14) * unit)) : 0;
  const int height =
      g.plot.y + plot_height + static_cast<int>(std::lround(kBottom * unit)) + legend_height;
  g.legend = {left, g.plot.y + plot_height + static_cast<int>(std::lround(kBottom * unit)),
              plot_width, legend_height};
  return {Canvas(options.width_px, height, unit), g};
}

// The field resampled onto the plot's pixels (row 0 at the top, north).
cv::Mat fieldOnPlot(const CoverageField& field, const std::vector<float>& values,
                    const MapGeometry& g) {
  cv::Mat samples(field.rows, field.cols, CV_32F, const_cast<float*>(values.data()));
  cv::Mat north_up;
  cv::flip(samples, north_up, 0);
  const int full_width = static_cast<int>(std::lround(field.cols * field.sample_m * g.px_per_m));
  const int full_height = static_cast<int>(std::lround(field.rows * field.sample_m * g.px_per_m));
  cv::Mat resized;
  cv::resize(north_up, resized,
             cv::Size(std::max(full_width, g.plot.width), std::max(full_height, g.plot.height)), 0,
             0, cv::INTER_LINEAR);
  // The field may reach past the map's north and east edges by less than one sample.
  return resized(cv::Rect(0, resized.rows - g.plot.height, g.plot.width, g.plot.height)).clone();
}

void drawHeatmap(MapFigure& f, const CoverageField& field, const std::vector<float>& values,
                 double lighten) {
  MapGeometry& g = f.geometry;
  // The data range over the samples that have data.
  double lo = 0.0, hi = 0.0;
  const cv::Mat known_mask(1, static_cast<int>(values.size()), CV_8U,
                           const_cast<unsigned char*>(field.known.data()));
  cv::minMaxLoc(
      cv::Mat(1, static_cast<int>(values.size()), CV_32F, const_cast<float*>(values.data())), &lo,
      &hi, nullptr, nullptr, known_mask);
  g.field_min = lo;
  g.field_max = hi;
  const cv::Mat on_plot = fieldOnPlot(field, values, g);
  const double span = hi > lo ? hi - lo : 1.0;
  cv::Mat levels, coloured;
  on_plot.convertTo(levels, CV_8U, 255.0 / span, -lo * 255.0 / span);
  cv::applyColorMap(levels, coloured, cv::COLORMAP_VIRIDIS);
  if (lighten > 0.0) {
    cv::addWeighted(coloured, 1.0 - lighten, cv::Mat(coloured.size(), CV_8UC3, colour::kWhite),
                    lighten, 0.0, coloured);
  }
  // No data: light grey (the mask resampled like the field, so edges stay close).
  const std::vector<float> known_values(field.known.begin(), field.known.end());
  const cv::Mat known_on_plot = fieldOnPlot(field, known_values, g);
  coloured.setTo(colour::kLightGrey, known_on_plot < 0.5f);
  coloured.copyTo(f.canvas.image()(g.plot));
}

void drawColourBar(MapFigure& f, const FieldLayer& layer) {
  Canvas& c = f.canvas;
  MapGeometry& g = f.geometry;
  g.colour_bar = {g.plot.x + g.plot.width + c.px(22), g.plot.y, c.px(16), g.plot.height};
  const cv::Rect& bar = g.colour_bar;
  for (int row = 0; row < bar.height; ++row) {
    const double value =
        g.field_max - (g.field_max - g.field_min) * row / std::max(1, bar.height - 1);
    const cv::Vec3b v = viridis(value, g.field_min, g.field_max);
    cv::line(c.image(), {bar.x, bar.y + row}, {bar.x + bar.width - 1, bar.y + row},
             cv::Scalar(v[0], v[1], v[2]));
  }
  c.rectangle(bar, colour::kBlack, 1);
  drawTicks(c, TickSide::kRight, g.field_min, g.field_max, 6, kTextSize, [&](double t) {
    const int y = bar.y + static_cast<int>(std::lround(
                              (g.field_max - t) / (g.field_max - g.field_min) * (bar.height - 1)));
    return cv::Point(bar.x + bar.width, y);
  });
  c.text(layer.quantity + " (" + layer.unit + ")", {bar.x + bar.width / 2, bar.y - c.px(10)},
         kTextSize, colour::kBlack, Anchor::kCentre);
}

void drawNoFly(MapFigure& f, const Scenario& scenario) {
  Canvas& c = f.canvas;
  const Grid& grid = scenario.grid;
  const double cell = grid.cellSize();
  std::vector<char> blocked(static_cast<std::size_t>(grid.cellCount()), 0);
  for (const Cell& n : scenario.no_fly) blocked[static_cast<std::size_t>(grid.index(n))] = 1;
  const auto isBlocked = [&](int x, int y) {
    return grid.contains({x, y}) && blocked[static_cast<std::size_t>(grid.index({x, y}))] != 0;
  };
  const int hatch = c.px(7);
  const auto cellRect = [&](const Cell& n) {
    return cv::Rect(f.geometry.toPixel({n.x * cell, (n.y + 1) * cell}),
                    f.geometry.toPixel({(n.x + 1) * cell, n.y * cell}));
  };
  // Shade all no-fly cells in one blend, so neighbouring cells show no seams.
  cv::Mat shaded = c.image().clone();
  cv::Mat mask = cv::Mat::zeros(c.image().size(), CV_8UC1);
  for (const Cell& n : scenario.no_fly) cv::rectangle(mask, cellRect(n), 255, cv::FILLED);
  cv::addWeighted(c.image(), 0.35, cv::Mat(c.image().size(), CV_8UC3, colour::kGrey), 0.65, 0.0,
                  shaded);
  shaded.copyTo(c.image(), mask);
  for (const Cell& n : scenario.no_fly) {
    const cv::Rect r = cellRect(n);
    // Hatching at 45 degrees, phase tied to the image so neighbouring cells line up.
    for (int k = (r.x + r.y) / hatch * hatch; k <= r.br().x + r.br().y; k += hatch) {
      cv::Point a(k - r.y, r.y), b(k - r.br().y, r.br().y);
      if (cv::clipLine(r, a, b)) c.line(a, b, colour::kBlack, 0.8);
    }
    // Outline the region's edge only.
    if (!isBlocked(n.x, n.y + 1)) c.line(r.tl(), {r.br().x, r.y}, colour::kBlack, 1.2);
    if (!isBlocked(n.x, n.y - 1)) c.line({r.x, r.br().y}, r.br(), colour::kBlack, 1.2);
    if (!isBlocked(n.x - 1, n.y)) c.line(r.tl(), {r.x, r.br().y}, colour::kBlack, 1.2);
    if (!isBlocked(n.x + 1, n.y)) c.line({r.br().x, r.y}, r.br(), colour::kBlack, 1.2);
  }
}

void drawReliableZone(MapFigure& f, const std::vector<Disc>& zone) {
  const MapGeometry& g = f.geometry;
  // The mask reaches past the plot so that a zone cut by the map's edge gets no
  // outline along the edge; drawing into the plot's view clips it there.
  const int pad = f.canvas.px(8);
  cv::Mat mask = cv::Mat::zeros(g.plot.height + 2 * pad, g.plot.width + 2 * pad, CV_8UC1);
  for (const Disc& d : zone) {
    const cv::Point centre = g.toPixel(d.center) - g.plot.tl() + cv::Point(pad, pad);
    cv::circle(mask, centre, static_cast<int>(std::lround(d.radius_m * g.px_per_m)), 255,
               cv::FILLED);
  }
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(mask, outline, cv::RETR_LIST, cv::CHAIN_APPROX_NONE, cv::Point(-pad, -pad));
  cv::Mat plot = f.canvas.image()(g.plot);
  // A dark casing under a white line reads over every colour of the map.
  cv::drawContours(plot, outline, -1, colour::kBlack, f.canvas.px(3.2), cv::LINE_AA);
  cv::drawContours(plot, outline, -1, colour::kWhite, f.canvas.px(1.6), cv::LINE_AA);
}

constexpr std::size_t kMaxLabelledSites = 100;

void drawSites(MapFigure& f, const Scenario& scenario) {
  Canvas& c = f.canvas;
  const int r = c.px(7);
  // A city's hundreds of masts would be a carpet of names: beyond kMaxLabelledSites the
  // markers stand alone.
  const bool labelled = scenario.sites.size() <= kMaxLabelledSites;
  for (const Site& site : scenario.sites) {
    const cv::Point p = f.geometry.toPixel(site.position);
    const std::vector<cv::Point> triangle = {
        {p.x, p.y - r}, {p.x - r * 7 / 8, p.y + r / 2}, {p.x + r * 7 / 8, p.y + r / 2}};
    cv::fillPoly(c.image(), std::vector<std::vector<cv::Point>>{triangle}, colour::kWhite,
                 cv::LINE_AA);
    cv::polylines(c.image(), triangle, true, colour::kBlack, c.px(1.2), cv::LINE_AA);
    if (!labelled) continue;
    c.text(site.name, {p.x + r + c.px(2), p.y - r / 2}, kTextSize, colour::kBlack, Anchor::kLeft,
           /*halo=*/true, /*bold=*/true);
  }
}

void drawEndpoints(MapFigure& f, const Scenario& scenario) {
  Canvas& c = f.canvas;
  const cv::Point start = f.geometry.toPixel(scenario.grid.center(scenario.start));
  const cv::Point goal = f.geometry.toPixel(scenario.grid.center(scenario.goal));
  const int r = c.px(7);
  cv::circle(c.image(), start, r, colour::kBluishGreen, cv::FILLED, cv::LINE_AA);
  cv::circle(c.image(), start, r, colour::kBlack, c.px(1.5), cv::LINE_AA);
  c.rectangle({goal.x - r, goal.y - r, 2 * r, 2 * r}, colour::kVermillion, -1);
  c.rectangle({goal.x - r, goal.y - r, 2 * r, 2 * r}, colour::kBlack, 1.5);
  c.text("take-off", {start.x + r + c.px(3), start.y + r + c.px(9)}, kTextSize, colour::kBlack,
         Anchor::kLeft, true, true);
  c.text("destination", {goal.x - r - c.px(3), goal.y + r + c.px(9)}, kTextSize, colour::kBlack,
         Anchor::kRight, true, true);
}

void drawAxes(MapFigure& f, const Scenario& scenario) {
  Canvas& c = f.canvas;
  const MapGeometry& g = f.geometry;
  c.rectangle(g.plot, colour::kBlack, 1.2);
  const double width_km = scenario.grid.cols() * scenario.grid.cellSize() / 1000.0;
  const double height_km = scenario.grid.rows() * scenario.grid.cellSize() / 1000.0;
  drawTicks(c, TickSide::kBelow, 0.0, width_km, 10, kTextSize, [&](double t) {
    return g.toPixel({t * 1000.0, 0.0});
  });
  const int ticks_reach =
      drawTicks(c, TickSide::kLeft, 0.0, height_km, 6, kTextSize, [&](double t) {
        return g.toPixel({0.0, t * 1000.0});
      });
  c.text("x (km east)", {g.plot.x + g.plot.width / 2, g.plot.br().y + c.px(40)}, kTextSize,
         colour::kBlack, Anchor::kCentre);
  leftAxisTitle(c, "y (km north)", g.plot, 44, ticks_reach, kTextSize);
}

void drawScaleBar(MapFigure& f, const Scenario& scenario) {
  Canvas& c = f.canvas;
  const double width_m = scenario.grid.cols() * scenario.grid.cellSize();
  double length_m = 10.0;
  for (const double candidate : {10.0, 20.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0,
                                 5000.0, 10000.0, 20000.0, 50000.0}) {
    if (candidate <= width_m / 6.0) length_m = candidate;
  }
  const cv::Point a(f.geometry.plot.x + c.px(14), f.geometry.plot.br().y - c.px(14));
  const cv::Point b(a.x + static_cast<int>(std::lround(length_m * f.geometry.px_per_m)), a.y);
  c.line(a, b, colour::kBlack, 5);
  c.line(a, b, colour::kWhite, 2.5);
  const std::string label =
      length_m >= 1000.0 ? formatted("%g km", length_m / 1000.0) : formatted("%g m", length_m);
  c.text(label, {(a.x + b.x) / 2, a.y - c.px(7)}, kTextSize, colour::kBlack, Anchor::kCentre, true);
}

void drawTitle(MapFigure& f, const std::string& title) {
  // Narrow (tall) maps get a smaller title, so it ends before the colour bar's label.
  const int room = f.geometry.plot.width + f.canvas.px(10);
  const int width = f.canvas.textSize(title, kTitleSize, true).width;
  const double size = width > room ? kTitleSize * room / width : kTitleSize;
  f.canvas.text(title, {f.geometry.plot.x, f.canvas.px(30)}, size, colour::kBlack, Anchor::kLeft,
                false, true);
}

std::string modelTitle(const RenderInput& input) {
  return formatted("at %g m", input.scenario.altitude_m) + ", channel model '" +
         input.channel_model + "'";
}

MapFigure mapWithField(const RenderInput& input, const FieldLayer& layer,
                       const RenderOptions& options, int legend_rows, double lighten) {
  MapFigure f = layoutMap(input.scenario, options, legend_rows);
  drawHeatmap(f, input.coverage, *layer.values, lighten);
  drawColourBar(f, layer);
  drawNoFly(f, input.scenario);
  drawReliableZone(f, input.coverage.reliable_zone);
  drawAxes(f, input.scenario);
  drawScaleBar(f, input.scenario);
  return f;
}

std::vector<cv::Point> pathPixels(const MapGeometry& g, const Grid& grid,
                                  const std::vector<Cell>& cells) {
  std::vector<cv::Point> points;
  for (const Cell& cell : cells) {
    const cv::Point p = g.toPixel(grid.center(cell));
    if (points.empty() || points.back() != p) points.push_back(p);
  }
  return points;
}

}  // namespace

cv::Point MapGeometry::toPixel(Point p) const {
  return {plot.x + static_cast<int>(std::lround(p.x * px_per_m)),
          plot.y + plot.height - static_cast<int>(std::lround(p.y * px_per_m))};
}

cv::Mat drawCoverageMap(const RenderInput& input, const FieldLayer& layer,
                        const RenderOptions& options, MapGeometry* geometry) {
  MapFigure f = mapWithField(input, layer, options, 0, 0.0);
  drawSites(f, input.scenario);
  drawEndpoints(f, input.scenario);
  drawTitle(f, input.scenario.name + ": " + layer.quantity + " " + modelTitle(input) +
                   ", reliable zone outlined");
  if (geometry) *geometry = f.geometry;
  return f.canvas.image();
}

namespace {

// A path's row of the legend: its length, coverage, handovers and how many seeds share it.
std::string legendText(const PathToDraw& path) {
  std::string text = path.label + ": " + formatted("%.2f km", path.length_km) + ", " +
                     formatted("%.1f %% in reliable coverage", 100.0 * path.coverage_reliability);
  if (path.handovers >= 0) {
    text +=
        ", " + std::to_string(path.handovers) + (path.handovers == 1 ? " handover" : " handovers");
  }
  if (path.seeds_total > 1) {
    text += "; path of " + std::to_string(path.seeds_sharing) + " of " +
            std::to_string(path.seeds_total) + " seeds" +
            (path.other_paths.empty() ? "" : ", the others faint");
  }
  if (!path.reached_goal) text += ", does NOT reach the destination";
  return text;
}

}  // namespace

cv::Mat drawPathsMap(const RenderInput& input, const RenderOptions& options,
                     MapGeometry* geometry) {
  const FieldLayer rsrp{"RSRP", "dBm", &input.coverage.rsrp};
  MapFigure f = mapWithField(input, rsrp, options, static_cast<int>(input.paths.size()), 0.45);
  Canvas& c = f.canvas;
  const Grid& grid = input.scenario.grid;
  // The first path is drawn widest and the others inside it, so paths that share cells
  // stay visible as nested stripes.
  for (std::size_t i = 0; i < input.paths.size(); ++i) {
    const PathToDraw& path = input.paths[i];
    const cv::Scalar line_colour = seriesColour(path.colour_index);
    for (const auto& other : path.other_paths) {
      c.polyline(pathPixels(f.geometry, grid, other), line_colour, 1.2);
    }
  }
  for (std::size_t i = 0; i < input.paths.size(); ++i) {
    const PathToDraw& path = input.paths[i];
    const double width = std::max(2.0, 8.0 - 2.5 * static_cast<double>(i));
    std::vector<cv::Point> points = pathPixels(f.geometry, grid, path.cells);
    if (!path.points.empty()) {
      points.clear();
      for (const Point p : path.points) points.push_back(f.geometry.toPixel(p));
    }
    const cv::Scalar line_colour = seriesColour(path.colour_index);
    if (line_colour != colour::kBlack) c.polyline(points, colour::kBlack, width + 1.6);
    c.polyline(points, line_colour, width);
  }
  drawSites(f, input.scenario);  // on top, so no path hides a site's name
  drawEndpoints(f, input.scenario);
  // The legend: one row per path with its length and coverage reliability.
  const cv::Rect& legend = f.geometry.legend;
  for (std::size_t i = 0; i < input.paths.size(); ++i) {
    const PathToDraw& path = input.paths[i];
    const int y = legend.y + c.px(kLegendRow * static_cast<double>(i) + 8);
    const double width = std::max(2.0, 8.0 - 2.5 * static_cast<double>(i));
    const cv::Scalar line_colour = seriesColour(path.colour_index);
    if (line_colour != colour::kBlack) {
      c.line({legend.x, y}, {legend.x + c.px(40), y}, colour::kBlack, width + 1.6);
    }
    c.line({legend.x, y}, {legend.x + c.px(40), y}, line_colour, width);
    const std::string text = legendText(path);
    // A long entry is set smaller rather than cut at the image's edge.
    const int room = c.width() - legend.x - c.px(52) - c.px(8);
    const int text_width = c.textSize(text, kTextSize).width;
    c.text(text, {legend.x + c.px(52), y + c.px(kTextSize / 2)},
           text_width > room ? kTextSize * room / text_width : kTextSize, colour::kBlack);
  }
  drawTitle(f, input.scenario.name + ": greedy paths over RSRP " + modelTitle(input));
  if (geometry) *geometry = f.geometry;
  return f.canvas.image();
}

}  // namespace skyroute
