// Every registered channel model against the same conformance rules (same seed same
// values, probabilities in [0, 1], mean path loss not falling with distance, finite
// values over the whole map), the TR 36.777 models against values worked out by hand
// from the TR's tables, shadowing statistics, interference by hand, and the fit
// against synthetic measurements with known coefficients.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "cellular_channel/interference.h"
#include "cellular_channel/measured_map_model.h"
#include "cellular_channel/shadowing.h"
#include "cellular_channel/tr36777_model.h"
#include "common/rng.h"
#include "tests/cellular_channel/drive_test_log.h"

namespace skyroute {
namespace {

const std::string kSmall = std::string(SKYROUTE_SOURCE_DIR) + "/tests/data/small.yaml";

// The generated drive-test log of drive_test_log.h, written once per test process.
std::filesystem::path generatedLogs() {
  static const std::filesystem::path dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("skyroute_logs_" + std::to_string(::getpid()));
    test::writeDriveTestLogs(d);
    return d;
  }();
  return dir;
}

// The small map under `model`, with shadowing on where the model has it.
Scenario smallWith(const std::string& model) {
  std::ifstream in(kSmall);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (model == "measured_map")
    return parseScenario(test::withMeasuredMap(text, generatedLogs()), kSmall);
  text += "channel:\n  model: " + model + "\n";
  if (model.rfind("tr36777", 0) == 0 || model == "empirical_fit") {
    text += "  parameters: {shadowing: {enabled: true, decorrelation_m: 50, seed: 7}}\n";
  }
  return parseScenario(text, kSmall);
}

class EveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModel, TheSameScenarioGivesTheSameValues) {
  const Scenario s = smallWith(GetParam());
  const auto a = makeChannelModel(s);
  const auto b = makeChannelModel(s);
  EXPECT_EQ(a->name(), GetParam());
  for (const Point p : {Point{10, 10}, Point{777.7, 333.3}, Point{2999, 1499}}) {
    for (int site = 0; site < 3; ++site) {
      const LinkMeasurement x = a->link(s.sites, site, p, 80.0);
      const LinkMeasurement y = b->link(s.sites, site, p, 80.0);
      EXPECT_EQ(x.rsrp_dbm, y.rsrp_dbm);
      EXPECT_EQ(x.rsrq_db, y.rsrq_db);
    }
  }
}

TEST_P(EveryModel, ProbabilitiesAreProbabilitiesAndPathLossGrowsWithDistance) {
  const Scenario s = smallWith(GetParam());
  const auto model = makeChannelModel(s);
  for (const double h : {1.5, 10.0, 22.5, 30.0, 80.0, 150.0, 300.0}) {
    double previous = -1e9;
    for (double d = 0.0; d <= 5000.0; d += 7.0) {
      const ChannelModel::Budget b = model->budget(s.sites[0], d, h);
      if (!std::isnan(b.los_probability)) {
        EXPECT_GE(b.los_probability, 0.0) << "h " << h << " d " << d;
        EXPECT_LE(b.los_probability, 1.0) << "h " << h << " d " << d;
      }
      // Measurements follow no distance law: the measured map states no path loss.
      if (GetParam() == "measured_map") continue;
      ASSERT_FALSE(std::isnan(b.path_loss_db)) << "every model states its mean path loss";
      EXPECT_GE(b.path_loss_db, previous - 1e-9) << "h " << h << " d " << d;
      previous = b.path_loss_db;
    }
  }
}

TEST_P(EveryModel, EveryValueOverTheMapIsFinite) {
  const Scenario s = smallWith(GetParam());
  const auto model = makeChannelModel(s);
  const RadioMap radio = buildRadioMap(s, *model);
  for (const LinkMeasurement& l : radio.links) {
    EXPECT_TRUE(std::isfinite(l.rsrp_dbm) && std::isfinite(l.rsrq_db));
  }
  const CoverageField field = sampleCoverage(s, *model, 50.0);
  for (std::size_t i = 0; i < field.rsrp.size(); ++i) {
    ASSERT_TRUE(std::isfinite(field.rsrp[i]) && std::isfinite(field.rsrq[i]) &&
                std::isfinite(field.sinr[i]))
        << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryModel, ::testing::ValuesIn(channelModelNames()));

struct HandValue {
  AerialScenario scenario;
  double h, d;
  double p_los, pl_los, pl_nlos, sigma_los;
};

// Worked out from TR 36.777 Tables B-1 to B-3 at fc = 1.8 GHz, h_BS = 25 m.
const HandValue kHandValues[] = {
    {AerialScenario::kUma, 80, 500, 0.93001813506005, 92.54024787089803, 108.33050945979579,
     2.736594779323626},
    {AerialScenario::kRma, 80, 500, 1.0, 92.86058971321131, 92.86058971321131, 2.906892163092668},
    {AerialScenario::kUmi, 80, 500, 0.49566921612751147, 93.54496674298123, 115.13949659827519,
     2.246644820586108},
    {AerialScenario::kUma, 150, 1000, 1.0, 99.17951731131477, 112.45289005608355,
     1.724115846342292},
    {AerialScenario::kRma, 150, 1000, 1.0, 97.61455611470447, 97.61455611470447,
     2.1066194900774335},
    {AerialScenario::kUmi, 150, 1000, 0.31779384487761764, 99.5625589817766, 117.58033113146767, 2},
    {AerialScenario::kUma, 40, 300, 0.9188431902199212, 87.61404590011311, 106.23418243036623,
     3.563397224007116},
    {AerialScenario::kRma, 40, 300, 1.0, 89.61852077232342, 91.22780584359644, 3.4941303760720217},
    {AerialScenario::kUmi, 40, 300, 0.5184261679923183, 89.14877902255641, 114.37333331061562,
     3.351600230178197},
    // Below the aerial band, TR 38.901 UMa (h_E = 1 m, before the breakpoint of 5.19 km).
    {AerialScenario::kUma, 10, 200, 0.12804773002754427, 83.75490668254785, 103.51730297321275,
     4.0},
};

TEST(Tr36777, MatchesTheTablesWorkedOutByHand) {
  const Tr36777Parameters p;
  for (const HandValue& v : kHandValues) {
    SCOPED_TRACE("scenario " + std::to_string(int(v.scenario)) + " h " + std::to_string(v.h) +
                 " d " + std::to_string(v.d));
    EXPECT_NEAR(tr36777::losProbability(v.scenario, v.d, v.h), v.p_los, 1e-12);
    EXPECT_NEAR(tr36777::pathLossLos(v.scenario, v.d, v.h, 25.0, 1.8, p), v.pl_los, 1e-9);
    EXPECT_NEAR(tr36777::pathLossNlos(v.scenario, v.d, v.h, 25.0, 1.8, p), v.pl_nlos, 1e-9);
    EXPECT_NEAR(tr36777::shadowSigmaLos(v.scenario, v.h), v.sigma_los, 1e-12);
  }
  EXPECT_EQ(tr36777::shadowSigmaNlos(AerialScenario::kUmi, 80.0), 8.0);
  EXPECT_EQ(tr36777::shadowSigmaNlos(AerialScenario::kRma, 5.0), 8.0);
}

TEST(Tr36777, TheMeanPathLossWeighsLosAndNlosInPower) {
  Scenario s = smallWith("tr36777_uma_av");
  s.channel.parameters.reset();  // no shadowing
  const auto model = makeChannelModel(s);
  Site site{"x", {0, 0}, 25.0, 46.0, 1800.0, {}};
  const double p = 0.93001813506005;
  const double expected = -10 * std::log10(p * std::pow(10, -92.54024787089803 / 10) +
                                           (1 - p) * std::pow(10, -108.33050945979579 / 10));
  EXPECT_NEAR(model->budget(site, 500, 80).path_loss_db, expected, 1e-9);
  // RSRP: 46 dBm over 600 subcarriers, minus that loss.
  EXPECT_NEAR(model->link({site}, 0, {500, 0}, 80).rsrp_dbm, 46 - 10 * std::log10(600.0) - expected,
              1e-9);
}

TEST(Interference, RsrqAndSinrByHand) {
  InterferenceSpec spec;  // load 0.5, NF 9 dB, 15 kHz
  EXPECT_NEAR(spec.noisePerResourceElementDbm(), -123.23908740944319, 1e-9);
  EXPECT_NEAR(sinrDb({-70.0, -80.0}, 0, spec), 13.009887968260415, 1e-9);
  spec.load = 0.0;
  EXPECT_NEAR(sinrDb({-70.0, -80.0}, 0, spec), -70.0 + 123.23908740944319, 1e-9);
  // One cell, no noise to speak of: RSRQ = 1/2 unloaded, 1/12 fully loaded.
  EXPECT_NEAR(rsrqDb({-30.0}, 0, spec), -10 * std::log10(2.0), 1e-6);
  spec.load = 1.0;
  EXPECT_NEAR(rsrqDb({-30.0}, 0, spec), -10 * std::log10(12.0), 1e-6);
  // Two equal cells, full load: each gets 1/24.
  EXPECT_NEAR(rsrqDb({-30.0, -30.0}, 1, spec), -10 * std::log10(24.0), 1e-6);
  EXPECT_EQ(strongestSite({-80, -70, -70}), 1);
}

// The strongest few sites, in site order, a tie to the lower site: by hand, then equal to
// the first of a stable sort by descending RSRP over RSRPs drawn from five values (ties
// everywhere), for every count.
TEST(Interference, TheStrongestSitesAreTheStableSortsFirstInSiteOrder) {
  std::vector<int> picked;
  strongestSites({-80, -70, -90, -70, -60}, 3, picked);
  EXPECT_EQ(picked, (std::vector<int>{1, 3, 4}));
  strongestSites({-80, -70, -90, -70, -60}, 2, picked);
  EXPECT_EQ(picked, (std::vector<int>{1, 4}));
  strongestSites({-80, -70}, 2, picked);
  EXPECT_EQ(picked, (std::vector<int>{0, 1}));
  Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> rsrp(40);
    for (double& r : rsrp) r = -100.0 + 5.0 * static_cast<double>(rng.next() % 5);
    std::vector<int> order(rsrp.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return rsrp[static_cast<std::size_t>(a)] > rsrp[static_cast<std::size_t>(b)];
    });
    for (int count = 0; count <= 40; ++count) {
      std::vector<int> expected(order.begin(), order.begin() + count);
      std::sort(expected.begin(), expected.end());
      strongestSites(rsrp, count, picked);
      ASSERT_EQ(picked, expected) << "trial " << trial << ", count " << count;
    }
  }
}

TEST(Shadowing, IsSeededUnitVarianceAndDecorrelatesWithDistance) {
  const std::vector<Site> sites = {Site{"a", {0, 0}, 30, 46, 1800, {}},
                                   Site{"b", {100, 0}, 30, 46, 1800, {}}};
  ShadowingSpec spec;
  spec.enabled = true;
  spec.decorrelation_m = 50.0;
  const ShadowingField one(spec, sites), same(spec, sites);
  EXPECT_EQ(one.at(0, {12.5, 99.0}), same.at(0, {12.5, 99.0}));
  EXPECT_NE(one.at(0, {12.5, 99.0}), one.at(1, {12.5, 99.0}));  // one field per site
  EXPECT_EQ(ShadowingField().at(0, {1, 1}), 0.0);               // disabled

  // Over many seeds: mean 0, variance 1, correlation exp(-1) at the decorrelation distance.
  double sum = 0, square = 0, product_near = 0, product_far = 0;
  const int n = 4000;
  Rng where(3, "test/points");
  for (int i = 0; i < n; ++i) {
    spec.seed = static_cast<std::uint64_t>(i + 1);
    const ShadowingField f(spec, {sites[0]});
    const Point p{where.uniform01() * 1e4, where.uniform01() * 1e4};
    const double angle = where.uniform01() * 6.283185307179586;
    const double v = f.at(0, p);
    sum += v;
    square += v * v;
    product_near += v * f.at(0, {p.x + 50 * std::cos(angle), p.y + 50 * std::sin(angle)});
    product_far += v * f.at(0, {p.x + 1000 * std::cos(angle), p.y + 1000 * std::sin(angle)});
  }
  EXPECT_NEAR(sum / n, 0.0, 0.06);
  EXPECT_NEAR(square / n, 1.0, 0.08);
  EXPECT_NEAR(product_near / n, std::exp(-1.0), 0.07);
  EXPECT_NEAR(product_far / n, 0.0, 0.07);
}

TEST(EmpiricalDisc, RefusesThresholdsThatBelongToTheEmpiricalModel) {
  std::ifstream in(kSmall);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "channel: {model: empirical_disc, reliable_zone: {min_rsrp_dbm: -90}}\n";
  EXPECT_THROW(makeChannelModel(parseScenario(text, "x.yaml")), ConfigError);
}

}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

// Two sites at the ends of a straight 2.75 km flight along one row.
}  // namespace
}  // namespace skyroute

namespace skyroute {
namespace {

TEST(MeasuredMap, GivesTheLoggedValuesInterpolatesBetweenAltitudesAndInventsNothing) {
  const Scenario s = smallWith("measured_map");
  const auto model = makeChannelModel(s);
  const Point inside{1012.0, 737.0}, east{2800.0, 700.0};
  // Site W is cell 1 (the serving cell of the log), C is cell 2 (detected), E has no pci.
  const LinkMeasurement at60 = model->link(s.sites, 0, inside, 60.0);
  EXPECT_TRUE(at60.known);
  EXPECT_DOUBLE_EQ(at60.rsrp_dbm, -70.0);
  EXPECT_DOUBLE_EQ(at60.rsrq_db, -8.0);
  const LinkMeasurement at80 = model->link(s.sites, 0, inside, 80.0);  // halfway 60 -> 100
  EXPECT_DOUBLE_EQ(at80.rsrp_dbm, -75.0);
  EXPECT_DOUBLE_EQ(at80.rsrq_db, -10.0);
  EXPECT_DOUBLE_EQ(model->link(s.sites, 1, inside, 80.0).rsrp_dbm, -90.0);
  for (const LinkMeasurement& unknown :
       {model->link(s.sites, 0, east, 80.0),       // nothing logged there
        model->link(s.sites, 0, inside, 120.0),    // above the highest flight
        model->link(s.sites, 0, inside, 40.0),     // below the lowest
        model->link(s.sites, 2, inside, 80.0)}) {  // a site without pci
    EXPECT_FALSE(unknown.known);
    EXPECT_EQ(unknown.rsrp_dbm, kUnknownRsrpDbm);
    EXPECT_EQ(unknown.rsrq_db, kUnknownRsrqDb);
  }
  // Layers farther than altitude_gap_m (40 m here) are not bridged: 60 and 100 m are
  // 20 m from 80 m, so a 10 m gap leaves 80 m unknown.
  std::ifstream in(kSmall);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string narrow = test::withMeasuredMap(text, generatedLogs());
  narrow.replace(narrow.find("altitude_gap_m: 40"), 18, "altitude_gap_m: 10");
  const Scenario n = parseScenario(narrow, kSmall);
  EXPECT_FALSE(makeChannelModel(n)->link(n.sites, 0, inside, 80.0).known);
  EXPECT_TRUE(makeChannelModel(n)->link(n.sites, 0, inside, 100.0).known);
  // Reliable: cells within 500 m of W or C that have data; none east of 2500 m.
  const RadioMap radio = buildRadioMap(s, *model);
  EXPECT_TRUE(radio.isReliable(s.grid.index({2, 1})));    // (625, 375): 180 m from W
  EXPECT_FALSE(radio.isReliable(s.grid.index({11, 3})));  // (2875, 875): no data
  EXPECT_FALSE(radio.isReliable(s.grid.index({8, 0})));   // (2125, 125): 730 m from C
}

TEST(MeasuredMap, NamesWhatIsMissing) {
  std::ifstream in(kSmall);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string no_origin =
      text + "channel: {model: measured_map, parameters: {data: /nonexistent}}\n";
  try {
    makeChannelModel(parseScenario(no_origin, "x.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("measured_map needs area.origin"));
  }
  std::string scenario = test::withMeasuredMap(text, "/nonexistent/logs");
  try {
    makeChannelModel(parseScenario(scenario, "x.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no directory /nonexistent/logs"));
  }
}

// Found by fuzz/fuzz_drive_test_log.cc: a cell id of -1e23 was cast to int (undefined
// behaviour); ids and positions out of range are refused with file and line.
TEST(MeasuredMap, RefusesCellIdsAndPositionsOutOfRangeWithTheirLine) {
  using ::testing::HasSubstr;
  std::ifstream in(kSmall);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto logs =
      std::filesystem::temp_directory_path() / ("skyroute_bad_logs_" + std::to_string(::getpid()));
  const std::string header =
      "Time,Latitude,Longitude,Physical cell identity (LTE pcell),RSRP (LTE pcell),"
      "RSRQ (LTE pcell)\n";
  const auto errorFor = [&](const std::string& row) {
    std::filesystem::create_directories(logs);
    std::ofstream(logs / "60m.csv") << header << "0,2.9,101.7,1,-70,-8\n" << row << "\n";
    try {
      makeChannelModel(parseScenario(test::withMeasuredMap(text, logs), "x.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (logs / "60m.csv").string();
  EXPECT_THAT(errorFor("0,2.9,101.7,-1e23,-70,-8"),
              HasSubstr(file + ":3: '-1e23' is not a physical cell id (0-1007)"));
  EXPECT_THAT(errorFor("0,2.9,101.7,1.5,-70,-8"), HasSubstr("'1.5' is not a physical cell id"));
  EXPECT_THAT(errorFor("0,2.9,101.7,1008,-70,-8"), HasSubstr("'1008' is not a physical cell id"));
  EXPECT_THAT(errorFor("0,91,101.7,1,-70,-8"),
              HasSubstr(file + ":3: latitude or longitude out of range: 91, 101.7"));
  // Found by fuzz_drive_test_log in its 10-minute run of issue 30.
  EXPECT_THAT(errorFor("0,2.9,10,1,-70,-8"),
              HasSubstr(file + ":3: the position 2.9, 10 is not on this map's projection (more "
                               "than 20000 km from area.origin)"));
  std::filesystem::remove_all(logs);
}

}  // namespace
}  // namespace skyroute
