// Missions made elsewhere read back: what is flown, what is skipped, and clear errors
// naming the item for what cannot be flown.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mission/evaluation.h"
#include "mission/export_formats.h"
#include "mission/flight_plan.h"
#include "tests/mission/mission_test_util.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& text) {
  try {
    parseFlightPlan(text, "m.plan");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string planWith(const std::string& items) {
  return R"({"fileType": "Plan", "version": 1, "groundStation": "QGroundControl",
 "geoFence": {"version": 2, "circles": [], "polygons": []}, "rallyPoints": {"version": 2, "points": []},
 "mission": {"version": 2, "cruiseSpeed": 12, "plannedHomePosition": [2.903, 101.741, 30], "items": [)" +
         items + "]}}";
}

TEST(FlightPlan, EveryExportReadsBackAsItsWaypoints) {
  const MissionDocument m = test::handMission();
  for (const ExportFormat& format : exportFormats()) {
    if (std::string(format.name) == "kml") continue;  // evaluate reads plan, WPL, GeoJSON
    const FlightPlan plan = parseFlightPlan(format.write(m), format.name);
    ASSERT_EQ(plan.points.size(), m.waypoints.size()) << format.name;
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      EXPECT_NEAR(plan.points[i].latitude_deg, m.waypoints[i].latitude_deg, 1e-9) << format.name;
      EXPECT_NEAR(plan.points[i].longitude_deg, m.waypoints[i].longitude_deg, 1e-9) << format.name;
    }
    EXPECT_EQ(plan.return_to.has_value(), std::string(format.name) != "geojson") << format.name;
  }
}

TEST(FlightPlan, ItemsThatChangeNothingForCoverageAreListedAndSkipped) {
  const FlightPlan plan = parseFlightPlan(
      planWith(
          R"({"type": "SimpleItem", "command": 22, "frame": 3, "autoContinue": true, "params": [0,0,0,null,0,0,50]},
 {"type": "SimpleItem", "command": 178, "frame": 2, "autoContinue": true, "params": [1,8,-1,0,0,0,0]},
 {"type": "SimpleItem", "command": 16, "frame": 3, "autoContinue": true, "params": [0,0,0,null,2.91,101.75,50]},
 {"type": "SimpleItem", "command": 2000, "frame": 2, "autoContinue": true, "params": [0,0,1,0,0,0,0]})"),
      "m.plan");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[0].latitude_deg, 2.903);  // take-off without a position: home
  EXPECT_EQ(plan.points[1].longitude_deg, 101.75);
  EXPECT_EQ(plan.altitudes_m[1], 50.0);
  EXPECT_EQ(plan.cruise_speed_mps, 12.0);
  EXPECT_EQ(plan.skipped, (std::vector<std::string>{"item 2: MAV_CMD_DO_CHANGE_SPEED (178)",
                                                    "item 4: MAV_CMD_IMAGE_START_CAPTURE (2000)"}));
}

TEST(FlightPlan, WhatCannotBeFlownIsAClearErrorNamingTheItem) {
  EXPECT_EQ(
      errorOf(planWith(
          R"({"type": "SimpleItem", "command": 22, "frame": 3, "autoContinue": true, "params": [0,0,0,0,0,0,50]},
 {"type": "ComplexItem", "complexItemType": "survey"})")),
      "m.plan: item 2: a ComplexItem ('survey') cannot be flown by skyroute: draw it as "
      "waypoints");
  EXPECT_EQ(
      errorOf(planWith(
          R"({"type": "SimpleItem", "command": 18, "frame": 3, "autoContinue": true, "params": [0,0,0,0,2.9,101.7,50]})")),
      "m.plan: item 1: MAVLink command 18 is not one skyroute can fly (take-off, waypoint, "
      "spline waypoint, land, return to launch)");
  EXPECT_EQ(
      errorOf(planWith(
          R"({"type": "SimpleItem", "command": 16, "frame": 3, "autoContinue": true, "params": [0,0,0,0,95,101.7,50]})")),
      "m.plan: item 1: latitude / longitude out of range (-90..90, -180..180)");
  EXPECT_THAT(
      errorOf("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t2.9\t101.7\t0\t1\n1\t0\t3\t16\t0\t0\n"),
      HasSubstr("m.plan: line 3: a QGC WPL row has 12 tab-separated numbers"));
  // Found by fuzz/fuzz_flight_plan.cc: a frame of 1e11 was cast to int.
  EXPECT_EQ(errorOf("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t2.9\t101.7\t0\t1\n"
                    "1\t0\t99999999993\t16\t0\t0\t0\t0\t2.9\t101.7\t80\t1\n"),
            "m.plan: line 3: column 3 must be a whole number in 0..65535");
  EXPECT_EQ(
      errorOf(planWith(
          R"({"type": "SimpleItem", "command": 1e20, "frame": 3, "params": [0,0,0,0,2.9,101.7,50]})")),
      "m.plan: item 1: command must be a whole number in 0..65535");
  EXPECT_THAT(errorOf("{\"type\": \"Point\", \"coordinates\": [101.7, 2.9]}"),
              HasSubstr("holds no LineString"));
  EXPECT_THAT(errorOf("not a mission"), HasSubstr("neither a QGroundControl plan"));
  // Found by fuzz/fuzz_flight_plan.cc: a LineString without coordinates was indexed.
  EXPECT_THAT(errorOf(R"({"type": "Feature", "geometry": {"type": "LineString"}})"),
              HasSubstr("m.plan: GeoJSON: holds no LineString"));
  EXPECT_THAT(errorOf(R"({"fileType": "Plan", "mission": {"version": "2"}})"),
              HasSubstr("m.plan: mission: version must be 2"));
  EXPECT_THAT(errorOf(R"({"fileType": "Plan", "mission": {"version": 2, "items": [{"type": 7}]}})"),
              HasSubstr("m.plan: item 1: an item without a type cannot be flown"));
}

// Found by the second hostile sweep: a ComplexItem nesting 100,000 levels ended the
// process (SIGSEGV) when its message printed it; a plan's home at latitude 91 hung
// evaluate with memory growing; cruise speeds of 0 and -12 m/s and an altitude of 1e308
// m were flown.
TEST(FlightPlan, NestingAndValuesAreBoundedAndNamed) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(errorOf(planWith(R"({"type": "ComplexItem", "complexItemType": )" + deep + "}")),
            "m.plan: nests deeper than 64 levels: no document skyroute reads does");
  EXPECT_EQ(errorOf(planWith(R"({"type": "ComplexItem", "complexItemType": [[1]]})")),
            "m.plan: item 1: a ComplexItem (an array) cannot be flown by skyroute: draw it as "
            "waypoints");
  const std::string waypoint =
      R"({"type": "SimpleItem", "command": 16, "frame": 3, "params": [0,0,0,0,2.9,101.75,ALT]})";
  const auto withAltitude = [&](const std::string& altitude) {
    std::string item = waypoint;
    return item.replace(item.find("ALT"), 3, altitude);
  };
  EXPECT_EQ(errorOf(planWith(withAltitude("1e308"))),
            "m.plan: item 1: altitude must be in -500..9000 m above home");
  EXPECT_EQ(errorOf(planWith(withAltitude("-600"))),
            "m.plan: item 1: altitude must be in -500..9000 m above home");
  const auto withMission = [&](const std::string& from, const std::string& to) {
    std::string plan = planWith(withAltitude("80") + ", " + withAltitude("90"));
    return plan.replace(plan.find(from), from.size(), to);
  };
  EXPECT_EQ(errorOf(withMission("\"cruiseSpeed\": 12", "\"cruiseSpeed\": -12")),
            "m.plan: mission: cruiseSpeed must be in 0.1..500 m/s, got -12");
  EXPECT_EQ(errorOf(withMission("\"cruiseSpeed\": 12", "\"cruiseSpeed\": 0")),
            "m.plan: mission: cruiseSpeed must be in 0.1..500 m/s, got 0");
  EXPECT_EQ(errorOf(withMission("[2.903, 101.741, 30]", "[91, 0, 30]")),
            "m.plan: mission: plannedHomePosition: latitude / longitude out of range (-90..90, "
            "-180..180)");
  EXPECT_EQ(errorOf(withMission("[2.903, 101.741, 30]", "[1e308, 0, 30]")),
            "m.plan: mission: plannedHomePosition: latitude / longitude out of range (-90..90, "
            "-180..180)");
  EXPECT_EQ(errorOf("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t91\t101.7\t0\t1\n"),
            "m.plan: line 2 (home): latitude / longitude out of range (-90..90, -180..180)");
}

// Found by the second hostile sweep: a return to a home 24,588 km off the map was flown.
TEST(Evaluate, AReturnToAHomeOffTheMapIsRefused) {
  const FlightPlan plan = parseFlightPlan(
      R"({"fileType": "Plan", "version": 1, "mission": {"version": 2, "cruiseSpeed": 12,
 "plannedHomePosition": [-40.0, -60.0, 30], "items": [
 {"type": "SimpleItem", "command": 16, "frame": 3, "params": [0,0,0,null,2.905,101.745,80]},
 {"type": "SimpleItem", "command": 16, "frame": 3, "params": [0,0,0,null,2.91,101.75,80]},
 {"type": "SimpleItem", "command": 20, "frame": 2, "params": [0,0,0,0,0,0,0]}]}})",
      "m.plan");
  try {
    evaluateMission(test::towerListScenario(), plan, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.plan: the return to launch is off the map: "));
  }
}

TEST(Evaluate, AMissionLeavingTheMapNamesTheItem) {
  const FlightPlan plan = parseFlightPlan(
      planWith(
          R"({"type": "SimpleItem", "command": 22, "frame": 3, "autoContinue": true, "params": [0,0,0,null,0,0,80]},
 {"type": "SimpleItem", "command": 16, "frame": 3, "autoContinue": true, "params": [0,0,0,null,2.95,101.75,80]})"),
      "m.plan");
  try {
    evaluateMission(test::towerListScenario(), plan, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.plan: item 2 is off the map: "));
    EXPECT_THAT(e.what(), HasSubstr("of the south-west corner of a 10000 m x 4000 m map"));
  }
}

TEST(Evaluate, AnExportedRouteGivesBackItsMetricsAndTheOptimumBetweenItsEnds) {
  const MissionDocument m = test::handMission();
  const Evaluation e =
      evaluateMission(test::towerListScenario(), parseFlightPlan(writeQgcPlan(m), "m.plan"), {});
  EXPECT_NEAR(e.metrics.length_m, m.metrics.length_m, 1e-6);
  EXPECT_NEAR(e.metrics.reliable_length_m, m.metrics.reliable_length_m, 1e-6);
  EXPECT_EQ(e.metrics.mobility.handovers, m.metrics.mobility.handovers);
  EXPECT_EQ(e.speed_mps, 15.0);
  ASSERT_TRUE(e.way_back.has_value());
  ASSERT_TRUE(e.optimum.has_value());
  EXPECT_EQ(e.optimum->greedy.path.front(), (Cell{0, 1}));
  EXPECT_EQ(e.optimum->greedy.path.back(), test::handRoute().back());
  EXPECT_TRUE(e.notes.empty()) << e.notes.front();
}

}  // namespace
}  // namespace skyroute
