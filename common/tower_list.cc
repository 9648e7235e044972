#include "common/tower_list.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "common/csv.h"
#include "common/text_lines.h"
#include "common/yaml_node.h"

namespace skyroute {
namespace {

constexpr const char* kColumns[] = {"radio",      "mcc",     "net",     "area",         "cell",
                                    "unit",       "lon",     "lat",     "range",        "samples",
                                    "changeable", "created", "updated", "averageSignal"};
constexpr int kColumnCount = 14;
enum Column { kRadio, kMcc, kNet, kArea, kCell, kUnit, kLon, kLat, kRange, kSamples };

struct TowerRow {
  std::string radio;
  int mcc = 0, net = 0;
  long long cell = 0, unit = -1;
  Point position;
};

// A site being gathered: the sum of its cells' positions, for their mean.
struct MastGroup {
  Site site;
  std::string radio;
  int mcc = 0, net = 0;
  long long enb = -1;
  Point first, sum;
  int cells = 0;
};

bool wholeNumber(const std::string& text, long long& value) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

bool knownRadio(const std::string& radio, const TowerListSpec& spec) {
  return spec.frequency_mhz.count(radio) > 0;
}

TowerRow parseRow(const std::vector<std::string>& f, const TowerListSpec& spec, long long line) {
  const auto bad = [&](int column, const std::string& what) {
    throw ConfigError(
        {spec.path, line, column + 1}, kColumns[column],
        what + (column < static_cast<int>(f.size()) ? ", got " + quotedExcerpt(f[column]) : ""));
  };
  if (static_cast<int>(f.size()) != kColumnCount) {
    throw ConfigError({spec.path, line, 0}, "",
                      "a tower row has 14 columns (radio,mcc,net,area,cell,unit,lon,lat,range,"
                      "samples,changeable,created,updated,averageSignal), this one has " +
                          std::to_string(f.size()));
  }
  TowerRow row;
  row.radio = f[kRadio];
  if (!knownRadio(row.radio, spec)) bad(kRadio, "must be one of GSM, UMTS, CDMA, LTE, NR");
  const auto integer = [&](int column, long long min, long long max) {
    long long v = 0;
    if (!wholeNumber(f[column], v) || v < min || v > max) {
      bad(column, "must be a whole number in " + std::to_string(min) + ".." + std::to_string(max));
    }
    return v;
  };
  row.mcc = static_cast<int>(integer(kMcc, 0, 999));
  row.net = static_cast<int>(integer(kNet, 0, 999999));
  integer(kArea, 0, 1LL << 32);
  row.cell = integer(kCell, 0, 1LL << 40);
  if (!f[kUnit].empty()) row.unit = integer(kUnit, -1, 1LL << 20);
  double lon = 0, lat = 0;
  if (!csvNumber(f, kLon, lon) || lon < -180.0 || lon > 180.0)
    bad(kLon, "must be a longitude in -180..180");
  if (!csvNumber(f, kLat, lat) || lat < -90.0 || lat > 90.0)
    bad(kLat, "must be a latitude in -90..90");
  integer(kRange, 0, 1LL << 31);
  integer(kSamples, 0, 1LL << 31);
  row.position = {lon, lat};  // degrees until projected
  return row;
}

// The map plus the margin in WGS84, to pass over far rows without projecting them: the
// bounds of points along the enlarged map's edges, widened by a hundredth of a degree
// (the edges of a transverse Mercator rectangle bow slightly in latitude and longitude).
struct GeoBox {
  double min_lat = 90, max_lat = -90, min_lon = 180, max_lon = -180;
  bool contains(double lat, double lon) const {
    return lat >= min_lat && lat <= max_lat && lon >= min_lon && lon <= max_lon;
  }
};

GeoBox boxAround(const MapProjection& projection, const Grid& grid, double margin_m) {
  const double w = grid.cols() * grid.cellSize(), h = grid.rows() * grid.cellSize();
  GeoBox box;
  constexpr int kSteps = 16;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps;
    for (const Point p : {Point{-margin_m + t * (w + 2 * margin_m), -margin_m},
                          Point{-margin_m + t * (w + 2 * margin_m), h + margin_m},
                          Point{-margin_m, -margin_m + t * (h + 2 * margin_m)},
                          Point{w + margin_m, -margin_m + t * (h + 2 * margin_m)}}) {
      const GeoPoint g = projection.toGeo(p);
      box.min_lat = std::min(box.min_lat, g.latitude_deg),
      box.max_lat = std::max(box.max_lat, g.latitude_deg);
      box.min_lon = std::min(box.min_lon, g.longitude_deg),
      box.max_lon = std::max(box.max_lon, g.longitude_deg);
    }
  }
  box.min_lat -= 0.01, box.max_lat += 0.01, box.min_lon -= 0.01, box.max_lon += 0.01;
  return box;
}

bool wantedNetwork(const TowerRow& row, const TowerListSpec& spec) {
  if (spec.mcc && row.mcc != *spec.mcc) return false;
  return spec.nets.empty() ||
         std::find(spec.nets.begin(), spec.nets.end(), row.net) != spec.nets.end();
}

// The masts being gathered, found by eNB id (LTE) or by a bucket of positions
// `merge_within_m` wide (the others: the 3 x 3 buckets around a cell hold every site
// within that distance), so that a list of many masts merges in one pass.
class MastGroups {
 public:
  explicit MastGroups(const TowerListSpec& spec) : spec_(spec) {}

  void add(const TowerRow& row) {
    MastGroup* group = find(row);
    if (!group) group = &create(row);
    group->sum = {group->sum.x + row.position.x, group->sum.y + row.position.y};
    ++group->cells;
    const bool has_pci =
        (row.radio == "LTE" && row.unit <= 503) || (row.radio == "NR" && row.unit <= 1007);
    auto& pcis = group->site.pcis;
    if (has_pci && row.unit >= 0 && std::find(pcis.begin(), pcis.end(), row.unit) == pcis.end()) {
      pcis.push_back(static_cast<int>(row.unit));
    }
  }

  std::vector<Site> sites() {
    std::vector<Site> sites;
    for (MastGroup& g : groups_) {
      g.site.position = {g.sum.x / g.cells, g.sum.y / g.cells};
      sites.push_back(g.site);
    }
    return sites;
  }

 private:
  using Key = std::tuple<std::string, int, int, long long, long long>;  // radio, mcc, net, a, b

  std::pair<long long, long long> bucket(Point p) const {
    const double size = std::max(spec_.merge_within_m, 1.0);
    return {static_cast<long long>(std::floor(p.x / size)),
            static_cast<long long>(std::floor(p.y / size))};
  }

  MastGroup* find(const TowerRow& row) {
    if (row.radio == "LTE") {
      const auto it = index_.find({row.radio, row.mcc, row.net, row.cell >> 8, 0});
      return it == index_.end() ? nullptr : &groups_[it->second.front()];
    }
    const auto [bx, by] = bucket(row.position);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = index_.find({row.radio, row.mcc, row.net, bx + dx, by + dy});
        if (it == index_.end()) continue;
        for (std::size_t g : it->second) {
          if (distance(groups_[g].first, row.position) <= spec_.merge_within_m) return &groups_[g];
        }
      }
    }
    return nullptr;
  }

  MastGroup& create(const TowerRow& row) {
    MastGroup g;
    g.radio = row.radio, g.mcc = row.mcc, g.net = row.net, g.first = row.position;
    const bool lte = row.radio == "LTE";
    if (lte) g.enb = row.cell >> 8;
    g.site.name = row.radio + "-" + std::to_string(row.mcc) + "-" + std::to_string(row.net) + "-" +
                  std::to_string(lte ? g.enb : row.cell);
    g.site.antenna_height_m = spec_.antenna_height_m;
    g.site.tx_power_dbm = spec_.tx_power_dbm;
    g.site.frequency_mhz = spec_.frequency_mhz.at(row.radio);
    const auto [bx, by] = bucket(row.position);
    index_[lte ? Key{row.radio, row.mcc, row.net, g.enb, 0}
               : Key{row.radio, row.mcc, row.net, bx, by}]
        .push_back(groups_.size());
    groups_.push_back(g);
    return groups_.back();
  }

  const TowerListSpec& spec_;
  std::vector<MastGroup> groups_;  // in the order of their first cell in the list
  std::map<Key, std::vector<std::size_t>> index_;
};

}  // namespace

std::string TowerSelection::summary(const TowerListSpec& spec) const {
  const std::string file = std::filesystem::path(spec.path).filename().string();
  std::string text = file + ": " + std::to_string(rows) + " rows; " + std::to_string(cells) +
                     " cells kept as " + std::to_string(sites) + " sites";
  std::string removed;
  const auto add = [&](long long n, const std::string& why) {
    if (n > 0) removed += (removed.empty() ? "" : ", ") + std::to_string(n) + " " + why;
  };
  char margin[64];
  std::snprintf(margin, sizeof margin, "%.0f m", spec.margin_m);
  add(outside, std::string("outside the map plus ") + margin);
  std::string radios;
  for (const auto& r : spec.radios) radios += (radios.empty() ? "" : "/") + r;
  add(other_radio, "not " + radios);
  add(other_network, "of another mcc / net");
  add(few_samples, "with fewer than " + std::to_string(spec.min_samples) + " samples");
  return text + (removed.empty() ? "" : " (removed: " + removed + ")");
}

std::vector<Site> readTowerList(const TowerListSpec& spec, const MapProjection& projection,
                                const Grid& grid, TowerSelection& selection) {
  selection = {};
  const GeoBox box = boxAround(projection, grid, spec.margin_m);
  const double w = grid.cols() * grid.cellSize(), h = grid.rows() * grid.cellSize();
  MastGroups groups(spec);
  TextLines reader(spec.path, "the tower list", "a tower list (a row has 14 short fields)");
  std::string line;
  for (long long number = 1; reader.next(line, number); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(line);
    if (number == 1 && fields[0] == "radio") continue;  // the header
    TowerRow row = parseRow(fields, spec, number);
    ++selection.rows;
    const double lon = row.position.x, lat = row.position.y;
    if (!spec.radios.empty() &&
        std::find(spec.radios.begin(), spec.radios.end(), row.radio) == spec.radios.end()) {
      ++selection.other_radio;
      continue;
    }
    if (!wantedNetwork(row, spec)) {
      ++selection.other_network;
      continue;
    }
    long long samples = 0;
    wholeNumber(fields[kSamples], samples);
    if (samples < spec.min_samples) {
      ++selection.few_samples;
      continue;
    }
    if (!box.contains(lat, lon)) {
      ++selection.outside;
      continue;
    }
    row.position = projection.toMap({lat, lon});
    const Point p = row.position;
    if (p.x < -spec.margin_m || p.y < -spec.margin_m || p.x > w + spec.margin_m ||
        p.y > h + spec.margin_m) {
      ++selection.outside;
      continue;
    }
    ++selection.cells;
    groups.add(row);
  }
  std::vector<Site> sites = groups.sites();
  selection.sites = static_cast<long long>(sites.size());
  return sites;
}

TowerListSpec readTowerListSpec(const ConfigNode& node, const std::string& scenario_file) {
  node.allowOnlyKeys({"file", "radio", "mcc", "net", "min_samples", "margin_m", "merge_within_m",
                      "antenna_height_m", "tx_power_dbm", "frequency_mhz"});
  TowerListSpec spec;
  std::filesystem::path path = node.child("file").asString();
  if (path.empty()) node.child("file").fail("names no file (give the tower list's path)");
  if (path.is_relative()) path = std::filesystem::path(scenario_file).parent_path() / path;
  spec.path = path.string();
  const auto list = [&](const char* key, auto read) {
    const auto child = node.optionalChild(key);
    if (!child) return;
    if (!child->isSequence()) return read(*child);
    for (std::size_t i = 0; i < child->size(); ++i) read(child->at(i));
  };
  list("radio", [&](const ConfigNode& r) {
    const std::string radio = r.asString();
    if (!knownRadio(radio, spec))
      r.fail("unknown radio '" + radio + "' (expected GSM, UMTS, CDMA, LTE or NR)");
    spec.radios.push_back(radio);
  });
  if (node.has("mcc")) spec.mcc = static_cast<int>(node.integer("mcc", 0, 0, 999));
  list("net", [&](const ConfigNode& n) {
    const long long net = n.asInteger();
    if (net < 0 || net > 999999) n.fail("must be a network code in 0..999999");
    spec.nets.push_back(static_cast<int>(net));
  });
  if (!spec.nets.empty() && !spec.mcc) node.child("net").fail("a net needs its mcc");
  spec.min_samples =
      static_cast<int>(node.integer("min_samples", spec.min_samples, 0, 1'000'000'000));
  spec.margin_m = node.number("margin_m", spec.margin_m, 0.0, 1e6);
  spec.merge_within_m = node.number("merge_within_m", spec.merge_within_m, 0.0, 1e4);
  spec.antenna_height_m = node.number("antenna_height_m", spec.antenna_height_m, 0.0, 500.0);
  spec.tx_power_dbm = node.number("tx_power_dbm", spec.tx_power_dbm, -30.0, 80.0);
  if (const auto carriers = node.optionalChild("frequency_mhz")) {
    carriers->allowOnlyKeys({"GSM", "UMTS", "CDMA", "LTE", "NR"});
    for (auto& [radio, mhz] : spec.frequency_mhz)
      mhz = carriers->number(radio, mhz, 400.0, 100000.0);
  }
  return spec;
}

}  // namespace skyroute
