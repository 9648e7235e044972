// The flight-plan formats a route is exported to, chosen by name (`skyroute export
// --format NAME`). Each writes a MissionDocument as the text of one file, from the
// format's public definition:
//   plan       QGroundControl plan (JSON), QGroundControl developer guide, "Plan File Format"
//   waypoints  MAVLink plain-text mission "QGC WPL 110" (mavlink.io, "File Formats")
//   geojson    RFC 7946 FeatureCollection (WGS84, [lon, lat, alt])
//   kml        OGC KML 2.2
// Every format carries the scenario, the algorithm, the seed and the route's metrics
// where it has room for them (missionMetadata): the plan in a top-level "skyroute"
// object (QGroundControl and MAVSDK ignore keys they do not know), GeoJSON in the route
// feature's properties, KML in ExtendedData. QGC WPL has no such field.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/mission_document.h"

namespace skyroute {

struct ExportFormat {
  const char* name;
  const char* extension;  // of the file `--all` writes: route.<extension>
  const char* description;
  std::string (*write)(const MissionDocument& mission);
};

const std::vector<ExportFormat>& exportFormats();
// Throws UsageError listing the formats for an unknown name.
const ExportFormat& exportFormat(const std::string& name);

// The route's provenance and metrics, as every format's metadata holds them.
nlohmann::ordered_json missionMetadata(const MissionDocument& mission);

std::string writeQgcPlan(const MissionDocument& mission);
std::string writeQgcWpl(const MissionDocument& mission);
std::string writeGeoJson(const MissionDocument& mission);
std::string writeKml(const MissionDocument& mission);

// `text` with the characters XML content and attributes cannot hold as they are
// (&, <, >, ") escaped.
std::string xmlEscaped(const std::string& text);

// MAVLink ids the plan formats use (common.xml).
namespace mavlink {
inline constexpr int kCmdNavWaypoint = 16;
inline constexpr int kCmdNavReturnToLaunch = 20;
inline constexpr int kCmdNavLand = 21;
inline constexpr int kCmdNavTakeoff = 22;
inline constexpr int kCmdNavDelay = 93;        // param1: seconds
inline constexpr int kCmdDoChangeSpeed = 178;  // param1: 0 air, 1 ground, 2 climb, 3 descent
inline constexpr int kSpeedGround = 1;
inline constexpr int kSpeedClimb = 2;
inline constexpr int kSpeedDescent = 3;
inline constexpr int kFrameGlobal = 0;             // altitude above mean sea level
inline constexpr int kFrameMission = 2;            // no position
inline constexpr int kFrameGlobalRelativeAlt = 3;  // altitude above home
inline constexpr int kAutopilotArduPilot = 3;
inline constexpr int kAutopilotPx4 = 12;
inline constexpr int kTypeQuadrotor = 2;
}  // namespace mavlink

}  // namespace skyroute
