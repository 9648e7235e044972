#include "mission/route.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cellular_channel/handover.h"
#include "cellular_channel/interference.h"

namespace skyroute {
namespace {

constexpr double kSampleM = 10.0;  // as the handover count samples

// The part of segment a-b inside the axis-aligned box, as t in [0, 1] (Liang-Barsky).
bool clipToBox(Point a, Point b, double x0, double y0, double x1, double y1, double& t0,
               double& t1) {
  t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {x0 - a.x, y0 - a.y}, hi[2] = {x1 - a.x, y1 - a.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (lo[k] > 0.0 || hi[k] < 0.0) return false;
      continue;
    }
    double enter = lo[k] / d[k], leave = hi[k] / d[k];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter), t1 = std::min(t1, leave);
    if (t0 >= t1) return false;
  }
  return true;
}

LegMetrics measureLeg(const Scenario& scenario, const ChannelModel& model, Point a, Point b,
                      const std::vector<Disc>& zone, const std::vector<char>& no_fly) {
  LegMetrics leg;
  leg.length_m = distance(a, b);
  leg.reliable_m = lengthInsideDiscs(a, b, zone);
  leg.crosses_no_fly = crossesNoFly(scenario, no_fly, a, b);
  std::vector<LinkMeasurement> links;
  std::vector<double> rsrp;
  std::map<int, int> serving_samples;
  leg.min_rsrp_dbm = leg.min_sinr_db = INFINITY;
  for (const Point p : samplesAlong({a, b}, kSampleM)) {
    linksAt(scenario, model, p, links, rsrp);
    const int best = strongestSite(rsrp);
    ++serving_samples[best];
    leg.min_rsrp_dbm = std::min(leg.min_rsrp_dbm, rsrp[static_cast<std::size_t>(best)]);
    leg.min_sinr_db = std::min(leg.min_sinr_db, sinrDb(rsrp, best, scenario.channel.interference));
  }
  int most = 0;
  for (const auto& [site, count] : serving_samples) {
    if (count > most) most = count, leg.serving_site = site;
  }
  return leg;
}

// Each event counts on the leg (of horizontal length) under its flown distance; one at
// the very end on the last such leg.
void attributeToLegs(const std::vector<MobilityEvent>& events, std::vector<LegMetrics>& legs) {
  for (const MobilityEvent& e : events) {
    double start_m = 0.0;
    LegMetrics* on = nullptr;
    for (LegMetrics& leg : legs) {
      if (leg.length_m <= 0.0) continue;
      on = &leg;
      if (e.flown_m < start_m + leg.length_m) break;
      start_m += leg.length_m;
    }
    if (!on) return;
    on->handovers += e.kind == MobilityEventKind::kHandover ? 1 : 0;
    on->handover_failures += e.kind == MobilityEventKind::kHandoverFailure ? 1 : 0;
    on->radio_link_failures += e.kind == MobilityEventKind::kRadioLinkFailure ? 1 : 0;
  }
}

}  // namespace

std::vector<Point> turnPoints(const Grid& grid, const std::vector<Cell>& path,
                              std::vector<std::size_t>* kept, const std::vector<char>* must_keep) {
  std::vector<Point> points;
  const auto keep = [&](std::size_t i) {
    points.push_back(grid.center(path[i]));
    if (kept) kept->push_back(i);
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0 || i + 1 == path.size() || (must_keep && (*must_keep)[i])) {
      keep(i);
      continue;
    }
    const Cell in{path[i].x - path[i - 1].x, path[i].y - path[i - 1].y, path[i].z - path[i - 1].z};
    const Cell out{path[i + 1].x - path[i].x, path[i + 1].y - path[i].y, path[i + 1].z - path[i].z};
    if (in != out) keep(i);
  }
  return points;
}

std::vector<char> noFlyFlags(const Scenario& scenario) {
  std::vector<char> flags(static_cast<std::size_t>(scenario.grid.cellCount()), 0);
  for (Cell c : scenario.no_fly) flags[static_cast<std::size_t>(scenario.grid.index(c))] = 1;
  return flags;
}

bool crossesNoFly(const Scenario& scenario, const std::vector<char>& no_fly, Point a, Point b) {
  const Grid& grid = scenario.grid;
  const double size = grid.cellSize();
  const auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor(x / size)), 0, grid.cols() - 1);
  };
  const auto row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor(y / size)), 0, grid.rows() - 1);
  };
  const double inset = 1e-6 * size;  // the inside of a cell, not its boundary
  for (int y = row(std::min(a.y, b.y)); y <= row(std::max(a.y, b.y)); ++y) {
    for (int x = column(std::min(a.x, b.x)); x <= column(std::max(a.x, b.x)); ++x) {
      if (!no_fly[static_cast<std::size_t>(grid.index({x, y}))]) continue;
      double t0 = 0, t1 = 0;
      if (clipToBox(a, b, x * size + inset, y * size + inset, (x + 1) * size - inset,
                    (y + 1) * size - inset, t0, t1)) {
        return true;
      }
    }
  }
  return false;
}

RouteMetrics measureRoute(const Scenario& scenario, const ChannelModel& model,
                          const std::vector<Point>& vertices,
                          const std::vector<double>& altitudes_m) {
  RouteMetrics route;
  const std::vector<char> no_fly = noFlyFlags(scenario);
  Scenario at_leg = scenario;  // the leg's altitude for its links and zone
  std::vector<Disc> zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);
  double outside_run_m = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Point a = vertices[i - 1], b = vertices[i];
    if (!altitudes_m.empty() && altitudes_m[i - 1] != at_leg.altitude_m) {
      at_leg.altitude_m = altitudes_m[i - 1];
      zone = model.reliableZone(scenario.sites, at_leg.altitude_m, scenario.channel.reliable_zone);
    }
    route.legs.push_back(measureLeg(at_leg, model, a, b, zone, no_fly));
    route.length_m += route.legs.back().length_m;
    route.reliable_length_m += route.legs.back().reliable_m;
    // The stretch outside the zone runs on across legs until the route enters it.
    const double length = distance(a, b);
    double t = 0.0;
    for (const Interval& inside : intervalsInsideDiscs(a, b, zone)) {
      outside_run_m += (inside.begin - t) * length;
      route.longest_outside_m = std::max(route.longest_outside_m, outside_run_m);
      if (inside.end > inside.begin) outside_run_m = 0.0;
      t = inside.end;
    }
    outside_run_m += (1.0 - t) * length;
    route.longest_outside_m = std::max(route.longest_outside_m, outside_run_m);
  }
  const MobilityTrace mobility = flyAlong(scenario, model, vertices, altitudes_m);
  route.mobility = mobility.metrics;
  attributeToLegs(mobility.events, route.legs);
  return route;
}

}  // namespace skyroute
