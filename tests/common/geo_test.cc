// The map's projection (PROJ transverse Mercator centred on the map), places given by
// WGS84 coordinates, and sites from an OpenCelliD tower list.
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/geo.h"
#include "common/scenario.h"
#include "common/tower_list.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;

std::string commandOutput(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string output;
  char buffer[512];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) output += buffer;
  return output;
}

// PROJ's own command-line tool, cs2cs, run apart from skyroute's code: easting and
// northing of (lat, lon) in `definition` (cs2cs takes it as a +to target, without
// +type=crs).
Point cs2cs(std::string definition, GeoPoint p) {
  definition.erase(definition.find(" +type=crs"));
  char command[512];
  std::snprintf(command, sizeof command, "echo '%.10f %.10f' | cs2cs -f %%.6f EPSG:4326 +to %s",
                p.latitude_deg, p.longitude_deg, definition.c_str());
  std::istringstream out(commandOutput(command));
  Point result{NAN, NAN};
  out >> result.x >> result.y;
  return result;
}

std::string towersCsv() {
  return std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/towers/made_up_towers.csv";
}

TEST(MapProjection, TheOriginIsTheSouthWestCornerAndTheCentralMeridianRunsThroughTheMiddle) {
  const MapProjection projection({2.9, 101.74}, 10000, 4000);
  const Point o = projection.toMap({2.9, 101.74});
  EXPECT_NEAR(o.x, 0.0, 1e-9);
  EXPECT_NEAR(o.y, 0.0, 1e-9);
  EXPECT_THAT(projection.definition(), HasSubstr("+proj=tmerc +lat_0=2.9000000000 +lon_0="));
  EXPECT_THAT(projection.definition(), HasSubstr("+k=1 +x_0=0 +y_0=0 +ellps=WGS84"));
  const std::string& d = projection.definition();
  const double lon_0 = std::stod(d.substr(d.find("+lon_0=") + 7));
  // The meridian through the map's middle, within a millionth of a degree (0.1 m).
  EXPECT_NEAR(lon_0, projection.toGeo({5000, 2000}).longitude_deg, 1e-6);
}

TEST(MapProjection, APointLandsWherePROJsCommandLineToolPutsIt) {
  const MapProjection projection({2.9, 101.74}, 10000, 4000);
  const GeoPoint site{2.9312345, 101.8012345};
  const Point expected_origin = cs2cs(projection.definition(), {2.9, 101.74});
  const Point expected = cs2cs(projection.definition(), site);
  ASSERT_TRUE(std::isfinite(expected.x)) << "cs2cs (Debian proj-bin) is needed";
  const Point p = projection.toMap(site);
  EXPECT_NEAR(p.x, expected.x - expected_origin.x, 2e-6);
  EXPECT_NEAR(p.y, expected.y - expected_origin.y, 2e-6);
  const GeoPoint back = projection.toGeo(p);
  EXPECT_NEAR(back.latitude_deg, site.latitude_deg, 1e-11);
  EXPECT_NEAR(back.longitude_deg, site.longitude_deg, 1e-11);
}

// docs/geography.md quotes these: across a 50 km map, the map's distances agree with the
// ellipsoid's geodesics within the transverse Mercator's scale error (k - 1 = x^2/2R^2).
TEST(MapProjection, DistancesAcrossA50KmMapAreWithin8PartsPerMillion) {
  for (const GeoPoint origin :
       {GeoPoint{2.9, 101.74}, GeoPoint{52.0, 5.0}, GeoPoint{64.0, -20.0}}) {
    const MapProjection projection(origin, 50000, 50000);
    for (const auto& [a, b] :
         {std::pair{Point{0, 0}, Point{50000, 0}}, std::pair{Point{0, 0}, Point{50000, 50000}},
          std::pair{Point{0, 25000}, Point{50000, 25000}},
          std::pair{Point{25000, 0}, Point{25000, 50000}}}) {
      const double on_map = distance(a, b);
      const double geodesic = geodesicDistanceM(projection.toGeo(a), projection.toGeo(b));
      EXPECT_LT(std::fabs(on_map - geodesic) / geodesic, 8e-6) << on_map << " vs " << geodesic;
      std::printf(
          "origin %.2f %.2f, (%.0f, %.0f)-(%.0f, %.0f): map %.3f m, geodesic %.3f m, %+.3f m\n",
          origin.latitude_deg, origin.longitude_deg, a.x, a.y, b.x, b.y, on_map, geodesic,
          on_map - geodesic);
    }
  }
}

constexpr const char* kPlaced = R"(name: placed
area: {width_m: 2000, height_m: 1000, cell_size_m: 100, origin: {latitude_deg: 2.9, longitude_deg: 101.74}}
)";

Scenario placed(const std::string& rest) {
  return parseScenario(std::string(kPlaced) + rest, "placed.yaml");
}

TEST(Places, ASiteGivenByCoordinatesLandsWhereTheProjectionPutsIt) {
  const Scenario s = placed(
      "sites: [{name: A, latitude_deg: 2.9031, longitude_deg: 101.7512}]\nstart: [0, 0]\ngoal: "
      "[19, 9]\n");
  const Point expected = cs2cs(mapProjection(s, "test").definition(), {2.9031, 101.7512});
  const Point origin = cs2cs(mapProjection(s, "test").definition(), {2.9, 101.74});
  EXPECT_NEAR(s.sites[0].position.x, expected.x - origin.x, 2e-6);
  EXPECT_NEAR(s.sites[0].position.y, expected.y - origin.y, 2e-6);
}

TEST(Places, StartGoalAndNoFlyByCoordinatesSnapToTheirCellsAndSaySoWithTheDistance) {
  const MapProjection projection({2.9, 101.74}, 2000, 1000);
  const GeoPoint start = projection.toGeo({130, 160});  // cell [1, 1], sqrt(20^2 + 10^2) m off
  const GeoPoint goal = projection.toGeo({1950, 950});  // cell [19, 9], its centre
  char yaml[600];
  std::snprintf(yaml, sizeof yaml,
                "sites: [{name: A, x_m: 500, y_m: 500}]\n"
                "start: {latitude_deg: %.12f, longitude_deg: %.12f}\n"
                "goal: {latitude_deg: %.12f, longitude_deg: %.12f}\n"
                "no_fly:\n  - polygon: [{x_m: 900, y_m: 0}, {x_m: 1100, y_m: 0}, {x_m: 1100, y_m: "
                "300}, {x_m: 900, y_m: 300}]\n",
                start.latitude_deg, start.longitude_deg, goal.latitude_deg, goal.longitude_deg);
  const Scenario s = placed(yaml);
  EXPECT_EQ(s.start, (Cell{1, 1}));
  EXPECT_EQ(s.goal, (Cell{19, 9}));
  ASSERT_EQ(s.placement_notes.size(), 2u);
  EXPECT_THAT(s.placement_notes[0], HasSubstr("start: snapped to cell [1, 1], 22.4 m"));
  EXPECT_THAT(s.placement_notes[1], HasSubstr("goal: snapped to cell [19, 9], 0.0 m"));
  // Centres 950 and 1050 m east, 50..250 m north lie inside; 850 and 1150 do not.
  EXPECT_EQ(s.no_fly, (std::vector<Cell>{{9, 0}, {10, 0}, {9, 1}, {10, 1}, {9, 2}, {10, 2}}));
}

TEST(Places, MixedOrContradictoryFormsAreErrorsAtFileAndLine) {
  const auto error = [](const std::string& yaml) {
    try {
      parseScenario(yaml, "bad.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error(std::string(kPlaced) +
                    "sites:\n  - {name: A, x_m: 5, latitude_deg: 2.9, longitude_deg: 101.74}\n"
                    "start: [0, 0]\ngoal: [1, 1]\n"),
              HasSubstr("bad.yaml:4:5: sites[0]: give either x_m / y_m or latitude_deg / "
                        "longitude_deg, not both"));
  EXPECT_THAT(
      error("area: {width_m: 1000, height_m: 1000}\n"
            "sites: [{latitude_deg: 2.9, longitude_deg: 101.7}]\nstart: [0, 0]\ngoal: [1, 1]\n"),
      HasSubstr("bad.yaml:2:9: sites[0]: latitude_deg / longitude_deg need area.origin"));
  EXPECT_THAT(error(std::string(kPlaced) +
                    "sites: [{x_m: 1, y_m: 1}]\n"
                    "start: {latitude_deg: 2.8, longitude_deg: 101.74}\ngoal: [1, 1]\n"),
              HasSubstr("bad.yaml:4:8: start: the place is off the map"));
  EXPECT_THAT(error(std::string(kPlaced) + "sites: [{x_m: 1, y_m: 1, latitude_deg: 2.9}]\n"
                                           "start: [0, 0]\ngoal: [1, 1]\n"),
              HasSubstr("not both"));
  EXPECT_THAT(
      error(std::string(kPlaced) + "sites: [{latitude_deg: 2.9}]\nstart: [0, 0]\ngoal: [1, 1]\n"),
      HasSubstr("sites[0].longitude_deg"));
}

TEST(TowerList, TheShippedListGivesOneSitePerENodeBWithItsPcisAtTheMeanOfItsCells) {
  const Scenario s = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/tower_list.yaml");
  ASSERT_EQ(s.sites.size(), 11u);
  EXPECT_EQ(s.sites[0].name, "LTE-502-12-61001");
  EXPECT_EQ(s.sites[0].pcis, (std::vector<int>{30, 31, 32}));
  EXPECT_EQ(s.sites[10].pcis, (std::vector<int>{60, 61, 62}));
  EXPECT_EQ(s.sites[0].frequency_mhz, 1800.0);
  EXPECT_EQ(s.sites[0].antenna_height_m, 30.0);
  // The mean of the three sectors' projected positions (rows 2-4 of the list).
  const MapProjection projection = mapProjection(s, "test");
  const Point a = projection.toMap({2.910062, 101.748077}),
              b = projection.toMap({2.909690, 101.748215}),
              c = projection.toMap({2.909857, 101.747743});
  EXPECT_NEAR(s.sites[0].position.x, (a.x + b.x + c.x) / 3.0, 1e-9);
  EXPECT_NEAR(s.sites[0].position.y, (a.y + b.y + c.y) / 3.0, 1e-9);
  EXPECT_THAT(
      s.placement_notes[0],
      HasSubstr("66 rows; 33 cells kept as 11 sites (removed: 3 outside the map plus 1000 m, "
                "23 not LTE, 6 of another mcc / net, 1 with fewer than 3 samples)"));
}

TowerListSpec specFor(const std::string& path) {
  TowerListSpec spec;
  spec.path = path;
  return spec;
}

std::vector<Site> readList(const TowerListSpec& spec, TowerSelection& selection) {
  const MapProjection projection({2.9, 101.74}, 10000, 4000);
  return readTowerList(spec, projection, Grid(40, 16, 250), selection);
}

TEST(TowerList, OtherRadiosMergeByPositionAndAGzipListReadsTheSame) {
  TowerListSpec spec = specFor(towersCsv());
  spec.radios = {"UMTS", "GSM"};
  spec.merge_within_m = 20;
  TowerSelection selection;
  const std::vector<Site> sites = readList(spec, selection);
  // Each of the 11 masts carries one UMTS and one GSM cell within 10 m of each other,
  // but radios are never merged with each other: 22 sites.
  EXPECT_EQ(sites.size(), 22u);
  EXPECT_EQ(sites[0].frequency_mhz, 2100.0);
  EXPECT_EQ(sites[1].frequency_mhz, 900.0);
  const std::string gz =
      (std::filesystem::temp_directory_path() / "skyroute_towers.csv.gz").string();
  {
    std::ifstream in(towersCsv());
    std::stringstream text;
    text << in.rdbuf();
    gzFile out = gzopen(gz.c_str(), "wb");
    gzwrite(out, text.str().data(), static_cast<unsigned>(text.str().size()));
    gzclose(out);
  }
  spec.path = gz;
  TowerSelection again;
  const std::vector<Site> from_gzip = readList(spec, again);
  ASSERT_EQ(from_gzip.size(), sites.size());
  EXPECT_EQ(from_gzip[5].position.x, sites[5].position.x);
  EXPECT_EQ(again.rows, selection.rows);
  std::filesystem::remove(gz);
}

TEST(TowerList, ABadRowNamesFileLineAndColumn) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "skyroute_bad_towers.csv").string();
  const auto error = [&](const std::string& row) {
    std::ofstream(path) << "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,"
                           "updated,averageSignal\n"
                        << "LTE,502,12,1,15616257,30,101.75,2.91,1000,5,1,0,0,0\n"
                        << row << "\n";
    try {
      TowerSelection selection;
      readList(specFor(path), selection);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("LTE,502,12,1,15616257,30,101.75,north,1000,5,1,0,0,0"),
            path + ":3:8: lat: must be a latitude in -90..90, got 'north'");
  EXPECT_EQ(error("LTE,502,12,1,15616257,30,191.75,2.9,1000,5,1,0,0,0"),
            path + ":3:7: lon: must be a longitude in -180..180, got '191.75'");
  EXPECT_EQ(error("LTE,5020,12,1,15616257,30,101.75,2.9,1000,5,1,0,0,0"),
            path + ":3:2: mcc: must be a whole number in 0..999, got '5020'");
  EXPECT_EQ(error("WIMAX,502,12,1,1,30,101.75,2.9,1000,5,1,0,0,0"),
            path + ":3:1: radio: must be one of GSM, UMTS, CDMA, LTE, NR, got 'WIMAX'");
  EXPECT_THAT(error("LTE,502,12,1,15616257,30,101.75,2.9"),
              HasSubstr(path + ":3: a tower row has 14 columns"));
  std::filesystem::remove(path);
}

TEST(TowerList, ASelectionThatEndsEmptySaysWhichFilterRemovedHowManyRows) {
  const std::string yaml = std::string(
                               "name: empty\narea: {width_m: 10000, height_m: 4000, cell_size_m: "
                               "250, origin: {latitude_deg: 2.9, longitude_deg: 101.74}}\n"
                               "sites_from: {file: ") +
                           towersCsv() +
                           ", radio: [NR], mcc: 502, net: [13]}\nstart: [0, 0]\ngoal: [1, 1]\n";
  try {
    parseScenario(yaml, "empty.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr("empty.yaml:3:13: sites_from: no tower is left: made_up_towers.csv: 66 rows; "
                  "0 cells kept as 0 sites (removed: 65 not NR, 1 of another mcc / net)"));
  }
}

}  // namespace
}  // namespace skyroute
