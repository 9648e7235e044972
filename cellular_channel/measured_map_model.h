// `measured_map`: the radio map of real drive-test logs, in the format of
// shared/data/a2g_lte_drive_test/ (one CSV per flight altitude, named "<h>m.csv" or
// "<h>m-<k>.csv" for a repeated flight; WGS84 `Latitude` / `Longitude` per row; the
// serving cell as `Physical cell identity (LTE pcell)`, `RSRP (LTE pcell)`,
// `RSRQ (LTE pcell)`, and up to nine detected cells as `... (LTE detected) - k`).
//
// Each sample goes onto the map through the scenario's projection (`area.origin`,
// common/geo.h: x east, y north, in metres from the origin, through PROJ). A site is
// found in the logs by its `pci` (the first of its cells' PCIs that the logs hold). The link of a
// site at a point and altitude is the inverse- distance-squared mean (in dB) of that cell's samples
// within `radius_m`, taken from the logged altitude itself when it has samples there, else
// interpolated linearly between the nearest layers below and above that have (each at most
// `altitude_gap_m` away: a sparse log at one altitude is bridged by its neighbours). Where that is
// not possible (no sample within the radius, data on one side of the altitude only, a site without
// pci) the link is unknown: `known = false` with the reporting floors, never invented.
//
// Parameters (`channel.parameters`):
//   data: directory of the logs (required; relative to the scenario file)
//   radius_m: 60 (m; samples farther from the point are not used)
//   altitude_gap_m: 10 (m; the farthest layer used above or below the altitude)
//
// Reliable zone: the grid cells whose strongest known link lies within max_distance_m
// of its site, at most max_altitude_m high, and meets the optional RSRP / RSRQ
// thresholds; each such cell contributes its inscribed disc (radius half a cell), so
// eq. 4 counts a straight move between two such cells as covered.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "cellular_channel/channel_model.h"

namespace skyroute {

inline constexpr double kUnknownRsrpDbm = -140.0;
inline constexpr double kUnknownRsrqDb = -19.5;

struct MeasuredSample {
  Point position;  // on the map
  double rsrp_dbm = 0.0;
  double rsrq_db = 0.0;
};

// One flight altitude: samples by physical cell id, with a bucket index for look-ups.
struct MeasuredLayer {
  double altitude_m = 0.0;
  std::map<int, std::vector<MeasuredSample>> by_pci;
  std::map<int, std::unordered_map<long long, std::vector<int>>> buckets;  // by pci
};

// Reads every "<h>m*.csv" log of `directory`. Throws ConfigError (at `where`) for a
// missing directory, a file without the needed columns, or no log at all.
std::vector<MeasuredLayer> readDriveTestLogs(const std::string& directory,
                                             const MapProjection& projection, double bucket_m,
                                             const ConfigNode& where);

class MeasuredMapModel final : public ChannelModel {
 public:
  // Throws ConfigError: no area.origin, no data, bad parameters.
  explicit MeasuredMapModel(const Scenario& scenario);

  std::string name() const override { return "measured_map"; }
  LinkMeasurement link(const std::vector<Site>& sites, int site, Point uav,
                       double altitude_m) const override;
  std::vector<Disc> reliableZone(const std::vector<Site>& sites, double altitude_m,
                                 const ReliableZoneSpec& spec) const override;

  const std::vector<MeasuredLayer>& layers() const { return layers_; }

 private:
  // The IDW mean of `pci`'s samples near `p` in `layer`; false when none is near.
  bool layerValue(const MeasuredLayer& layer, int pci, Point p, double& rsrp, double& rsrq) const;

  Grid grid_;
  double radius_m_ = 60.0;
  double altitude_gap_m_ = 10.0;
  std::vector<MeasuredLayer> layers_;  // by altitude
};

}  // namespace skyroute
