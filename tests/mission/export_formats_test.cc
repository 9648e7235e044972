// The flight-plan exports against the rules of the programs that read them: the
// QGroundControl plan against QGroundControl's loader (PlanMasterController,
// MissionController::_loadJsonMissionFileV2, SimpleMissionItem, GeoFenceController,
// RallyPointController) and MAVSDK's importer (mission_raw/mission_import.cpp), the
// QGC WPL list against its row layout, GeoJSON against RFC 7946.
#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mission/export_formats.h"
#include "tests/mission/mission_test_util.h"

namespace skyroute {
namespace {

using Json = nlohmann::json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// Every rule those importers apply, as the list of the ones the plan breaks.
std::vector<std::string> planImportViolations(const Json& plan) {
  std::vector<std::string> broken;
  const auto rule = [&](bool holds, const std::string& what) {
    if (!holds) broken.push_back(what);
  };
  rule(plan.value("fileType", "") == "Plan", "fileType is Plan");
  rule(plan.contains("version") && plan["version"] == 1, "version 1");
  rule(plan.contains("groundStation") && plan["groundStation"].is_string(), "groundStation");
  const Json mission = plan.contains("mission") ? plan["mission"] : Json::object();
  rule(mission.value("version", 0) == 2, "mission.version 2");
  rule(mission.contains("firmwareType") && mission["firmwareType"].is_number(), "firmwareType");
  rule(mission.contains("vehicleType") && mission["vehicleType"].is_number(), "vehicleType");
  rule(mission.contains("cruiseSpeed") && mission["cruiseSpeed"].is_number(), "cruiseSpeed");
  rule(mission.contains("hoverSpeed") && mission["hoverSpeed"].is_number(), "hoverSpeed");
  rule(mission.contains("globalPlanAltitudeMode"), "globalPlanAltitudeMode");
  rule(mission.contains("plannedHomePosition") && mission["plannedHomePosition"].is_array() &&
           mission["plannedHomePosition"].size() == 3,
       "plannedHomePosition [lat, lon, alt]");
  rule(mission.contains("items") && mission["items"].is_array(), "items");
  int jump_id = 1;
  for (const Json& item : mission.value("items", Json::array())) {
    rule(item.value("type", "") == "SimpleItem", "SimpleItem");
    for (const char* key : {"command", "frame", "doJumpId", "Altitude", "AltitudeMode"})
      rule(item.contains(key) && item[key].is_number(), std::string("item.") + key);
    rule(item.contains("autoContinue") && item["autoContinue"].is_boolean(), "autoContinue");
    rule(item.contains("AMSLAltAboveTerrain"), "AMSLAltAboveTerrain");
    rule(item.contains("params") && item["params"].is_array() && item["params"].size() == 7,
         "7 params");
    for (const Json& p : item.value("params", Json::array()))
      rule(p.is_number() || p.is_null(), "params numbers or null");
    rule(item.value("doJumpId", 0) == jump_id++, "doJumpId counted from 1");
  }
  const auto part = [&](const char* key) {
    return plan.contains(key) ? plan[key] : Json::object();
  };
  const Json fence = part("geoFence");
  rule(fence.value("version", 0) == 2, "geoFence version 2 (MAVSDK refuses none)");
  rule(fence.contains("circles") && fence["circles"].is_array(), "geoFence.circles");
  rule(fence.contains("polygons") && fence["polygons"].is_array(), "geoFence.polygons");
  for (const Json& polygon : fence.value("polygons", Json::array())) {
    rule(polygon.value("version", 0) == 1, "fence polygon version 1");
    rule(polygon.contains("inclusion") && polygon["inclusion"].is_boolean(), "fence inclusion");
    rule(polygon.contains("polygon") && polygon["polygon"].size() >= 3,
         "fence polygon of 3+ vertices");
    for (const Json& v : polygon.value("polygon", Json::array()))
      rule(v.is_array() && v.size() == 2, "[lat, lon]");
  }
  const Json rally = part("rallyPoints");
  rule(rally.value("version", 0) == 2, "rallyPoints version 2 (MAVSDK refuses none)");
  rule(rally.contains("points") && rally["points"].is_array(), "rallyPoints.points");
  return broken;
}

TEST(QgcPlan, PassesEveryRuleOfQGroundControlsAndMavsdksImporters) {
  const Json plan = Json::parse(writeQgcPlan(test::handMission()));
  EXPECT_THAT(planImportViolations(plan), IsEmpty());
  // The checker itself fails a plan without a fence, or with a broken jump id.
  Json broken = plan;
  broken.erase("geoFence");
  broken["mission"]["items"][1]["doJumpId"] = 7;
  EXPECT_THAT(planImportViolations(broken),
              ElementsAre("doJumpId counted from 1", "geoFence version 2 (MAVSDK refuses none)",
                          "geoFence.circles", "geoFence.polygons"));
}

TEST(QgcPlan, FliesTakeOffTheTurnsAndReturnsOrLands) {
  const MissionDocument m = test::handMission();
  const Json items = Json::parse(writeQgcPlan(m))["mission"]["items"];
  ASSERT_EQ(items.size(), 6u);  // take-off, 3 turns, destination, RTL
  EXPECT_EQ(items[0]["command"], mavlink::kCmdNavTakeoff);
  EXPECT_EQ(items[0]["params"][4], m.waypoints[0].latitude_deg);
  EXPECT_EQ(items[0]["params"][5], m.waypoints[0].longitude_deg);
  EXPECT_EQ(items[0]["params"][6], 80.0);
  EXPECT_TRUE(items[0]["params"][3].is_null());  // yaw: keep the heading
  for (int i = 1; i <= 4; ++i) {
    EXPECT_EQ(items[i]["command"], mavlink::kCmdNavWaypoint);
    EXPECT_EQ(items[i]["frame"], mavlink::kFrameGlobalRelativeAlt);
    EXPECT_EQ(items[i]["params"][4], m.waypoints[static_cast<std::size_t>(i)].latitude_deg);
  }
  EXPECT_EQ(items[5]["command"], mavlink::kCmdNavReturnToLaunch);
  MissionOptions land;
  land.end = MissionEnd::kLand;
  land.autopilot = Autopilot::kArduPilot;
  land.home_amsl_m = 42.0;
  const Json landing = Json::parse(writeQgcPlan(test::handMission(land)));
  EXPECT_EQ(landing["mission"]["items"][5]["command"], mavlink::kCmdNavLand);
  EXPECT_EQ(landing["mission"]["items"][5]["params"][6], 0.0);
  EXPECT_EQ(landing["mission"]["firmwareType"], mavlink::kAutopilotArduPilot);
  EXPECT_EQ(landing["mission"]["plannedHomePosition"][2], 42.0);
}

// A route in two layers of the tower-list map (given 80 and 120 m): 3 east at 80 m, a climb,
// 2 east at 120 m. The climb is two waypoints over one place, each at its layer's altitude,
// in the plan, the WPL file, GeoJSON heights and KML.
TEST(QgcPlan, ARouteThroughLayersFliesEachWaypointAtItsLayersAltitude) {
  Scenario s = test::towerListScenario();
  s.altitudes_m = {80.0, 120.0};
  const auto model = makeChannelModel(s);
  std::vector<Cell> path = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3, 1, 0},
                            {3, 1, 1}, {4, 1, 1}, {5, 1, 1}};
  MissionOptions options;
  options.home_amsl_m = 10.0;
  const MissionDocument m =
      missionDocument(s, *model, path, {"optimal", "all", "the optimum", "empirical"}, options);
  EXPECT_EQ(m.vertex_altitudes_m, (std::vector<double>{80.0, 80.0, 120.0, 120.0}));
  EXPECT_EQ(m.waypoints[1].latitude_deg, m.waypoints[2].latitude_deg);
  EXPECT_EQ(m.waypoints[1].longitude_deg, m.waypoints[2].longitude_deg);
  const Json items = Json::parse(writeQgcPlan(m))["mission"]["items"];
  ASSERT_EQ(items.size(), 5u);  // take-off, under the climb, over it, destination, RTL
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(items[i]["params"][6], m.vertex_altitudes_m[i]);
  EXPECT_THAT(writeQgcWpl(m), HasSubstr("\t120.000\t1\n"));
  const Json route = Json::parse(writeGeoJson(m))["features"][0]["geometry"]["coordinates"];
  EXPECT_EQ(route[1][2], 90.0);
  EXPECT_EQ(route[2][2], 130.0);
  EXPECT_THAT(writeKml(m), HasSubstr(",120.000"));
  EXPECT_EQ(m.metrics.legs[1].length_m, 0.0);  // the climb covers no ground
}

TEST(QgcPlan, CarriesTheNoFlyAreaAsAnExclusionPolygonAndTheRunInItsMetadata) {
  const MissionDocument m = test::handMission();
  const Json plan = Json::parse(writeQgcPlan(m));
  const Json polygons = plan["geoFence"]["polygons"];
  ASSERT_EQ(polygons.size(), 1u);
  EXPECT_EQ(polygons[0]["inclusion"], false);
  EXPECT_EQ(polygons[0]["polygon"].size(), 4u);
  EXPECT_EQ(polygons[0]["polygon"][0][0], m.no_fly[0][0].latitude_deg);
  const Json meta = plan["skyroute"];
  EXPECT_EQ(meta["scenario"], "tower_list");
  EXPECT_EQ(meta["algorithm"], "qlearning");
  EXPECT_EQ(meta["seed"], "3");
  EXPECT_EQ(meta["length_m"], m.metrics.length_m);
  EXPECT_EQ(meta["handovers"], m.metrics.mobility.handovers);
  EXPECT_EQ(meta["radio_link_failures"], m.metrics.mobility.radio_link_failures);
  // Energy and outage as Table II measures the same path (docs/metrics.md).
  const Scenario s = test::towerListScenario();
  const auto model = makeChannelModel(s);
  EXPECT_EQ(meta["energy_wh"], FlightEnergy(s).ofPath(test::handRoute()).wattHours());
  EXPECT_GT(meta["energy_wh"].get<double>(), 0.0);
  const OutageMetrics outage = outageMetrics(s, linkProfile(s, *model, test::handRoute()));
  EXPECT_EQ(meta["outages"], outage.count);
  EXPECT_DOUBLE_EQ(meta["outage_share"].get<double>(), outage.share);
  EXPECT_DOUBLE_EQ(meta["longest_outage_s"].get<double>(), outage.longest_s);
  EXPECT_FALSE(meta.contains("expected_outage"));  // the empirical model has no shadowing
}

TEST(QgcWpl, IsHomeThenTheItemsAsTwelveTabSeparatedColumns) {
  const MissionDocument m = test::handMission();
  const std::string text = writeQgcWpl(m);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    std::string field;
    while (std::getline(row, field, '\t')) fields.push_back(field);
    EXPECT_EQ(fields.size(), 12u) << line;
    rows.push_back(fields);
  }
  ASSERT_EQ(rows.size(), 7u);  // home, take-off, 3 turns, destination, RTL
  EXPECT_EQ(rows[0][1], "1");  // home is current
  EXPECT_EQ(rows[0][2], "0");  // MAV_FRAME_GLOBAL
  EXPECT_EQ(rows[1][3], "22");
  EXPECT_EQ(rows[6][3], "20");
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i][0], std::to_string(i));
  EXPECT_NEAR(std::stod(rows[2][8]), m.waypoints[1].latitude_deg, 5e-10);
  EXPECT_NEAR(std::stod(rows[2][9]), m.waypoints[1].longitude_deg, 5e-10);
  EXPECT_EQ(rows[2][10], "80.000");
}

TEST(GeoJson, IsAnRfc7946FeatureCollectionWithTheRouteLegsSitesAndAreas) {
  const MissionDocument m = test::handMission();
  const Json g = Json::parse(writeGeoJson(m));
  EXPECT_EQ(g["type"], "FeatureCollection");
  EXPECT_FALSE(g.contains("crs"));  // RFC 7946 section 4: WGS84, no crs member
  const Json& f = g["features"];
  ASSERT_EQ(f.size(), 1u + 4u + 11u + 1u + 11u);
  EXPECT_EQ(f[0]["geometry"]["type"], "LineString");
  EXPECT_EQ(f[0]["geometry"]["coordinates"][0][0],
            m.waypoints[0].longitude_deg);  // [lon, lat, alt]
  EXPECT_EQ(f[0]["geometry"]["coordinates"][0][1], m.waypoints[0].latitude_deg);
  EXPECT_EQ(f[0]["geometry"]["coordinates"][0][2], 80.0);
  EXPECT_EQ(f[0]["properties"]["coverage_reliability"], m.metrics.coverageReliability());
  EXPECT_EQ(f[1]["properties"]["kind"], "leg");
  EXPECT_EQ(f[1]["properties"]["serving_site"], m.leg_serving_site[0]);
  EXPECT_EQ(f[5]["geometry"]["type"], "Point");
  const Json ring = f[16]["geometry"]["coordinates"][0];
  EXPECT_EQ(ring.front(), ring.back());  // closed
  // Counter-clockwise exterior (section 3.1.6): the shoelace sum is positive.
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    area += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
            ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  EXPECT_GT(area, 0.0);
}

}  // namespace
}  // namespace skyroute
