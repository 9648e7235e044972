#include "cellular_channel/handover.h"

#include <cmath>

#include "cellular_channel/interference.h"
#include "cellular_channel/site_search.h"

namespace skyroute {

std::vector<Point> samplesAlong(const std::vector<Point>& vertices, double sample_m) {
  std::vector<Point> points;
  if (vertices.empty()) return points;
  points.push_back(vertices.front());
  double next_m = sample_m;  // distance from take-off of the next sample
  double leg_start_m = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Point a = vertices[i - 1], b = vertices[i];
    const double length = distance(a, b);
    // A sample closer than a millimetre to the leg's end is the end itself, so that a
    // straight run flown as one leg or as many gives the same samples.
    for (; next_m < leg_start_m + length - 1e-3; next_m += sample_m) {
      const double t = (next_m - leg_start_m) / length;
      points.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
    leg_start_m += length;
  }
  if (vertices.size() > 1) points.push_back(vertices.back());
  return points;
}

HandoverCount countHandovers(const Scenario& scenario, const ChannelModel& model,
                             const std::vector<Cell>& path, const HandoverSpec& spec) {
  std::vector<Point> vertices;
  for (Cell c : path) vertices.push_back(scenario.grid.center(c));
  return countHandoversAlong(scenario, model, vertices, spec);
}

HandoverCount countHandoversAlong(const Scenario& scenario, const ChannelModel& model,
                                  const std::vector<Point>& vertices, const HandoverSpec& spec) {
  HandoverCount result;
  if (vertices.empty() || scenario.sites.empty()) return result;
  const std::vector<Point> points = samplesAlong(vertices, spec.sample_m);
  // The strongest site from the sites that can be it (site_search.h), the serving one's
  // power from its own link where the search did not ask it.
  const SiteSearch search(scenario, model);
  NearbyLinks near;
  const auto powerOf = [&](int site, Point p) {
    for (std::size_t k = 0; k < near.links.size(); ++k) {
      if (near.links[k].site == site) return near.rsrp_dbm[k];
    }
    return model.link(scenario.sites, site, p, scenario.altitude_m).rsrp_dbm;
  };
  int serving = -1, candidate = -1;
  double candidate_since_m = 0.0, flown_m = 0.0;
  const double trigger_m = spec.time_to_trigger_s * scenario.speed_mps;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) flown_m += distance(points[i - 1], points[i]);
    search.linksAt(points[i], 1, /*need_power=*/false, near);
    const std::size_t strongest = static_cast<std::size_t>(strongestSite(near.rsrp_dbm));
    const int best = near.links[strongest].site;
    if (serving < 0) {
      serving = best;
    } else if (best != serving &&
               near.rsrp_dbm[strongest] > powerOf(serving, points[i]) + spec.a3_offset_db) {
      if (best != candidate) {
        candidate = best;
        candidate_since_m = flown_m;
      }
      if (flown_m - candidate_since_m >= trigger_m) {
        serving = best;
        candidate = -1;
        ++result.handovers;
      }
    } else {
      candidate = -1;  // the condition broke: the timer restarts
    }
    result.serving.push_back(serving);
  }
  return result;
}

int HandoverCounter::count(const std::vector<Cell>& path) {
  const auto it = counted_.find(path);
  if (it != counted_.end()) return it->second;
  const int handovers = countHandovers(scenario_, model_, path, spec_).handovers;
  counted_.emplace(path, handovers);
  return handovers;
}

}  // namespace skyroute
