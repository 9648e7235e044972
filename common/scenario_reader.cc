// Reads a scenario from YAML and validates every key, value and the map as a whole.
#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "common/fleet_reader.h"
#include "common/scenario.h"
#include "common/scenario_blocks.h"
#include "common/scenario_places.h"
#include "common/seeds.h"
#include "common/state_moves.h"
#include "common/tower_list.h"
#include "common/yaml_node.h"

namespace skyroute {
namespace {

// The smallest cell: below a centimetre the grid is not a map any more.
constexpr double kMinCellM = 0.01;

Grid readArea(const ConfigNode& root) {
  const ConfigNode area = root.child("area");
  area.allowOnlyKeys({"width_m", "height_m", "cell_size_m", "origin"});
  const double cell = area.number("cell_size_m", 250.0, kMinCellM, 1e5);
  const double width = area.child("width_m").asNumber();
  const double height = area.child("height_m").asNumber();
  const auto cellsAlong = [&](const char* key, double extent) {
    const ConfigNode node = area.child(key);
    if (!(extent > 0.0 && extent <= kMaxExtentM))
      node.fail(rangeMessage(extent, 0.0, kMaxExtentM, true, false));
    const double cells = extent / cell;
    if (std::fabs(cells - std::round(cells)) > 1e-9 || cells < 1.0) {
      node.fail("must be a whole number of cells of cell_size_m = " +
                std::to_string(static_cast<int>(cell)) + " m");
    }
    return static_cast<long long>(std::round(cells));
  };
  const long long cols = cellsAlong("width_m", width);
  const long long rows = cellsAlong("height_m", height);
  if (cols * rows > kMaxCells) {
    area.fail("the grid has " + std::to_string(cols * rows) + " cells, more than " +
              std::to_string(kMaxCells));
  }
  return Grid(static_cast<int>(cols), static_cast<int>(rows), cell);
}

void readPcis(const ConfigNode& node, Site& site) {
  const auto pci = node.optionalChild("pci");
  if (!pci) return;
  const auto add = [&](const ConfigNode& item) {
    const long long v = item.asInteger();
    if (v < 0 || v > 1007)
      item.fail("must be a physical cell id in 0..1007, got " + std::to_string(v));
    site.pcis.push_back(static_cast<int>(v));
  };
  if (!pci->isSequence()) return add(*pci);
  for (std::size_t i = 0; i < pci->size(); ++i) add(pci->at(i));
}

// `sites` (each on the map or on the earth) and the sites of `sites_from`, a tower list.
std::vector<Site> readSites(const ConfigNode& root, const PlaceContext& places) {
  std::vector<Site> sites;
  std::set<std::string> names;
  const auto list = root.optionalChild("sites");
  if (list) list->requireSequence();
  for (std::size_t i = 0; list && i < list->size(); ++i) {
    const ConfigNode node = list->at(i);
    node.allowOnlyKeys({"name", "x_m", "y_m", "latitude_deg", "longitude_deg", "antenna_height_m",
                        "tx_power_dbm", "frequency_mhz", "pci"});
    Site site;
    site.name = node.string("name", "BS" + std::to_string(i + 1));
    if (!names.insert(site.name).second) {
      node.child("name").fail("site name '" + site.name + "' is used twice");
    }
    site.position = readPosition(node, places);
    site.antenna_height_m = node.number("antenna_height_m", 30.0, 0.0, 500.0);
    site.tx_power_dbm = node.number("tx_power_dbm", 46.0, -30.0, 80.0);
    site.frequency_mhz = node.number("frequency_mhz", 1800.0, 400.0, 100000.0);
    readPcis(node, site);
    sites.push_back(site);
  }
  if (const auto from = root.optionalChild("sites_from")) {
    const TowerListSpec spec = readTowerListSpec(*from, from->file());
    if (!places.projection) from->fail("a tower list needs area.origin to place its towers");
    TowerSelection selection;
    for (Site& site : readTowerList(spec, *places.projection, places.grid, selection)) {
      if (!names.insert(site.name).second) {
        from->fail("site name '" + site.name + "' of the tower list is also in sites");
      }
      sites.push_back(std::move(site));
    }
    if (selection.sites == 0) from->fail("no tower is left: " + selection.summary(spec));
    places.notes.push_back("sites_from " + selection.summary(spec));
  }
  if (sites.empty()) root.child("sites").fail("at least one base-station site is needed");
  return sites;
}

// No-fly areas: cells, inclusive rectangles of cells (`from`, `to`: cells or places) and
// polygons of places (the cells whose centre is inside).
std::vector<Cell> readNoFly(const ConfigNode& root, const PlaceContext& places) {
  const Grid& grid = places.grid;
  std::vector<Cell> cells;
  const auto list = root.optionalChild("no_fly");
  if (!list) return cells;
  list->requireSequence();
  std::vector<char> seen(static_cast<std::size_t>(grid.cellCount()), 0);
  const auto add = [&](Cell c) {
    auto& flag = seen[static_cast<std::size_t>(grid.index(c))];
    if (!flag) cells.push_back(c);
    flag = 1;
  };
  for (std::size_t i = 0; i < list->size(); ++i) {
    const ConfigNode item = list->at(i);
    const std::string what = "no_fly[" + std::to_string(i) + "]";
    if (item.isMap() && item.has("polygon")) {
      item.allowOnlyKeys({"polygon"});
      for (Cell c : polygonCells(item.child("polygon"), places)) add(c);
    } else if (item.isMap() && (item.has("from") || item.has("to"))) {
      item.allowOnlyKeys({"from", "to"});
      const Cell from = readPlaceCell(item.child("from"), places, what + ".from");
      const Cell to = readPlaceCell(item.child("to"), places, what + ".to");
      if (to.x < from.x || to.y < from.y) item.fail("'to' must not be west or south of 'from'");
      for (int y = from.y; y <= to.y; ++y)
        for (int x = from.x; x <= to.x; ++x) add({x, y});
    } else {
      add(readPlaceCell(item, places, what));
    }
  }
  return cells;
}

// flight: one altitude_m, or altitudes_m (ascending layers) with start_altitude_m.
void readFlight(const ConfigNode& flight, Scenario& s) {
  flight.allowOnlyKeys({"altitude_m", "altitudes_m", "start_altitude_m", "speed_mps"});
  s.speed_mps = flight.number("speed_mps", s.speed_mps, 0.0, 500.0, true);
  if (!flight.has("altitudes_m")) {
    if (flight.has("start_altitude_m")) {
      flight.child("start_altitude_m").fail("needs flight.altitudes_m (the layers to start in)");
    }
    s.altitude_m = flight.number("altitude_m", s.altitude_m, 0.0, 10000.0, true);
    return;
  }
  if (flight.has("altitude_m")) {
    flight.child("altitude_m").fail("give altitude_m (one altitude) or altitudes_m, not both");
  }
  const ConfigNode layers = flight.child("altitudes_m");
  layers.requireSequence();
  s.altitudes_m.clear();
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const double h = layers.at(i).asNumber();
    if (!(h > 0.0 && h <= 10000.0)) layers.at(i).fail("an altitude must be in (0, 10000] m");
    if (!s.altitudes_m.empty() && !(h > s.altitudes_m.back())) {
      layers.at(i).fail("altitudes must ascend, each above the one before");
    }
    s.altitudes_m.push_back(h);
  }
  if (s.altitudes_m.size() < 2) layers.fail("two or more layers (one altitude: altitude_m)");
  if (s.altitudes_m.size() > static_cast<std::size_t>(kMaxLayers)) {
    layers.fail("at most " + std::to_string(kMaxLayers) + " layers");
  }
  const double start = flight.number("start_altitude_m", s.altitudes_m.front(), 0.0, 10000.0);
  const auto it = std::find(s.altitudes_m.begin(), s.altitudes_m.end(), start);
  if (it == s.altitudes_m.end()) {
    flight.child("start_altitude_m").fail("must be one of flight.altitudes_m");
  }
  s.start_layer = static_cast<int>(it - s.altitudes_m.begin());
  s.altitude_m = start;
}

std::vector<std::uint64_t> readSeeds(const ConfigNode& root) {
  const auto node = root.optionalChild("seeds");
  if (!node) return {1};
  try {
    if (node->isScalar()) return parseSeedList(node->asString());
    node->requireSequence();
    std::string joined;
    for (std::size_t i = 0; i < node->size(); ++i) {
      if (node->at(i).asInteger() < 0) node->at(i).fail("a seed must not be negative");
      joined += (i ? "," : "") + std::to_string(node->at(i).asInteger());
    }
    if (joined.empty()) node->fail("at least one seed is needed");
    return parseSeedList(joined);
  } catch (const UsageError& e) {
    node->fail(e.what());
  }
}

std::optional<GeoPoint> readOrigin(const ConfigNode& root) {
  const auto origin = root.child("area").optionalChild("origin");
  if (!origin) return std::nullopt;
  origin->allowOnlyKeys({"latitude_deg", "longitude_deg"});
  origin->child("latitude_deg");  // both are required: child() names a missing one
  origin->child("longitude_deg");
  return GeoPoint{origin->number("latitude_deg", 0.0, -85.0, 85.0),
                  origin->number("longitude_deg", 0.0, -180.0, 180.0)};
}

// The move set, which must climb and descend exactly when there are layers.
ActionSet readActions(const ConfigNode& root, std::size_t layers) {
  const ActionSet actions = root.choice("actions", ActionSet::kStandard, kActionSetNames);
  if (changesAltitude(actions) != (layers > 1)) {
    (root.has("actions") ? root.child("actions") : root.child("flight"))
        .fail(layers > 1
                  ? "flight.altitudes_m gives layers: the UAV needs a way between them "
                    "(standard_3d or kings_3d)"
                  : std::string(actionSetName(actions)) +
                        " climbs and descends between layers: give flight.altitudes_m (two or "
                        "more)");
  }
  return actions;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source_name) {
  const ConfigNode root = ConfigNode::parse(yaml_text, source_name);
  root.allowOnlyKeys({"name", "description", "seeds", "area", "flight", "sites", "sites_from",
                      "start", "goal", "no_fly", "actions", "rewards", "episode", "channel",
                      "learning", "parallel_envs", "vehicle", "metrics", "fleet"});
  Scenario s;
  s.source_file = source_name;
  s.name = root.string("name", "scenario");
  s.description = root.string("description", "");
  s.grid = readArea(root);
  s.geo_origin = readOrigin(root);
  if (const auto flight = root.optionalChild("flight")) readFlight(*flight, s);
  s.altitudes_m = s.altitudes_m.size() > 1 ? s.altitudes_m : std::vector<double>{s.altitude_m};
  std::optional<MapProjection> projection;
  if (s.geo_origin) projection.emplace(mapProjection(s, "area.origin"));
  const PlaceContext places{s.grid, projection ? &*projection : nullptr, s.placement_notes};
  s.sites = readSites(root, places);
  s.no_fly = readNoFly(root, places);

  s.actions = readActions(root, s.altitudes_m.size());
  s.rewards = readRewards(root);
  s.vehicle = readVehicle(root);
  s.metrics = readMetrics(root);
  if (const auto episode = root.optionalChild("episode")) {
    episode->allowOnlyKeys({"max_steps"});
    s.max_steps = static_cast<int>(episode->integer("max_steps", s.max_steps, 1, 100'000'000));
  }
  s.channel = readChannel(root);
  s.learning = readLearning(root);
  s.seeds = readSeeds(root);
  s.parallel_envs = static_cast<int>(root.integer("parallel_envs", 1, 1, 4096));

  if (s.learning.federation.missions == FederationMissions::kFromFleet && !root.has("fleet"))
    root.child("learning")
        .child("federation")
        .child("missions")
        .fail("fleet needs a fleet: block (its missions are the learners')");
  if (const auto fleet = root.optionalChild("fleet")) {
    s.fleet = readFleet(*fleet, s, places);
    // A fleet scenario may leave out the single UAV's ends: the first mission's.
    if (!root.has("start") && !root.has("goal")) {
      s.start = s.fleet.missions.front().start;
      s.goal = s.fleet.missions.front().goal;
      s.start.z = s.goal.z = 0;
      return s;
    }
  }
  const ConfigNode start = root.child("start");
  const ConfigNode goal = root.child("goal");
  s.start = readPlaceCell(start, places, "start");
  s.goal = readPlaceCell(goal, places, "goal");
  for (Cell c : s.no_fly) {
    if (c == s.start) start.fail("the take-off cell is a no-fly cell");
    if (c == s.goal) goal.fail("the destination cell is a no-fly cell");
  }
  if (s.start == s.goal) goal.fail("the destination must differ from the take-off cell");
  if (!reachableOnTheMap(s, s.start, s.goal)) {
    goal.fail(std::string("unreachable from the take-off cell with the '") +
              actionSetName(s.actions) + "' action set: no-fly cells block every route");
  }
  return s;
}

}  // namespace skyroute
