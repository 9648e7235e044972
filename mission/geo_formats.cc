// The two map formats: GeoJSON (RFC 7946: WGS84 positions [longitude, latitude,
// altitude], no "crs" member, polygon rings closed and counter-clockwise) and KML 2.2
// (OGC 07-147r2: "lon,lat,alt" tuples, the route relativeToGround). Both hold the route,
// its legs or its stretches by coverage, the sites, the no-fly areas and (GeoJSON) the
// reliable zone. GeoJSON heights are the flight altitude plus --home-amsl (RFC 7946 asks for
// heights above the ellipsoid; the take-off's is not known to skyroute).
#include <cstdio>

#include "mission/export_formats.h"

namespace skyroute {
namespace {

using Json = nlohmann::ordered_json;

Json position(const GeoPoint& p, double altitude) {
  return Json::array({p.longitude_deg, p.latitude_deg, altitude});
}

Json ring(const std::vector<GeoPoint>& points) {
  Json ring = Json::array();
  for (const GeoPoint& p : points) ring.push_back(Json::array({p.longitude_deg, p.latitude_deg}));
  ring.push_back(ring.front());  // closed
  return Json::array({ring});
}

Json feature(Json geometry, Json properties) {
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

// "lon,lat,alt" tuples; `altitudes` one per point, or empty for `altitude` everywhere.
std::string kmlCoordinates(const std::vector<GeoPoint>& points, double altitude,
                           const std::vector<double>& altitudes = {}) {
  std::string text;
  char tuple[96];
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::snprintf(tuple, sizeof tuple, "%s%.9f,%.9f,%.3f", text.empty() ? "" : " ",
                  points[i].longitude_deg, points[i].latitude_deg,
                  altitudes.empty() ? altitude : altitudes[i]);
    text += tuple;
  }
  return text;
}

std::string kmlData(const Json& metadata) {
  std::string text = "<ExtendedData>";
  for (const auto& [key, value] : metadata.items()) {
    text += "<Data name=\"" + xmlEscaped(key) + "\"><value>" +
            xmlEscaped(value.is_string() ? value.get<std::string>() : value.dump()) +
            "</value></Data>";
  }
  return text + "</ExtendedData>";
}

}  // namespace

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string writeGeoJson(const MissionDocument& m) {
  // RFC 7946 heights are above the ellipsoid; skyroute knows the flight altitude above
  // the take-off, so it writes that plus the take-off's height given by --home-amsl.
  const auto height = [&](std::size_t vertex) {
    return m.vertex_altitudes_m[vertex] + m.options.home_amsl_m;
  };
  Json features = Json::array();
  Json route = Json::array();
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
    route.push_back(position(m.waypoints[i], height(i)));
  }
  Json route_properties = missionMetadata(m);
  route_properties["kind"] = "route";
  char reference[96];
  std::snprintf(reference, sizeof reference,
                "flight altitude above the take-off plus %.1f m (--home-amsl)",
                m.options.home_amsl_m);
  route_properties["altitude_reference"] = reference;
  features.push_back(feature({{"type", "LineString"}, {"coordinates", route}}, route_properties));
  for (std::size_t i = 0; i < m.metrics.legs.size(); ++i) {
    const LegMetrics& leg = m.metrics.legs[i];
    features.push_back(feature(
        {{"type", "LineString"},
         {"coordinates",
          {position(m.waypoints[i], height(i)), position(m.waypoints[i + 1], height(i + 1))}}},
        {{"kind", "leg"},
         {"leg", i + 1},
         {"length_m", leg.length_m},
         {"coverage_reliability", leg.coverageReliability()},
         {"serving_site", m.leg_serving_site[i]},
         {"min_rsrp_dbm", leg.min_rsrp_dbm},
         {"min_sinr_db", leg.min_sinr_db},
         {"crosses_no_fly", leg.crosses_no_fly},
         {"handovers", leg.handovers},
         {"handover_failures", leg.handover_failures},
         {"radio_link_failures", leg.radio_link_failures}}));
  }
  for (const MissionSite& site : m.sites) {
    const Json at = Json::array({site.at.longitude_deg, site.at.latitude_deg});
    features.push_back(feature({{"type", "Point"}, {"coordinates", at}},
                               {{"kind", "site"},
                                {"name", site.name},
                                {"pci", site.pcis},
                                {"antenna_height_m", site.antenna_height_m},
                                {"frequency_mhz", site.frequency_mhz}}));
  }
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    features.push_back(feature({{"type", "Polygon"}, {"coordinates", ring(m.no_fly[i])}},
                               {{"kind", "no_fly"}, {"area", i + 1}}));
  }
  for (std::size_t i = 0; i < m.reliable_zone.size(); ++i) {
    features.push_back(feature({{"type", "Polygon"}, {"coordinates", ring(m.reliable_zone[i])}},
                               {{"kind", "reliable_zone"}, {"disc", i + 1}}));
  }
  const Json collection = {{"type", "FeatureCollection"}, {"features", features}};
  return collection.dump(1) + "\n";
}

std::string writeKml(const MissionDocument& m) {
  const Json metadata = missionMetadata(m);
  std::string k =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>" +
      xmlEscaped(m.scenario_name + ": " + m.labels.algorithm) + "</name>\n" + kmlData(metadata) +
      "\n"
      // KML colours are aabbggrr: green (reliable), orange-red (not), black route.
      "<Style "
      "id=\"reliable\"><LineStyle><color>ff00a000</color><width>5</width></LineStyle></Style>\n"
      "<Style "
      "id=\"unreliable\"><LineStyle><color>ff0050e0</color><width>5</width></LineStyle></Style>\n"
      "<Style id=\"route\"><LineStyle><color>ff000000</color><width>2</width></LineStyle></Style>\n"
      "<Style id=\"no_fly\"><LineStyle><color>ff0000c0</color></LineStyle>"
      "<PolyStyle><color>600000c0</color></PolyStyle></Style>\n";
  const auto line = [&](const std::string& name, const std::string& style,
                        const std::vector<GeoPoint>& points, const std::vector<double>& altitudes,
                        const std::string& data) {
    k += "<Placemark><name>" + xmlEscaped(name) + "</name><styleUrl>#" + style + "</styleUrl>" +
         data + "<LineString><altitudeMode>relativeToGround</altitudeMode><coordinates>" +
         kmlCoordinates(points, m.altitude_m, altitudes) +
         "</coordinates></LineString></Placemark>\n";
  };
  k += "<Folder><name>Route</name>\n";
  line("route", "route", m.waypoints, m.vertex_altitudes_m, kmlData(metadata));
  k += "</Folder>\n<Folder><name>Coverage along the route</name>\n";
  for (const CoveragePiece& piece : m.coverage) {
    line(piece.reliable ? "reliable coverage" : "outside reliable coverage",
         piece.reliable ? "reliable" : "unreliable", piece.line, piece.altitudes_m, "");
  }
  k += "</Folder>\n<Folder><name>Sites</name>\n";
  for (const MissionSite& site : m.sites) {
    k += "<Placemark><name>" + xmlEscaped(site.name) + "</name><Point><coordinates>" +
         kmlCoordinates({site.at}, 0.0) + "</coordinates></Point></Placemark>\n";
  }
  k += "</Folder>\n<Folder><name>No-fly areas</name>\n";
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    std::vector<GeoPoint> closed = m.no_fly[i];
    closed.push_back(closed.front());
    k += "<Placemark><name>no-fly area " + std::to_string(i + 1) +
         "</name><styleUrl>#no_fly</styleUrl><Polygon><altitudeMode>clampToGround</altitudeMode>"
         "<outerBoundaryIs><LinearRing><coordinates>" +
         kmlCoordinates(closed, 0.0) +
         "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n";
  }
  return k + "</Folder>\n</Document>\n</kml>\n";
}

}  // namespace skyroute
