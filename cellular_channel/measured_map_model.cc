#include "cellular_channel/measured_map_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/csv.h"
#include "common/file_io.h"
#include "common/yaml_node.h"

namespace skyroute {

namespace {

namespace fs = std::filesystem;
constexpr int kMaxPci = 1007;  // LTE uses 0-503, NR 0-1007 (3GPP TS 36.211, TS 38.211)

long long bucketKey(Point p, double bucket_m) {
  const auto bx = static_cast<long long>(std::floor(p.x / bucket_m));
  const auto by = static_cast<long long>(std::floor(p.y / bucket_m));
  return bx * 1000003LL + by;
}

// The columns of one log file; -1 where absent.
struct LogColumns {
  int latitude = -1, longitude = -1;
  std::vector<std::array<int, 3>> cells;  // (pci, rsrp, rsrq) per serving / detected cell
};

LogColumns findColumns(const std::vector<std::string>& header, const std::string& file,
                       const ConfigNode& where) {
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  LogColumns c;
  c.latitude = column("Latitude");
  c.longitude = column("Longitude");
  for (const char* required : {"Latitude", "Longitude", "Physical cell identity (LTE pcell)",
                               "RSRP (LTE pcell)", "RSRQ (LTE pcell)"}) {
    if (column(required) < 0)
      where.fail(file + ": no column '" + required + "' (drive-test layout)");
  }
  c.cells.push_back({column("Physical cell identity (LTE pcell)"), column("RSRP (LTE pcell)"),
                     column("RSRQ (LTE pcell)")});
  for (int k = 1; k <= 9; ++k) {
    const std::string suffix = " (LTE detected) - " + std::to_string(k);
    const std::array<int, 3> cell = {column("Physical cell identity" + suffix),
                                     column("RSRP" + suffix), column("RSRQ" + suffix)};
    if (cell[0] >= 0 && cell[1] >= 0 && cell[2] >= 0) c.cells.push_back(cell);
  }
  return c;
}

}  // namespace

// One row of a log into its layer; a row without a position, or a cell not logged in
// it, adds nothing. Positions and cell ids out of their range go to `bad` (they would
// not fit the map's arithmetic: found by fuzz/fuzz_drive_test_log.cc).
template <class Bad>
void addLogRow(MeasuredLayer& layer, const std::vector<std::string>& f, const LogColumns& c,
               const MapProjection& projection, double bucket_m, Bad bad) {
  double latitude = 0, longitude = 0;
  if (!csvNumber(f, c.latitude, latitude) || !csvNumber(f, c.longitude, longitude)) return;
  if (std::abs(latitude) > 90.0 || std::abs(longitude) > 180.0)
    bad("latitude or longitude out of range: " + f[c.latitude] + ", " + f[c.longitude]);
  const Point p = projection.toMap({latitude, longitude});
  // A place about a quarter of the earth from area.origin has no transverse Mercator
  // position (PROJ gives infinity), which no bucket holds (found by
  // fuzz/fuzz_drive_test_log.cc: a longitude of 10 on a map at 101.7).
  if (!(std::abs(p.x) <= 2e7 && std::abs(p.y) <= 2e7))
    bad("the position " + f[c.latitude] + ", " + f[c.longitude] +
        " is not on this map's projection (more than 20000 km from area.origin)");
  for (const auto& cell : c.cells) {
    double pci = 0, rsrp = 0, rsrq = 0;
    if (!csvNumber(f, cell[0], pci) || !csvNumber(f, cell[1], rsrp) ||
        !csvNumber(f, cell[2], rsrq)) {
      continue;  // this cell was not logged in this row
    }
    if (pci < 0 || pci > kMaxPci || pci != std::floor(pci))
      bad("'" + f[cell[0]] + "' is not a physical cell id (0-" + std::to_string(kMaxPci) + ")");
    auto& samples = layer.by_pci[static_cast<int>(pci)];
    layer.buckets[static_cast<int>(pci)][bucketKey(p, bucket_m)].push_back(
        static_cast<int>(samples.size()));
    samples.push_back({p, rsrp, rsrq});
  }
}

std::vector<MeasuredLayer> readDriveTestLogs(const std::string& directory,
                                             const MapProjection& projection, double bucket_m,
                                             const ConfigNode& where) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) where.fail("no directory " + directory);
  std::map<double, MeasuredLayer> layers;
  const std::regex name(R"(^(\d+(\.\d+)?)m(-\d+)?\.csv$)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // the same order everywhere: same bits
  for (const fs::path& path : files) {
    std::smatch match;
    const std::string file = path.filename().string();
    if (!std::regex_match(file, match, name)) continue;
    const double altitude = std::stod(match[1].str());
    if (const auto why = unreadableDataFile(path.string(), UINTMAX_MAX))
      where.fail(path.string() + " " + *why);
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) where.fail(path.string() + ": empty file");
    const LogColumns c = findColumns(splitCsvLine(line), path.string(), where);
    MeasuredLayer& layer = layers[altitude];
    layer.altitude_m = altitude;
    for (int number = 2; std::getline(in, line); ++number) {
      addLogRow(layer, splitCsvLine(line), c, projection, bucket_m, [&](const std::string& what) {
        where.fail(path.string() + ":" + std::to_string(number) + ": " + what);
      });
    }
  }
  if (layers.empty()) where.fail("no drive-test log (<height>m.csv) in " + directory);
  std::vector<MeasuredLayer> result;
  for (auto& [altitude, layer] : layers) result.push_back(std::move(layer));
  return result;
}

MeasuredMapModel::MeasuredMapModel(const Scenario& scenario) : grid_(scenario.grid) {
  const ChannelSpec& spec = scenario.channel;
  if (!spec.parameters) {
    throw ConfigError(spec.model_location, "channel.parameters",
                      "measured_map needs parameters.data: the directory of drive-test logs");
  }
  const ConfigNode& node = *spec.parameters;
  node.allowOnlyKeys({"data", "radius_m", "altitude_gap_m"});
  radius_m_ = node.number("radius_m", radius_m_, 0.0, 10000.0, true);
  altitude_gap_m_ = node.number("altitude_gap_m", altitude_gap_m_, 0.0, 1000.0);
  const ConfigNode data = node.child("data");
  if (!scenario.geo_origin) {
    data.fail("measured_map needs area.origin (latitude_deg, longitude_deg) to place the logs");
  }
  fs::path directory = data.asString();
  if (directory.is_relative()) directory = fs::path(scenario.source_file).parent_path() / directory;
  layers_ = readDriveTestLogs(directory.string(), mapProjection(scenario, "measured_map"),
                              radius_m_, data);
}

bool MeasuredMapModel::layerValue(const MeasuredLayer& layer, int pci, Point p, double& rsrp,
                                  double& rsrq) const {
  const auto samples = layer.by_pci.find(pci);
  if (samples == layer.by_pci.end()) return false;
  const auto& buckets = layer.buckets.at(pci);
  double weight_sum = 0.0, rsrp_sum = 0.0, rsrq_sum = 0.0;
  const auto bx = static_cast<long long>(std::floor(p.x / radius_m_));
  const auto by = static_cast<long long>(std::floor(p.y / radius_m_));
  for (long long dx = -1; dx <= 1; ++dx) {
    for (long long dy = -1; dy <= 1; ++dy) {
      const auto bucket = buckets.find((bx + dx) * 1000003LL + (by + dy));
      if (bucket == buckets.end()) continue;
      for (const int i : bucket->second) {
        const MeasuredSample& s = samples->second[static_cast<std::size_t>(i)];
        const double d = distance(p, s.position);
        if (d > radius_m_) continue;
        const double w = 1.0 / std::max(d * d, 1.0);
        weight_sum += w;
        rsrp_sum += w * s.rsrp_dbm;
        rsrq_sum += w * s.rsrq_db;
      }
    }
  }
  if (weight_sum == 0.0) return false;
  rsrp = rsrp_sum / weight_sum;
  rsrq = rsrq_sum / weight_sum;
  return true;
}

LinkMeasurement MeasuredMapModel::link(const std::vector<Site>& sites, int site, Point uav,
                                       double altitude_m) const {
  const Site& s = sites[static_cast<std::size_t>(site)];
  LinkMeasurement m{site, kUnknownRsrpDbm, kUnknownRsrqDb, distance(uav, s.position), false};
  const auto logged = [&](int pci) {
    return std::any_of(layers_.begin(), layers_.end(),
                       [&](const MeasuredLayer& layer) { return layer.by_pci.count(pci) > 0; });
  };
  const auto found = std::find_if(s.pcis.begin(), s.pcis.end(), logged);
  if (found == s.pcis.end()) return m;
  const int pci = *found;
  // The nearest layer at or below and at or above the altitude that have data here,
  // each within altitude_gap_m; a layer at the altitude itself is used alone.
  const auto first_above =
      std::lower_bound(layers_.begin(), layers_.end(), altitude_m,
                       [](const MeasuredLayer& layer, double h) { return layer.altitude_m < h; });
  double rsrp_hi = 0, rsrq_hi = 0, rsrp_lo = 0, rsrq_lo = 0;
  const MeasuredLayer* upper = nullptr;
  for (auto it = first_above; it != layers_.end() && it->altitude_m - altitude_m <= altitude_gap_m_;
       ++it) {
    if (layerValue(*it, pci, uav, rsrp_hi, rsrq_hi)) {
      upper = &*it;
      break;
    }
  }
  if (upper && upper->altitude_m == altitude_m) {
    m.rsrp_dbm = rsrp_hi, m.rsrq_db = rsrq_hi, m.known = true;
    return m;
  }
  const MeasuredLayer* lower = nullptr;
  for (auto it = first_above; it != layers_.begin();) {
    --it;
    if (altitude_m - it->altitude_m > altitude_gap_m_) break;
    if (layerValue(*it, pci, uav, rsrp_lo, rsrq_lo)) {
      lower = &*it;
      break;
    }
  }
  if (!upper || !lower) return m;  // data on one side only: not extrapolated
  const double t = (altitude_m - lower->altitude_m) / (upper->altitude_m - lower->altitude_m);
  m.rsrp_dbm = rsrp_lo + t * (rsrp_hi - rsrp_lo);
  m.rsrq_db = rsrq_lo + t * (rsrq_hi - rsrq_lo);
  m.known = true;
  return m;
}

std::vector<Disc> MeasuredMapModel::reliableZone(const std::vector<Site>& sites, double altitude_m,
                                                 const ReliableZoneSpec& spec) const {
  std::vector<Disc> zone;
  if (altitude_m > spec.max_altitude_m) return zone;
  for (int cell = 0; cell < grid_.cellCount(); ++cell) {
    const Point centre = grid_.center(grid_.cellAt(cell));
    const LinkMeasurement* best = nullptr;
    std::vector<LinkMeasurement> links;
    for (int s = 0; s < static_cast<int>(sites.size()); ++s) {
      links.push_back(link(sites, s, centre, altitude_m));
    }
    for (const LinkMeasurement& l : links) {
      if (l.known && (!best || l.rsrp_dbm > best->rsrp_dbm)) best = &l;
    }
    if (!best || best->distance_m > spec.max_distance_m) continue;
    if (spec.min_rsrp_dbm && best->rsrp_dbm < *spec.min_rsrp_dbm) continue;
    if (spec.min_rsrq_db && best->rsrq_db < *spec.min_rsrq_db) continue;
    zone.push_back({centre, grid_.cellSize() / 2.0});
  }
  return zone;
}

}  // namespace skyroute
