#include "cellular_channel/handover.h"

#include <cmath>

#include "cellular_channel/interference.h"

namespace skyroute {

HandoverCount countHandovers(const Scenario& scenario, const ChannelModel& model,
                             const std::vector<Cell>& path, const HandoverSpec& spec) {
  HandoverCount result;
  if (path.empty() || scenario.sites.empty()) return result;
  // The points flown, every sample_m along the segments between cell centres.
  std::vector<Point> points = {scenario.grid.center(path.front())};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point a = scenario.grid.center(path[i - 1]), b = scenario.grid.center(path[i]);
    const double length = distance(a, b);
    const int steps = static_cast<int>(std::ceil(length / spec.sample_m));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      points.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
  }
  std::vector<LinkMeasurement> links;
  std::vector<double> rsrp;
  int serving = -1, candidate = -1;
  double candidate_since_m = 0.0, flown_m = 0.0;
  const double trigger_m = spec.time_to_trigger_s * scenario.speed_mps;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) flown_m += distance(points[i - 1], points[i]);
    linksAt(scenario, model, points[i], links, rsrp);
    const int best = strongestSite(rsrp);
    if (serving < 0) {
      serving = best;
    } else if (best != serving && rsrp[static_cast<std::size_t>(best)] >
                                      rsrp[static_cast<std::size_t>(serving)] + spec.a3_offset_db) {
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
