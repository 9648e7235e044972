#include "mission/mission_document.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace skyroute {
namespace {

constexpr int kDiscVertices = 72;  // every 5 degrees: 0.4 % short of a 500 m circle's area

std::vector<GeoPoint> ringOnEarth(const MapProjection& projection, const std::vector<Point>& ring) {
  std::vector<GeoPoint> geo;
  for (const Point p : ring) geo.push_back(projection.toGeo(p));
  return geo;
}

// The route cut where it enters or leaves the reliable zone; each leg at the altitude of
// its first vertex, `zoneAt` giving the zone there.
std::vector<CoveragePiece> coveragePieces(const MapProjection& projection,
                                          const std::vector<Point>& vertices,
                                          const std::vector<double>& altitudes_m,
                                          const std::function<std::vector<Disc>(double)>& zoneAt) {
  std::vector<CoveragePiece> pieces;
  // The route reaches p at `altitude`; the stretch before it is `reliable` or not.
  const auto reach = [&](Point p, bool reliable, double altitude) {
    if (pieces.empty() || pieces.back().reliable != reliable) {
      CoveragePiece next{{}, reliable, {}};
      next.line.push_back(pieces.empty() ? projection.toGeo(vertices.front())
                                         : pieces.back().line.back());
      next.altitudes_m.push_back(pieces.empty() ? altitudes_m.front()
                                                : pieces.back().altitudes_m.back());
      pieces.push_back(next);
    }
    pieces.back().line.push_back(projection.toGeo(p));
    pieces.back().altitudes_m.push_back(altitude);
  };
  std::vector<Disc> zone;
  double zone_altitude = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Point a = vertices[i - 1], b = vertices[i];
    const double altitude = altitudes_m[i - 1];
    if (a.x == b.x && a.y == b.y) continue;  // a climb or a descent: no ground covered
    if (altitude != zone_altitude) zone = zoneAt(altitude), zone_altitude = altitude;
    const auto at = [&](double t) { return Point{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; };
    double t = 0.0;
    for (const Interval& inside : intervalsInsideDiscs(a, b, zone)) {
      if (inside.begin > t) reach(at(inside.begin), false, altitude);
      reach(at(inside.end), true, altitude);
      t = inside.end;
    }
    if (t < 1.0) reach(b, false, altitude);
  }
  return pieces;
}

}  // namespace

std::vector<std::vector<Point>> noFlyRectangles(const Scenario& scenario) {
  const Grid& grid = scenario.grid;
  const std::vector<char> flags = noFlyFlags(scenario);
  // Runs of each row as (first column, last column) -> the row where the rectangle began.
  std::map<std::pair<int, int>, int> open;
  std::vector<std::vector<Point>> rectangles;
  const double s = grid.cellSize();
  const auto close = [&](std::pair<int, int> run, int first_row, int end_row) {
    const double x0 = run.first * s, x1 = (run.second + 1) * s, y0 = first_row * s,
                 y1 = end_row * s;
    rectangles.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  };
  for (int y = 0; y <= grid.rows(); ++y) {
    std::map<std::pair<int, int>, int> runs;
    for (int x = 0; y < grid.rows() && x < grid.cols(); ++x) {
      if (!flags[static_cast<std::size_t>(grid.index({x, y}))]) continue;
      int end = x;
      while (end + 1 < grid.cols() && flags[static_cast<std::size_t>(grid.index({end + 1, y}))])
        ++end;
      const auto run = std::make_pair(x, end);
      const auto it = open.find(run);
      runs[run] = it == open.end() ? y : it->second;
      x = end;
    }
    for (const auto& [run, first_row] : open)
      if (!runs.count(run)) close(run, first_row, y);
    open = std::move(runs);
  }
  return rectangles;
}

MissionDocument missionDocument(const Scenario& scenario, const ChannelModel& model,
                                const std::vector<Cell>& path, const MissionLabels& labels,
                                const MissionOptions& options, const PathSchedule& schedule) {
  const MapProjection projection = mapProjection(scenario, "a flight plan");
  if (path.size() < 2) throw InputError("the route has no move: nothing to fly");
  MissionDocument doc;
  doc.scenario_name = scenario.name;
  doc.scenario_file = scenario.source_file;
  doc.labels = labels;
  doc.options = options;
  doc.altitude_m = scenario.altitude_m;
  doc.speed_mps = scenario.speed_mps;
  doc.projection = projection.definition();
  std::vector<std::size_t> kept;
  const bool timed = !schedule.arrive_s.empty();
  if (timed && (schedule.arrive_s.size() != path.size() || schedule.leave_s.size() != path.size()))
    throw std::logic_error("missionDocument: a schedule needs a time per cell of the path");
  std::vector<char> held(path.size(), 0);
  for (std::size_t i = 0; timed && i < path.size(); ++i)
    held[i] = schedule.leave_s[i] > schedule.arrive_s[i];
  doc.vertices = turnPoints(scenario.grid, path, &kept, &held);
  if (timed) {
    doc.departure_s = schedule.departure_s;
    doc.climb_mps = scenario.vehicle.climb_mps;
    doc.descent_mps = scenario.vehicle.descent_mps;
    for (const std::size_t i : kept) {
      doc.vertex_arrive_s.push_back(schedule.arrive_s[i]);
      doc.vertex_leave_s.push_back(schedule.leave_s[i]);
    }
  }
  for (const Point p : doc.vertices) doc.waypoints.push_back(projection.toGeo(p));
  for (const std::size_t i : kept) {
    const auto layer = static_cast<std::size_t>(
        std::clamp(path[i].z, 0, static_cast<int>(scenario.altitudes_m.size()) - 1));
    doc.vertex_altitudes_m.push_back(scenario.altitudes_m[layer]);
  }
  doc.metrics = measureRoute(scenario, model, doc.vertices, doc.vertex_altitudes_m);
  doc.energy = FlightEnergy(scenario).ofPath(path);
  doc.outage = outageMetrics(scenario, linkProfile(scenario, model, doc.vertices));
  for (const LegMetrics& leg : doc.metrics.legs) {
    doc.leg_serving_site.push_back(
        leg.serving_site >= 0 ? scenario.sites[static_cast<std::size_t>(leg.serving_site)].name
                              : "");
  }
  const std::vector<Disc> zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);
  doc.coverage =
      coveragePieces(projection, doc.vertices, doc.vertex_altitudes_m, [&](double altitude) {
        return model.reliableZone(scenario.sites, altitude, scenario.channel.reliable_zone);
      });
  for (const Site& site : scenario.sites) {
    doc.sites.push_back({site.name, projection.toGeo(site.position), site.pcis,
                         site.antenna_height_m, site.frequency_mhz});
  }
  for (const auto& ring : noFlyRectangles(scenario))
    doc.no_fly.push_back(ringOnEarth(projection, ring));
  for (const Disc& disc : zone) {
    std::vector<Point> ring;
    for (int k = 0; k < kDiscVertices; ++k) {
      const double angle = 2.0 * M_PI * k / kDiscVertices;
      ring.push_back({disc.center.x + disc.radius_m * std::cos(angle),
                      disc.center.y + disc.radius_m * std::sin(angle)});
    }
    doc.reliable_zone.push_back(ringOnEarth(projection, ring));
  }
  return doc;
}

}  // namespace skyroute
