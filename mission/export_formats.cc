#include "mission/export_formats.h"

#include "mission/mobility_json.h"

#include "common/error.h"

namespace skyroute {

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> formats = {
      {"plan", "plan", "QGroundControl plan (JSON)", writeQgcPlan},
      {"waypoints", "waypoints", "MAVLink plain-text mission (QGC WPL 110)", writeQgcWpl},
      {"geojson", "geojson", "GeoJSON (RFC 7946)", writeGeoJson},
      {"kml", "kml", "KML 2.2", writeKml},
  };
  return formats;
}

const ExportFormat& exportFormat(const std::string& name) {
  std::string names;
  for (const ExportFormat& f : exportFormats()) {
    if (name == f.name) return f;
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  }
  throw UsageError("unknown export format '" + name + "' (expected one of: " + names + ")");
}

nlohmann::ordered_json missionMetadata(const MissionDocument& m) {
  const RouteMetrics& r = m.metrics;
  nlohmann::ordered_json metadata = {
      {"generator", "skyroute"},
      {"scenario", m.scenario_name},
      {"scenario_file", m.scenario_file},
      {"algorithm", m.labels.algorithm},
      {"seed", m.labels.seed},
      {"route", m.labels.route},
      {"channel_model", m.labels.channel_model},
      {"altitude_m", m.altitude_m},
      {"speed_mps", m.speed_mps},
      {"length_m", r.length_m},
      {"coverage_reliability", r.coverageReliability()},
      {"longest_outside_coverage_m", r.longest_outside_m},
      {"longest_outside_coverage_s", r.longest_outside_m / m.speed_mps},
      {"energy_wh", m.energy.wattHours()},
      {"energy_j_per_km", m.energy.joulesPerKm()},
      {"outage_share", m.outage.share},
      {"outages", m.outage.count},
      {"longest_outage_m", m.outage.longest_m},
      {"longest_outage_s", m.outage.longest_s}};
  addMobilityJson(metadata, r.mobility);
  // Only for a channel with shadowing or fading (cellular_channel/link_profile.h).
  if (m.outage.expected_share) metadata["expected_outage"] = *m.outage.expected_share;
  metadata["projection"] = m.projection;
  return metadata;
}

}  // namespace skyroute
