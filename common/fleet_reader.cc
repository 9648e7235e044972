#include "common/fleet_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "common/csv.h"
#include "common/mission_draw.h"
#include "common/rng.h"
#include "common/state_moves.h"
#include "common/text_lines.h"

namespace skyroute {
namespace {

// Where a mission came from, for its errors: a YAML node or a CSV line.
struct MissionSource {
  std::optional<ConfigNode> node;
  SourceLocation line;
  [[noreturn]] void fail(const std::string& message) const {
    if (node) node->fail(message);
    throw ConfigError(line, "", message);
  }
};

void checkMission(const Scenario& s, const MapRegions& regions, const Mission& m,
                  const MissionSource& where) {
  if (isNoFlyCell(s, m.start))
    where.fail("mission " + m.id + ": the take-off cell is a no-fly cell");
  if (isNoFlyCell(s, m.goal)) where.fail("mission " + m.id + ": the destination is a no-fly cell");
  if (m.start.x == m.goal.x && m.start.y == m.goal.y)
    where.fail("mission " + m.id + ": the destination must differ from the take-off cell");
  if (!regions.connected(m.start, m.goal))
    where.fail("mission " + m.id + ": the destination is unreachable from the take-off");
}

Mission readListedMission(const ConfigNode& node, std::size_t index, const Scenario& s,
                          const PlaceContext& places) {
  node.allowOnlyKeys({"id", "start", "goal", "departure_s"});
  Mission m;
  m.id = node.string("id", "U" + std::to_string(index + 1));
  m.start = readPlaceCell(node.child("start"), places, "mission " + m.id + " start");
  m.goal = readPlaceCell(node.child("goal"), places, "mission " + m.id + " goal");
  m.start.z = m.goal.z = s.start_layer;
  m.departure_s = node.number("departure_s", 0.0, 0.0, 1e7);
  return m;
}

// The CSV's columns: id, departure_s, and each end by map metres or by the earth.
struct CsvColumns {
  int id = -1, departure = -1;
  int start[2] = {-1, -1}, goal[2] = {-1, -1};
  bool geographic = false;
};

CsvColumns csvColumns(const std::vector<std::string>& header, const SourceLocation& where) {
  CsvColumns c;
  std::map<std::string, int> at;
  for (std::size_t i = 0; i < header.size(); ++i) at[header[i]] = static_cast<int>(i);
  const auto column = [&](const std::string& name) {
    const auto it = at.find(name);
    return it == at.end() ? -1 : it->second;
  };
  c.id = column("id");
  c.departure = column("departure_s");
  c.geographic = column("start_latitude_deg") >= 0;
  const char* x = c.geographic ? "_latitude_deg" : "_x_m";
  const char* y = c.geographic ? "_longitude_deg" : "_y_m";
  for (int end = 0; end < 2; ++end) {
    int* cols = end == 0 ? c.start : c.goal;
    const std::string prefix = end == 0 ? "start" : "goal";
    cols[0] = column(prefix + x);
    cols[1] = column(prefix + y);
  }
  if (c.id < 0 || c.start[0] < 0 || c.start[1] < 0 || c.goal[0] < 0 || c.goal[1] < 0) {
    throw ConfigError(where, "",
                      "a mission list's header names id, start_x_m, start_y_m, goal_x_m, "
                      "goal_y_m and optionally departure_s (or start_latitude_deg, "
                      "start_longitude_deg, goal_latitude_deg, goal_longitude_deg)");
  }
  return c;
}

Cell snapped(Point p, const Grid& grid, const MissionSource& where, const std::string& what) {
  const Cell c{static_cast<int>(std::floor(p.x / grid.cellSize())),
               static_cast<int>(std::floor(p.y / grid.cellSize()))};
  if (!(p.x >= 0.0 && p.y >= 0.0) || !grid.contains(c)) where.fail(what + " is off the map");
  return c;
}

std::vector<std::pair<Mission, MissionSource>> readMissionFile(const ConfigNode& node,
                                                               const Scenario& s,
                                                               const PlaceContext& places) {
  std::filesystem::path path = node.asString();
  if (path.is_relative()) path = std::filesystem::path(node.file()).parent_path() / path;
  TextLines lines(path.string(), "the mission list", "a mission list (a row has 6 short fields)");
  std::string line;
  if (!lines.next(line, 1)) node.fail("the mission list " + path.string() + " is empty");
  const CsvColumns c = csvColumns(splitCsvLine(line), {path.string(), 1, 0});
  if (c.geographic && !places.projection)
    node.fail("a mission list by latitude and longitude needs area.origin");
  std::vector<std::pair<Mission, MissionSource>> missions;
  for (long long number = 2; lines.next(line, number); ++number) {
    if (line.empty()) continue;
    const MissionSource where{std::nullopt, {path.string(), number, 0}};
    const std::vector<std::string> f = splitCsvLine(line);
    double v[4] = {0, 0, 0, 0}, departure = 0.0;
    const int cols[4] = {c.start[0], c.start[1], c.goal[0], c.goal[1]};
    for (int k = 0; k < 4; ++k)
      if (!csvNumber(f, cols[k], v[k])) where.fail("a mission row needs 4 numbers for its ends");
    if (c.departure >= 0 && !csvNumber(f, c.departure, departure))
      where.fail("departure_s is not a number");
    if (departure < 0.0) where.fail("departure_s must be >= 0");
    Mission m;
    m.id = static_cast<std::size_t>(c.id) < f.size() ? f[static_cast<std::size_t>(c.id)] : "";
    if (m.id.empty()) where.fail("a mission needs an id");
    const auto point = [&](double a, double b) {
      return c.geographic ? places.projection->toMap({a, b}) : Point{a, b};
    };
    m.start = snapped(point(v[0], v[1]), s.grid, where, "mission " + m.id + "'s take-off");
    m.goal = snapped(point(v[2], v[3]), s.grid, where, "mission " + m.id + "'s destination");
    m.start.z = m.goal.z = s.start_layer;
    m.departure_s = departure;
    missions.push_back({m, where});
  }
  return missions;
}

// `count` missions between free cells at least `min_trip_m` apart, departing together,
// their take-offs the separation apart, from the seed's own stream.
std::vector<Mission> generateMissions(const ConfigNode& node, const Scenario& s,
                                      double separation_m) {
  node.allowOnlyKeys({"count", "seed", "min_trip_m"});
  const int count = static_cast<int>(node.integer("count", 8, 1, 100'000));
  Rng rng(static_cast<std::uint64_t>(node.integer("seed", 1, 0, 1LL << 62)), "fleet.generate");
  MissionDraw draw;
  draw.count = count;
  draw.min_trip_m = node.number("min_trip_m", 0.0, 0.0, 1e7);
  draw.separation_m = separation_m;
  std::vector<Mission> missions = drawMissions(s, draw, rng);
  if (static_cast<int>(missions.size()) < count)
    node.fail("cannot place that many missions on this map");
  return missions;
}

SharedNetworkSpec readNetwork(const ConfigNode& node) {
  node.allowOnlyKeys({"bandwidth_mhz", "p0_dbm", "alpha", "ue_max_power_dbm",
                      "site_noise_figure_db", "sample_s", "heard_sites"});
  SharedNetworkSpec n;
  n.bandwidth_mhz = node.number("bandwidth_mhz", n.bandwidth_mhz, 1.4, 400.0);
  n.p0_dbm = node.number("p0_dbm", n.p0_dbm, -126.0, 24.0);  // TS 36.331's p0-Nominal range
  n.alpha = node.number("alpha", n.alpha, 0.0, 1.0);
  n.ue_max_power_dbm = node.number("ue_max_power_dbm", n.ue_max_power_dbm, -40.0, 33.0);
  n.site_noise_figure_db = node.number("site_noise_figure_db", n.site_noise_figure_db, 0.0, 20.0);
  n.sample_s = node.number("sample_s", n.sample_s, 0.01, 3600.0);
  n.heard_sites = static_cast<int>(node.integer("heard_sites", 0, 0, 1'000'000));
  return n;
}

FleetInterferenceSpec readInterference(const ConfigNode& node) {
  node.allowOnlyKeys({"outage_per_s", "rise_per_db_s", "max_rounds"});
  FleetInterferenceSpec i;
  i.outage_per_s = node.number("outage_per_s", i.outage_per_s, -1e6, 0.0);
  i.rise_per_db_s = node.number("rise_per_db_s", i.rise_per_db_s, -1e6, 0.0);
  i.max_rounds = static_cast<int>(node.integer("max_rounds", i.max_rounds, 1, 1000));
  return i;
}

}  // namespace

FleetSpec readFleet(const ConfigNode& node, const Scenario& s, const PlaceContext& places) {
  node.allowOnlyKeys({"missions", "missions_from", "generate", "separation_m",
                      "vertical_separation_m", "c2_rate_kbps", "ground_hold_cost", "network",
                      "interference"});
  FleetSpec fleet;
  fleet.separation_m = node.number("separation_m", fleet.separation_m, 0.0, 1e5);
  fleet.vertical_separation_m =
      node.number("vertical_separation_m", fleet.vertical_separation_m, 0.0, 1e4);
  fleet.c2_rate_kbps = node.number("c2_rate_kbps", fleet.c2_rate_kbps, 0.0, 1e6, true);
  if (node.has("ground_hold_cost"))
    fleet.ground_hold_cost = node.number("ground_hold_cost", 0.0, 0.0, 1e5);
  if (const auto n = node.optionalChild("network")) fleet.network = readNetwork(*n);
  if (const auto i = node.optionalChild("interference")) fleet.interference = readInterference(*i);
  const int given = (node.has("missions") ? 1 : 0) + (node.has("missions_from") ? 1 : 0) +
                    (node.has("generate") ? 1 : 0);
  if (given != 1) node.fail("give exactly one of missions, missions_from and generate");
  std::vector<std::pair<Mission, MissionSource>> missions;
  if (const auto list = node.optionalChild("missions")) {
    list->requireSequence();
    for (std::size_t i = 0; i < list->size(); ++i)
      missions.push_back({readListedMission(list->at(i), i, s, places), {list->at(i), {}}});
  } else if (const auto file = node.optionalChild("missions_from")) {
    missions = readMissionFile(*file, s, places);
  } else {
    for (Mission& m : generateMissions(node.child("generate"), s, fleet.separation_m))
      missions.push_back({m, {node.child("generate"), {}}});
  }
  if (missions.empty()) node.fail("a fleet needs at least one mission");
  std::set<std::string> ids;
  const MapRegions regions(s);
  for (const auto& [m, where] : missions) {
    if (!ids.insert(m.id).second) where.fail("mission id '" + m.id + "' is used twice");
    checkMission(s, regions, m, where);
    for (const Mission& other : fleet.missions) {
      const double apart = distance(s.grid.center(m.start), s.grid.center(other.start));
      if (other.departure_s == m.departure_s && apart < fleet.separation_m) {
        char text[64];
        std::snprintf(text, sizeof text, " take off at the same time %.1f m apart", apart);
        where.fail("missions " + other.id + " and " + m.id + text +
                   ", closer than fleet.separation_m");
      }
    }
    fleet.missions.push_back(m);
  }
  return fleet;
}

}  // namespace skyroute
