// The fleet's flight plans read back and flown, by a check of this test's own: every
// UAV's .plan and .waypoints read with readFlightPlan, flown in continuous time from the
// items alone (departure, speeds, holds, take-off climb, landing) and sampled every 50 ms:
// no two prioritised UAVs are ever closer than the separation while closer than the
// vertical separation, where the independent optima are; checkPlans (the analytic
// check of `evaluate`) says the same. And the timed GeoJSON / KML read by GDAL.
#include "mission/fleet_plans.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "planner/fleet_cbs.h"
#include "tests/mission/mission_test_util.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Keyframe {
  double t, x, y, z;
};

// The test's flyer: straight lines between keyframes, vertical legs at the plan's climb
// and descent speeds, horizontal ones at its ground speed; on the ground (absent) before
// the first keyframe and after the last.
std::vector<Keyframe> keyframes(const FlightPlan& plan, const MapProjection& projection) {
  EXPECT_TRUE(plan.climb_mps && plan.descent_mps);
  std::vector<Keyframe> k;
  const Point home = projection.toMap(plan.points.front());
  k.push_back({plan.departure_s, home.x, home.y, 0.0});
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const Point p = projection.toMap(plan.points[i]);
    const Keyframe& last = k.back();
    const double dz = plan.altitudes_m[i] - last.z;
    const double seconds = dz != 0.0
                               ? std::fabs(dz) / (dz > 0 ? *plan.climb_mps : *plan.descent_mps)
                               : std::hypot(p.x - last.x, p.y - last.y) / plan.speed_mps[i];
    k.push_back({last.t + seconds, p.x, p.y, plan.altitudes_m[i]});
    if (plan.hold_s[i] > 0) k.push_back({k.back().t + plan.hold_s[i], p.x, p.y, k.back().z});
  }
  EXPECT_EQ(k.back().z, 0.0);  // it lands
  return k;
}

bool at(const std::vector<Keyframe>& k, double t, Keyframe& out) {
  if (t < k.front().t || t > k.back().t) return false;
  std::size_t i = 1;
  while (k[i].t < t) ++i;
  const Keyframe& a = k[i - 1];
  const Keyframe& b = k[i];
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  out = {t, a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f, a.z + (b.z - a.z) * f};
  return true;
}

// The pairs that come closer than the separation at some sampled instant.
int pairsTooClose(const std::vector<std::vector<Keyframe>>& flights, const Scenario& s) {
  int pairs = 0;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    for (std::size_t j = i + 1; j < flights.size(); ++j) {
      const double t0 = std::max(flights[i].front().t, flights[j].front().t);
      const double t1 = std::min(flights[i].back().t, flights[j].back().t);
      bool close = false;
      for (double t = t0; t <= t1 && !close; t += 0.05) {
        Keyframe a{}, b{};
        at(flights[i], t, a), at(flights[j], t, b);
        close = std::fabs(a.z - b.z) < s.fleet.vertical_separation_m &&
                std::hypot(a.x - b.x, a.y - b.y) < s.fleet.separation_m;
      }
      pairs += close;
    }
  }
  return pairs;
}

struct Written {
  std::vector<FlightPlan> plans, waypoints;
};

Written writtenAndReadBack(const Scenario& s, const FleetPlan& plan) {
  const fs::path dir = fs::temp_directory_path() / ("skyroute_fleet_plans_" + plan.algorithm);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, text] : fleetPlanFiles(s, *makeChannelModel(s), plan))
    std::ofstream(dir / name) << text;
  Written w;
  for (const Mission& m : s.fleet.missions) {
    w.plans.push_back(readFlightPlan((dir / (m.id + ".plan")).string()));
    w.waypoints.push_back(readFlightPlan((dir / (m.id + ".waypoints")).string()));
  }
  return w;
}

struct PaperFleet {
  PaperFleet()
      : s(loadScenario(SKYROUTE_SOURCE_DIR "/scenarios/paper_fleet.yaml")),
        radio(buildRadioMap(s, *makeChannelModel(s))),
        projection(mapProjection(s, "test")) {}
  Scenario s;
  RadioMap radio;
  MapProjection projection;
};

TEST(FleetPlans, ThePrioritisedPlansReadBackKeepTheSeparationWhereTheIndependentOnesDoNot) {
  const PaperFleet f;
  const Written prioritised = writtenAndReadBack(f.s, planFleetPrioritised(f.s, f.radio));
  const Written independent = writtenAndReadBack(f.s, planFleetIndependent(f.s, f.radio));
  std::vector<std::vector<Keyframe>> flown_p, flown_w, flown_i;
  for (std::size_t k = 0; k < prioritised.plans.size(); ++k) {
    flown_p.push_back(keyframes(prioritised.plans[k], f.projection));
    flown_w.push_back(keyframes(prioritised.waypoints[k], f.projection));
    flown_i.push_back(keyframes(independent.plans[k], f.projection));
    // The .waypoints file flies the .plan's schedule (its numbers have 8 digits).
    ASSERT_EQ(flown_p[k].size(), flown_w[k].size());
    for (std::size_t v = 0; v < flown_p[k].size(); ++v) {
      EXPECT_NEAR(flown_p[k][v].t, flown_w[k][v].t, 1e-4);
      EXPECT_NEAR(flown_p[k][v].x, flown_w[k][v].x, 1e-3);
    }
  }
  EXPECT_EQ(prioritised.plans[6].departure_s, 60.0);  // U7 departs a minute later
  EXPECT_EQ(pairsTooClose(flown_p, f.s), 0);
  EXPECT_EQ(pairsTooClose(flown_w, f.s), 0);
  EXPECT_EQ(pairsTooClose(flown_i, f.s), 14);  // the check can fail: the independent optima
  EXPECT_TRUE(checkPlans(prioritised.plans, f.s).conflicts.empty());
  EXPECT_EQ(checkPlans(independent.plans, f.s).conflicts.size(), 14u);
  EXPECT_NEAR(checkPlans(prioritised.plans, f.s).closest.distance_m, 150.0, 1e-3);
}

// Conflict-based search's own plan (a drawn fleet of 3 where it beats planning one UAV
// after the other) read back and flown: clear, where the independent optima are not.
TEST(FleetPlans, TheConflictBasedSearchPlansReadBackKeepTheSeparation) {
  const Scenario s = parseScenario(
      "name: tiny\narea: {width_m: 400, height_m: 400, cell_size_m: 100,\n"
      "  origin: {latitude_deg: 2.9, longitude_deg: 101.74}}\n"
      "sites: [{name: A, x_m: 150, y_m: 150}]\n"
      "channel: {reliable_zone: {max_distance_m: 120}}\n"
      "fleet:\n  separation_m: 60\n  generate: {count: 3, seed: 3, min_trip_m: 200}\n",
      "tiny.yaml");
  const RadioMap radio = buildRadioMap(s, *makeChannelModel(s));
  const MapProjection projection = mapProjection(s, "test");
  const FleetPlan cbs = planFleetCbs(s, radio);
  ASSERT_TRUE(cbs.proven_optimal);
  const auto flown = [&](const FleetPlan& plan) {
    std::vector<std::vector<Keyframe>> flights;
    for (const FlightPlan& p : writtenAndReadBack(s, plan).plans)
      flights.push_back(keyframes(p, projection));
    return flights;
  };
  EXPECT_EQ(pairsTooClose(flown(cbs), s), 0);
  EXPECT_GT(pairsTooClose(flown(planFleetIndependent(s, radio)), s), 0);
}

TEST(FleetPlans, AHoverIsAWaypointHoldTimeAndTheDepartureANavDelay) {
  const PaperFleet f;
  const FleetPlan plan = planFleetPrioritised(f.s, f.radio);
  const Written w = writtenAndReadBack(f.s, plan);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const TimedRoute& r = plan.routes[k];
    double hovered = 0.0;
    for (std::size_t i = 1; i < r.steps.size(); ++i)
      if (r.steps[i].cell == r.steps[i - 1].cell)
        hovered += r.steps[i].time_s - r.steps[i - 1].time_s;
    double held = 0.0;
    for (double h : w.plans[k].hold_s) held += h;
    EXPECT_NEAR(held, hovered, 1e-9) << r.id;
    EXPECT_EQ(w.plans[k].departure_s, r.departure_s) << r.id;
    EXPECT_EQ(w.plans[k].speed_mps.back(), 15.0);
    // Landed where it planned to: the last position is its destination, on the ground.
    EXPECT_LT(distance(f.projection.toMap(w.plans[k].points.back()),
                       f.s.grid.center(r.steps.back().cell)),
              0.01);
    EXPECT_EQ(w.plans[k].altitudes_m.back(), 0.0);
    EXPECT_FALSE(w.plans[k].return_to);
  }
}

TEST(FleetPlans, TheTimedGeoJsonAndKmlAreReadByGdal) {
  const PaperFleet f;
  const auto files = fleetPlanFiles(f.s, *makeChannelModel(f.s), planFleetPrioritised(f.s, f.radio),
                                    "2026-06-01T08:00:00Z");
  const fs::path dir = fs::temp_directory_path() / "skyroute_fleet_gdal";
  fs::create_directories(dir);
  for (const auto& [name, text] : files) std::ofstream(dir / name) << text;
  const std::string geojson =
      test::commandOutput("ogrinfo -ro -al -fid 0 " + (dir / "fleet.geojson").string() + " 2>&1");
  ASSERT_THAT(geojson, HasSubstr("using driver `GeoJSON' successful")) << geojson;
  EXPECT_THAT(geojson, HasSubstr("Feature Count: 8"));
  EXPECT_THAT(geojson, HasSubstr("id (String) = U1"));
  // U1 leaves the ground at 08:00:00 and reaches 80 m 80 / 3 s later.
  EXPECT_THAT(geojson, HasSubstr("coordTimes (StringList) = (27:2026-06-01T08:00:00.000Z,"
                                 "2026-06-01T08:00:26.667Z,"));
  EXPECT_THAT(geojson, HasSubstr("times_s (RealList) = (27:0,26.66666666666667,"));
  const std::string kml =
      test::commandOutput("ogrinfo -ro -al " + (dir / "fleet.kml").string() + " 2>&1");
  ASSERT_THAT(kml, HasSubstr("using driver `LIBKML' successful")) << kml;
  EXPECT_THAT(kml, HasSubstr("Feature Count: 8"));
  EXPECT_THAT(kml, HasSubstr("Name (String) = U8"));
  EXPECT_THAT(kml, HasSubstr("LINESTRING Z (101.743372765 2.905652292 0,101.743372765 "
                             "2.905652292 80,"));  // the gx:Track: U1 climbing
  fs::remove_all(dir);
}

TEST(FleetPlans, AStartTimeThatIsNoUtcTimeIsRefused) {
  EXPECT_EQ(utcTime(parseUtcTime("2026-06-01T08:00:00Z") + 26.6666), "2026-06-01T08:00:26.667Z");
  for (const char* bad :
       {"2026-06-01 08:00:00", "2026-13-01T08:00:00Z", "yesterday", "2026-06-01T08:00:00Zjunk"}) {
    EXPECT_THROW(parseUtcTime(bad), InputError) << bad;
  }
}

TEST(FleetPlans, APlanDelayedUntilATimeOfDayHasNoScheduleToCheck) {
  const PaperFleet f;
  FlightPlan plan = parseFlightPlan(
      "QGC WPL 110\n"
      "0\t1\t0\t16\t0\t0\t0\t0\t2.905\t101.743\t0\t1\n"
      "1\t0\t2\t93\t-1\t14\t30\t0\t0\t0\t0\t1\n"
      "2\t0\t3\t22\t0\t0\t0\t0\t2.905\t101.743\t80\t1\n"
      "3\t0\t3\t16\t0\t0\t0\t0\t2.906\t101.744\t80\t1\n",
      "late.waypoints");
  try {
    checkPlans({plan, plan}, f.s);
    ADD_FAILURE() << "a plan without a schedule was checked";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("late.waypoints: item 1 (line 3): MAV_CMD_NAV_DELAY until a "
                                    "time of day: its schedule is not known"));
  }
}

}  // namespace
}  // namespace skyroute
