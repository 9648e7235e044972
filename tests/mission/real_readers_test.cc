// The GeoJSON and KML exports read by a reader someone else wrote: GDAL's ogrinfo
// (Debian gdal-bin). Layers, feature counts, EPSG:4326, and the route's vertices back
// on the map within 0.1 m of their cell centres.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mission/export_formats.h"
#include "mission/route.h"
#include "tests/mission/mission_test_util.h"

namespace skyroute {
namespace {

using ::testing::HasSubstr;

std::string written(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("skyroute_readers_" + name);
  std::ofstream(path) << text;
  return path.string();
}

// Layer name -> feature count, from `ogrinfo -so -al`.
std::map<std::string, int> layers(const std::string& summary) {
  std::map<std::string, int> counts;
  const std::regex layer(R"(Layer name: ([^\n]+)\n(?:[^\n]*\n)*?Feature Count: (\d+))");
  for (auto it = std::sregex_iterator(summary.begin(), summary.end(), layer);
       it != std::sregex_iterator(); ++it) {
    counts[(*it)[1]] = std::stoi((*it)[2]);
  }
  return counts;
}

// The vertices of the first LINESTRING Z ogrinfo prints, as (lon, lat).
std::vector<GeoPoint> firstLineString(const std::string& dump) {
  const auto start = dump.find("LINESTRING Z (");
  EXPECT_NE(start, std::string::npos);
  std::vector<GeoPoint> points;
  if (start == std::string::npos) return points;
  std::istringstream in(dump.substr(start + 14, dump.find(')', start) - start - 14));
  std::string vertex;
  while (std::getline(in, vertex, ',')) {
    std::istringstream v(vertex);
    GeoPoint p;
    double altitude = 0;
    v >> p.longitude_deg >> p.latitude_deg >> altitude;
    EXPECT_EQ(altitude, 80.0);
    points.push_back(p);
  }
  return points;
}

void expectTheRouteOnItsCellCentres(const std::vector<GeoPoint>& read) {
  const Scenario s = test::towerListScenario();
  const MapProjection projection = mapProjection(s, "test");
  const std::vector<Point> centres = turnPoints(s.grid, test::handRoute());
  ASSERT_EQ(read.size(), centres.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_LT(distance(projection.toMap(read[i]), centres[i]), 0.1) << "vertex " << i;
  }
}

TEST(RealReaders, OgrinfoReadsTheGeoJsonExport) {
  const std::string path = written("route.geojson", writeGeoJson(test::handMission()));
  const std::string summary = test::commandOutput("ogrinfo -ro -so -al " + path + " 2>&1");
  ASSERT_THAT(summary, HasSubstr("using driver `GeoJSON' successful")) << summary;
  EXPECT_THAT(summary, HasSubstr("ID[\"EPSG\",4326]"));
  EXPECT_EQ(layers(summary),
            (std::map<std::string, int>{{"skyroute_readers_route", 1 + 4 + 11 + 1 + 11}}));
  const std::string dump = test::commandOutput("ogrinfo -ro -al -where \"kind = 'route'\" " + path);
  EXPECT_THAT(dump, HasSubstr("algorithm (String) = qlearning"));
  expectTheRouteOnItsCellCentres(firstLineString(dump));
  std::filesystem::remove(path);
}

TEST(RealReaders, OgrinfoReadsTheKmlExport) {
  const std::string path = written("route.kml", writeKml(test::handMission()));
  const std::string summary = test::commandOutput("ogrinfo -ro -so -al " + path + " 2>&1");
  ASSERT_THAT(summary, HasSubstr("KML' successful")) << summary;
  EXPECT_THAT(summary, HasSubstr("ID[\"EPSG\",4326]"));
  const auto counts = layers(summary);
  EXPECT_EQ(counts.at("Route"), 1);
  EXPECT_EQ(counts.at("Sites"), 11);
  EXPECT_EQ(counts.at("No-fly areas"), 1);
  EXPECT_GE(counts.at("Coverage along the route"), 2);  // the hand route leaves the zone
  const std::string dump = test::commandOutput("ogrinfo -ro " + path + " Route");
  expectTheRouteOnItsCellCentres(firstLineString(dump));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace skyroute
