// The idealised disc channel at a hand-computed point, and its zone at any altitude.
#include "cellular_channel/ideal_disc_model.h"

#include <gtest/gtest.h>

namespace skyroute {
namespace {

TEST(IdealDiscModel, FreeSpaceRsrpAtAHandComputedPoint) {
  Site site;
  site.position = {0.0, 0.0};  // 30 m mast, 46 dBm, 1800 MHz
  const IdealDiscModel model;
  // d2D = 500 m, dz = 80 - 30 = 50 m: d3D = 502.494 m.
  // FSPL = 20 log10(502.494) + 20 log10(1800) - 27.55 = 91.6346 dB
  // RSRP = 46 - 10 log10(600) - 91.6346 = -73.3596 dBm
  const LinkMeasurement m = model.link({site}, 0, {300.0, 400.0}, 80.0);
  EXPECT_NEAR(m.rsrp_dbm, -73.35957643044937, 1e-9);
  EXPECT_EQ(m.rsrq_db, -3.0);
  EXPECT_DOUBLE_EQ(m.distance_m, 500.0);
}

TEST(IdealDiscModel, ZoneIsADiscAtEveryAltitude) {
  Site site;
  site.position = {100.0, 200.0};
  const IdealDiscModel model(IdealDiscParameters{750.0, 600.0, -3.0});
  const auto zone = model.reliableZone({site}, 300.0, ReliableZoneSpec{});
  ASSERT_EQ(zone.size(), 1u);
  EXPECT_EQ(zone[0].radius_m, 750.0);
  EXPECT_EQ(zone[0].center.x, 100.0);
}

}  // namespace
}  // namespace skyroute
