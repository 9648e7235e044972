// The figures: pixels at known places (a site's marker, a path's colour along its cells,
// the colour bar's ends against the data range, the legend), image sizes, the curve
// statistics by hand, and a tiny scenario against committed golden PNGs.
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "common/stats.h"
#include "viz_render/canvas.h"
#include "viz_render/curve_figure.h"
#include "viz_render/front_figure.h"
#include "viz_render/link_profile_figure.h"
#include "viz_render/map_figure.h"
#include "viz_render/profile_figure.h"
#include "viz_render/render.h"

namespace skyroute {
namespace {

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";
const std::string kGolden = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/golden/";

cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<unsigned char>(s[0]), static_cast<unsigned char>(s[1]),
          static_cast<unsigned char>(s[2])};
}

bool near(const cv::Vec3b& a, const cv::Vec3b& b, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(a[k]) - int(b[k])) > tolerance) return false;
  return true;
}

// A path of the small map that stays away from its sites' markers and labels.
const std::vector<Cell> kKnownPath = {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 2},  {5, 3}, {5, 4},
                                      {6, 4}, {7, 4}, {8, 4}, {9, 4}, {10, 4}, {11, 4}};

RenderInput smallInput() {
  RenderInput input;
  input.scenario = loadScenario(kSmall);
  const auto model = makeChannelModel(input.scenario);
  input.channel_model = model->name();
  input.coverage = sampleCoverage(input.scenario, *model, 25.0);
  PathToDraw path;
  path.label = "Q-learning";
  path.cells = kKnownPath;
  path.length_km = 3.1;
  path.coverage_reliability = 0.5;
  path.reached_goal = true;
  input.paths.push_back(path);
  CurvesToDraw curves;
  curves.label = "Q-learning";
  for (int seed = 0; seed < 3; ++seed) {
    std::vector<double> returns;
    for (int e = 0; e < 200; ++e) returns.push_back(-400.0 * std::exp(-e / 30.0) + 4.0 - seed);
    curves.returns_by_seed.push_back(returns);
  }
  input.curves.push_back(curves);
  input.optimal_return = 4.8;
  return input;
}

TEST(CurveStatistics, MovingAverageIsTrailingAndShortAtTheStart) {
  EXPECT_EQ(movingAverage({1, 2, 3, 4}, 2), (std::vector<double>{1, 1.5, 2.5, 3.5}));
  EXPECT_EQ(movingAverage({4, 8}, 5), (std::vector<double>{4, 6}));
  EXPECT_EQ(smoothingWindow(3000), 60);
  EXPECT_EQ(smoothingWindow(20), 1);
}

TEST(CurveStatistics, BandIsTheStudentIntervalAcrossSeeds) {
  CurvesToDraw curves{"a", 0, {{0.0, 2.0}, {2.0, 4.0}}};
  const CurveSummary s = summariseCurves(curves, 1);
  EXPECT_EQ(s.raw_mean, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(s.smooth_mean, (std::vector<double>{1.0, 3.0}));
  // Two seeds: sd = sqrt(2), half-width = t(0.975, 1) * sqrt(2) / sqrt(2) = 12.706.
  EXPECT_NEAR(s.band_high[0] - s.smooth_mean[0], studentT975(1), 1e-12);
  EXPECT_NEAR(studentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(s.band_low[1], 3.0 - studentT975(1), 1e-12);
}

TEST(Ticks, AreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(niceTicks(0.0, 3.0, 10), (std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3}));
  EXPECT_EQ(niceTicks(-83.0, -62.0, 6), (std::vector<double>{-80, -75, -70, -65}));
  EXPECT_EQ(tickLabel(0.5, 0.5), "0.5");
  EXPECT_EQ(tickLabel(-75.0, 5.0), "-75");
}

TEST(CoverageMap, SiteMarkersSitOnTheSitesAndTheColourBarSpansTheData) {
  const RenderInput input = smallInput();
  MapGeometry g;
  const RenderOptions options{1600, 1.0};
  const cv::Mat image = drawCoverageMap(input, {"RSRP", "dBm", &input.coverage.rsrp}, options, &g);
  EXPECT_EQ(image.cols, 1600);
  EXPECT_EQ(image.rows, g.plot.br().y + 93);  // the bottom margin: 58 units of 1.6 px
  // 3 km of map across the plot.
  EXPECT_NEAR(g.px_per_m * 3000.0, g.plot.width, 1e-9);
  for (const Site& site : input.scenario.sites) {
    const cv::Point p = g.toPixel(site.position);
    EXPECT_EQ(image.at<cv::Vec3b>(p), bgr(colour::kWhite)) << site.name;
  }
  const cv::Point start = g.toPixel(input.scenario.grid.center(input.scenario.start));
  const cv::Point goal = g.toPixel(input.scenario.grid.center(input.scenario.goal));
  EXPECT_EQ(image.at<cv::Vec3b>(start), bgr(colour::kBluishGreen));
  EXPECT_EQ(image.at<cv::Vec3b>(goal), bgr(colour::kVermillion));

  const auto [lo, hi] = std::minmax_element(input.coverage.rsrp.begin(), input.coverage.rsrp.end());
  EXPECT_DOUBLE_EQ(g.field_min, *lo);
  EXPECT_DOUBLE_EQ(g.field_max, *hi);
  const int x = g.colour_bar.x + g.colour_bar.width / 2;
  EXPECT_TRUE(near(image.at<cv::Vec3b>(g.colour_bar.y + 3, x), viridis(*hi, *lo, *hi), 6));
  EXPECT_TRUE(near(image.at<cv::Vec3b>(g.colour_bar.br().y - 4, x), viridis(*lo, *lo, *hi), 6));
  // Away from every marker the map shows the field's colour at that place.
  const Point far_corner{2987.5, 12.5};  // the south-east sample
  const double value = input.coverage.rsrp[input.coverage.index(input.coverage.cols - 1, 0)];
  EXPECT_EQ(far_corner.x, input.coverage.at(input.coverage.cols - 1, 0).x);
  EXPECT_TRUE(near(image.at<cv::Vec3b>(g.toPixel(far_corner) + cv::Point(-3, -3)),
                   viridis(value, *lo, *hi), 12));
}

TEST(PathsMap, APathIsDrawnInItsColourAlongItsCellsWithALegend) {
  const RenderInput input = smallInput();
  MapGeometry g;
  const cv::Mat image = drawPathsMap(input, {1600, 1.0}, &g);
  const Grid& grid = input.scenario.grid;
  const cv::Vec3b orange = bgr(colour::kOrange);
  for (std::size_t i = 1; i + 1 < kKnownPath.size(); ++i) {
    const Point a = grid.center(kKnownPath[i]), b = grid.center(kKnownPath[i + 1]);
    const cv::Point mid = g.toPixel({(a.x + b.x) / 2, (a.y + b.y) / 2});
    EXPECT_EQ(image.at<cv::Vec3b>(mid), orange) << "between cells " << i << " and " << i + 1;
  }
  // A cell the path does not visit shows no path colour.
  EXPECT_NE(image.at<cv::Vec3b>(g.toPixel(grid.center({2, 4}))), orange);
  // The legend below the map: the path's swatch, then its text.
  ASSERT_GT(g.legend.height, 0);
  EXPECT_EQ(image.at<cv::Vec3b>(g.legend.y + static_cast<int>(8 * 1.6),
                                g.legend.x + static_cast<int>(20 * 1.6)),
            orange);
  const cv::Mat text = image(cv::Rect(g.legend.x + 90, g.legend.y, 400, g.legend.height));
  EXPECT_GT(cv::countNonZero(text.reshape(1) < 100), 200);  // dark text pixels
}

TEST(LearningCurves, TheMovingAverageAndTheOptimumAreWhereTheyBelong) {
  const RenderInput input = smallInput();
  CurveFigureGeometry g;
  const cv::Mat image = drawLearningCurves(input, {1200, 1.0}, &g);
  EXPECT_EQ(image.cols, 1200);
  EXPECT_EQ(image.rows, 1080);
  EXPECT_EQ(g.full.x_max, 200.0);
  EXPECT_EQ(g.zoom.x_min, 100.0);
  const CurveSummary s = summariseCurves(input.curves[0], smoothingWindow(200));
  // Early in the full panel (clear of the legend), the strong line is the series colour.
  for (const int e : {10, 20, 30}) {
    EXPECT_EQ(image.at<cv::Vec3b>(g.full.toPixel(e + 1, s.smooth_mean[e])), bgr(colour::kOrange))
        << "episode " << e;
  }
  // The zoomed panel holds the optimum and the late curve, not the early returns.
  EXPECT_LT(g.zoom.y_min, s.band_low[100]);
  EXPECT_GT(g.zoom.y_max, 4.8);
  EXPECT_GT(g.zoom.y_min, -20.0);
  int black = 0;
  for (int x = g.zoom.plot.x + 5; x < g.zoom.plot.x + 200; ++x) {
    black += image.at<cv::Vec3b>(g.zoom.toPixel(0, 4.8).y, x) == bgr(colour::kBlack);
  }
  EXPECT_GT(black, 40);   // dashes
  EXPECT_LT(black, 190);  // and gaps
}

// Compares with a committed golden image; SKYROUTE_UPDATE_GOLDEN=1 rewrites it.
void expectMatchesGolden(const cv::Mat& image, const std::string& name) {
  const std::string path = kGolden + name;
  if (std::getenv("SKYROUTE_UPDATE_GOLDEN")) writePng(image, path);
  const cv::Mat golden = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(golden.empty()) << path;
  ASSERT_EQ(golden.size(), image.size()) << name;
  cv::Mat diff;
  cv::absdiff(golden, image, diff);
  const double mean = cv::mean(diff.reshape(1))[0];
  const int far = cv::countNonZero(diff.reshape(1) > 48);
  EXPECT_LT(mean, 1.0) << name;
  EXPECT_LT(far, static_cast<int>(diff.total() / 200)) << name;
}

TEST(Golden, SmallScenarioFiguresMatchTheCommittedImages) {
  const RenderInput input = smallInput();
  const RenderOptions options{600, 1.0};
  expectMatchesGolden(drawPathsMap(input, options), "small_paths.png");
  expectMatchesGolden(drawCoverageMap(input, {"SINR", "dB", &input.coverage.sinr}, options),
                      "small_coverage_sinr.png");
  expectMatchesGolden(drawLearningCurves(input, options), "small_learning_curves.png");
}

TEST(RenderFigures, WritesEveryImageAndSaysWhatIsMissing) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("skyroute_render_" + std::to_string(::getpid()));
  RenderInput input = smallInput();
  RenderReport report = renderFigures(input, {640, 1.0}, dir.string());
  EXPECT_EQ(report.written.size(), 5u);
  ASSERT_EQ(report.missing.size(), 1u);  // these paths carry no link trace
  EXPECT_EQ(report.missing[0], "link_profile.png: the paths' links were not measured");
  input.paths[0].link.flown_m = {0.0, 100.0};
  input.paths[0].link.rsrp_dbm = input.paths[0].link.sinr_db = {-80.0, -81.0};
  std::filesystem::remove_all(dir);
  report = renderFigures(input, {640, 1.0}, dir.string());
  EXPECT_EQ(report.written.size(), 6u);
  EXPECT_TRUE(report.missing.empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "link_profile.png"));
  const cv::Mat paths = cv::imread((dir / "paths.png").string());
  EXPECT_EQ(paths.cols, 640);
  input.paths.clear();
  input.curves.clear();
  std::filesystem::remove_all(dir);
  report = renderFigures(input, {640, 1.0}, dir.string());
  EXPECT_EQ(report.written.size(), 3u);
  ASSERT_EQ(report.missing.size(), 2u);
  EXPECT_EQ(report.missing[0], "paths.png: the run has no greedy paths yet");
  EXPECT_FALSE(std::filesystem::exists(dir / "paths.png"));
  std::filesystem::remove_all(dir);
}

// The link profile: per path an RSRP and a SINR panel over the distance flown, the
// reliable stretch shaded, the outage threshold dashed, the handover a black triangle and
// a radio link failure a vermillion one.
TEST(LinkProfileFigure, ShadesTheReliableStretchAndDrawsTheLinkTheThresholdAndTheHandover) {
  RenderInput input = smallInput();
  input.paths.resize(1);
  LinkTrace& link = input.paths[0].link;
  for (int i = 0; i <= 10; ++i) {
    link.flown_m.push_back(100.0 * i);
    link.rsrp_dbm.push_back(-85.0);
    link.sinr_db.push_back(5.0);
  }
  link.reliable = {{0.0, 500.0}};
  link.handovers_m = {700.0};
  link.failures_m = {900.0};
  input.scenario.metrics.outage.sinr_db = -5.0;
  const RenderOptions options{800, 1.0};
  const cv::Mat image = drawLinkProfile(input, options);
  const LinkProfileGeometry g = linkProfileGeometry(input, options);
  ASSERT_EQ(g.sinr_panels.size(), 1u);
  EXPECT_EQ(g.sinr_lo, -10.0);  // -5 dB threshold and 5 dB link, to whole tens
  EXPECT_EQ(g.sinr_hi, 10.0);
  EXPECT_EQ(g.rsrp_lo, -90.0);
  EXPECT_EQ(g.rsrp_hi, -80.0);
  const cv::Rect& sinr = g.sinr_panels[0];
  const auto at = [&](double flown, double db) {
    return image.at<cv::Vec3b>(g.toPixel(sinr, flown, db, g.sinr_lo, g.sinr_hi));
  };
  EXPECT_EQ(at(300.0, 5.0), bgr(seriesColour(input.paths[0].colour_index)));  // the link
  // Shaded (green over white) in the reliable stretch, white after it.
  const cv::Vec3b shaded = at(250.0, -7.5), plain = at(850.0, -7.5);
  EXPECT_EQ(plain, bgr(colour::kWhite));
  EXPECT_LT(shaded[2], 230);  // less red than white: green blended in
  EXPECT_GT(shaded[1], shaded[2]);
  // The threshold: vermillion dashes along -5 dB.
  int dashes = 0;
  const int y = g.toPixel(sinr, 0.0, -5.0, g.sinr_lo, g.sinr_hi).y;
  for (int x = sinr.x + 2; x < sinr.br().x - 2; ++x) {
    bool on = false;  // anti-aliased: the line's core on one of three rows
    for (int dy = -1; dy <= 1; ++dy)
      on = on || near(image.at<cv::Vec3b>(y + dy, x), bgr(colour::kVermillion), 40);
    dashes += on ? 1 : 0;
  }
  EXPECT_GT(dashes, sinr.width / 4);
  EXPECT_LT(dashes, sinr.width);  // dashed, not solid
  // The handover's triangle hangs from the top edge at 700 m.
  const cv::Point top = g.toPixel(sinr, 700.0, g.sinr_hi, g.sinr_lo, g.sinr_hi);
  EXPECT_EQ(image.at<cv::Vec3b>(top + cv::Point(0, 3)), bgr(colour::kBlack));
  EXPECT_NE(image.at<cv::Vec3b>(g.toPixel(sinr, 400.0, g.sinr_hi, g.sinr_lo, g.sinr_hi) +
                                cv::Point(0, 3)),
            bgr(colour::kBlack));
  const cv::Point failure = g.toPixel(sinr, 900.0, g.sinr_hi, g.sinr_lo, g.sinr_hi);
  EXPECT_EQ(image.at<cv::Vec3b>(failure + cv::Point(0, 3)), bgr(colour::kVermillion));
}

// The sweep's front: a point where it belongs, filled, a dominated one hollow (white in
// its middle, its colour on the ring), in panels side by side.
TEST(FrontFigure, PointsSitWhereTheyBelongAndDominatedOnesAreHollow) {
  FrontPlot plot;
  plot.x_label = "coverage reliability (%)";
  plot.y_label = "route length (km)";
  plot.series.push_back(
      {"exact optimum", -1, true, {{70, 12, 0, 0, false}, {80, 13, 0, 0, false}}});
  plot.series.push_back({"Q-learning", 0, false, {{60, 12.5, 2, 0.2, true}}});
  const std::vector<FrontPlot> plots = {plot, plot};
  const RenderOptions options{1000, 1.0};
  const cv::Mat image = drawFronts(plots, "test", options);
  const FrontGeometry left = frontGeometry(plots, 0, options),
                      right = frontGeometry(plots, 1, options);
  EXPECT_LT(left.panel.br().x, right.panel.x);
  EXPECT_DOUBLE_EQ(left.x_lo, 58.0 - 22.0 / 20.0);  // the data and its bars, padded by 1/20
  EXPECT_EQ(image.at<cv::Vec3b>(left.toPixel(70, 12)), bgr(colour::kBlack));
  EXPECT_EQ(image.at<cv::Vec3b>(left.toPixel(75, 12.5)), bgr(colour::kBlack));  // the curve
  const cv::Point hollow = left.toPixel(60, 12.5);
  EXPECT_EQ(image.at<cv::Vec3b>(hollow), bgr(colour::kWhite));
  EXPECT_TRUE(near(image.at<cv::Vec3b>(hollow + cv::Point(5, 0)), bgr(seriesColour(0)), 60));
}

// Over altitude layers the paths figure gains the altitude profile: the same map, and
// under it each path's height against the distance flown, climbs as vertical steps.
TEST(AltitudeProfile, IsDrawnUnderThePathsMapAlongEachPath) {
  RenderInput input = smallInput();
  input.scenario.altitudes_m = {20.0, 50.0, 80.0};
  std::vector<Cell>& cells = input.paths[0].cells;
  for (std::size_t i = 4; i < cells.size(); ++i) cells[i].z = 1;  // climbs after 4 cells
  cells.insert(cells.begin() + 4, Cell{cells[3].x, cells[3].y, 1});
  const auto profile = altitudeProfile(input.scenario, cells);
  const double cell = input.scenario.grid.cellSize();
  ASSERT_EQ(profile.size(), cells.size());
  EXPECT_EQ(profile[0], (std::pair<double, double>{0.0, 20.0}));
  EXPECT_EQ(profile[3], (std::pair<double, double>{3 * cell, 20.0}));
  EXPECT_EQ(profile[4], (std::pair<double, double>{3 * cell, 50.0}));  // the climb: no ground
  EXPECT_NEAR(profile[5].first, 3 * cell + std::sqrt(2.0) * cell, 1e-9);

  const auto dir =
      std::filesystem::temp_directory_path() / ("skyroute_profile_" + std::to_string(::getpid()));
  renderFigures(input, {640, 1.0}, dir.string());
  const cv::Mat with_profile = cv::imread((dir / "paths.png").string());
  const cv::Mat map = drawPathsMap(input, {640, 1.0});
  ASSERT_GT(with_profile.rows, map.rows);
  const cv::Mat panel = with_profile.rowRange(map.rows, with_profile.rows);
  // The path's colour on the panel: at 20 m near its start, at 50 m near its end.
  const cv::Vec3b orange = bgr(seriesColour(0));
  int at20 = 0, at50 = 0;
  for (int y = 0; y < panel.rows; ++y) {
    for (int x = 0; x < panel.cols; ++x) {
      if (!near(panel.at<cv::Vec3b>(y, x), orange, 30)) continue;
      (y > panel.rows / 2 ? at20 : at50) += 1;
    }
  }
  EXPECT_GT(at20, 0);
  EXPECT_GT(at50, at20);  // most of the route flies at 50 m
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skyroute
