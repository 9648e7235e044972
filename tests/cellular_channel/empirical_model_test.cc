// The empirical channel at hand-computed distances, the serving site, the reliable
// zone and the radio map built from them.
#include "cellular_channel/empirical_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/yaml_node.h"
#include "tests/test_scenarios.h"

namespace skyroute {
namespace {

std::vector<Site> oneSite(double tx_power_dbm = 46.0, double frequency_mhz = 1800.0) {
  Site site;
  site.name = "A";
  site.position = {0.0, 0.0};
  site.tx_power_dbm = tx_power_dbm;
  site.frequency_mhz = frequency_mhz;
  return {site};
}

TEST(EmpiricalModel, RsrpAndRsrqAtAHandComputedPoint) {
  const EmpiricalModel model;
  // d = 100 m (log10 = 2), h = 80 m:
  // RSRP = -49.6 - 10.55 * 2 - 0.0126 * 80 = -71.708 dBm
  // RSRQ = -1.67 - 3.72 * 2 - 0.0151 * 80 = -10.318 dB
  const LinkMeasurement m = model.link(oneSite(), 0, {60.0, 80.0}, 80.0);
  EXPECT_EQ(m.site, 0);
  EXPECT_DOUBLE_EQ(m.distance_m, 100.0);
  EXPECT_NEAR(m.rsrp_dbm, -71.708, 1e-9);
  EXPECT_NEAR(m.rsrq_db, -10.318, 1e-9);
}

TEST(EmpiricalModel, PowerAndCarrierShiftRsrpOnly) {
  const EmpiricalModel model;
  const LinkMeasurement weaker = model.link(oneSite(40.0), 0, {100.0, 0.0}, 80.0);
  EXPECT_NEAR(weaker.rsrp_dbm, -71.708 - 6.0, 1e-9);
  // Twice the carrier frequency: 20 log10(2) = 6.0206 dB less.
  const LinkMeasurement higher = model.link(oneSite(46.0, 3600.0), 0, {100.0, 0.0}, 80.0);
  EXPECT_NEAR(higher.rsrp_dbm, -71.708 - 6.020599913, 1e-8);
  EXPECT_NEAR(higher.rsrq_db, -10.318, 1e-9);
}

TEST(EmpiricalModel, DistanceIsClampedWhereTheFitEnds) {
  const EmpiricalModel model;
  // Closer than 10 m reads as 10 m: -49.6 - 10.55 - 1.008 = -61.158 dBm.
  EXPECT_NEAR(model.link(oneSite(), 0, {3.0, 4.0}, 80.0).rsrp_dbm, -61.158, 1e-9);
  EXPECT_DOUBLE_EQ(model.link(oneSite(), 0, {3.0, 4.0}, 80.0).distance_m, 5.0);
}

TEST(EmpiricalModel, ReliableZoneIsThePapersDiscBelowTheAltitudeLimit) {
  const EmpiricalModel model;
  ReliableZoneSpec spec;  // 500 m, 85 m
  const auto zone = model.reliableZone(oneSite(), 80.0, spec);
  ASSERT_EQ(zone.size(), 1u);
  EXPECT_EQ(zone[0].radius_m, 500.0);
  EXPECT_TRUE(model.reliableZone(oneSite(), 90.0, spec).empty());
}

TEST(EmpiricalModel, RsrpThresholdShrinksTheDisc) {
  const EmpiricalModel model;
  ReliableZoneSpec spec;
  spec.min_rsrp_dbm = -75.0;
  // -49.6 - 10.55 log10(r) - 1.008 = -75  =>  r = 10^(24.392 / 10.55) = 205.134 m
  const auto zone = model.reliableZone(oneSite(), 80.0, spec);
  ASSERT_EQ(zone.size(), 1u);
  EXPECT_NEAR(zone[0].radius_m, 205.1341256801845, 1e-9);
  spec.min_rsrp_dbm = -80.0;  // r = 611 m: the 500 m constraint binds
  EXPECT_EQ(model.reliableZone(oneSite(), 80.0, spec)[0].radius_m, 500.0);
  spec.min_rsrp_dbm = -50.0;  // unreachable even at the clamp distance
  EXPECT_TRUE(model.reliableZone(oneSite(), 80.0, spec).empty());
}

TEST(EmpiricalModel, ParametersFromTheScenario) {
  const Scenario s = test::tinyScenario(R"(channel:
  parameters:
    rsrp: {intercept_db: -40, log_distance_db: -20, height_db_per_m: 0}
    min_distance_m: 1
)");
  const EmpiricalModel model(EmpiricalModel::readParameters(s.channel));
  EXPECT_NEAR(model.link(oneSite(), 0, {100.0, 0.0}, 80.0).rsrp_dbm, -80.0, 1e-12);
}

TEST(EmpiricalModel, BadParameterIsLocated) {
  const Scenario s = test::tinyScenario(R"(channel:
  parameters:
    rsrp: {log_distance_db: 3}
)");
  try {
    EmpiricalModel::readParameters(s.channel);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "tiny.yaml:12:29: channel.parameters.rsrp.log_distance_db: must be in [-200, "
                 "0), got 3");
  }
}

TEST(ChannelFactory, UnknownModelIsLocated) {
  const Scenario s = test::tinyScenario("channel:\n  model: magic\n");
  try {
    makeChannelModel(s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "tiny.yaml:11:10: channel.model: unknown channel model 'magic' (known: empirical, "
        "empirical_disc, empirical_fit, ideal_disc, measured_map, tr36777_rma_av, tr36777_uma_av, "
        "tr36777_umi_av)");
  }
}

TEST(RadioMap, ServingSiteIsTheStrongestAndNeighboursTheNearest) {
  // Site A in cell (0, 0) at 46 dBm; site B in cell (3, 2) at 56 dBm. At cell (1, 1)
  // A is nearer (d = 353.6 m vs 559.0 m) but B is 10 dB stronger at the source:
  // A: -49.6 - 10.55 log10(353.55) - 1.008 = -77.50; B: 10 - 49.6 - 10.55 log10(559.02)
  // - 1.008 = -69.60. So B serves while A is the nearest neighbour.
  const Scenario s = test::tinyScenario(R"(channel: {neighbours: 2}
)");
  Scenario two = s;
  Site b;
  b.name = "B";
  b.position = {875.0, 625.0};
  b.tx_power_dbm = 56.0;
  two.sites.push_back(b);
  const EmpiricalModel model;
  const RadioMap map = buildRadioMap(two, model);
  const int cell = two.grid.index({1, 1});
  EXPECT_EQ(map.neighbours, 2);
  EXPECT_EQ(map.serving_site[static_cast<std::size_t>(cell)], 1);
  EXPECT_EQ(map.linksOf(cell)[0].site, 0);
  EXPECT_EQ(map.linksOf(cell)[1].site, 1);
  EXPECT_NEAR(map.linksOf(cell)[0].rsrp_dbm,
              -49.6 - 10.55 * std::log10(std::sqrt(125000.0)) - 1.008, 1e-9);
  // Reliable: centres within 500 m of a site. (1, 1) is 353.6 m from A.
  EXPECT_TRUE(map.isReliable(cell));
  ASSERT_EQ(map.reliable_zone.size(), 2u);
  // With A alone: (2, 0) is exactly 500 m away (inside, the boundary counts), (3, 2) is
  // 901.4 m away.
  const RadioMap alone = buildRadioMap(s, model);
  EXPECT_EQ(alone.neighbours, 1);
  EXPECT_TRUE(alone.isReliable(s.grid.index({2, 0})));
  EXPECT_FALSE(alone.isReliable(s.grid.index({3, 0})));
  EXPECT_FALSE(alone.isReliable(s.grid.index({3, 2})));
}

}  // namespace
}  // namespace skyroute
