// Handovers along a flown path: the serving cell changes when a neighbour's RSRP exceeds
// the serving one's by the A3 offset for the whole time-to-trigger (3GPP TS 36.331
// event A3 with hysteresis folded into the offset). The UAV flies the path's cell
// centres (or a mission's waypoints) in straight segments at the scenario's speed; the
// links are sampled every `sample_m` metres of flown distance from the take-off, and at
// the end.
#pragma once

#include <map>
#include <vector>

#include "cellular_channel/channel_model.h"

namespace skyroute {

struct HandoverSpec {
  double a3_offset_db = 3.0;
  double time_to_trigger_s = 0.32;
  double sample_m = 10.0;
};

struct HandoverCount {
  int handovers = 0;
  std::vector<int> serving;  // the serving site at each sample, take-off first
};

// The take-off's strongest site serves first.
HandoverCount countHandovers(const Scenario& scenario, const ChannelModel& model,
                             const std::vector<Cell>& path, const HandoverSpec& spec = {});

// The same along straight legs between `vertices` (metres on the map): a mission.
HandoverCount countHandoversAlong(const Scenario& scenario, const ChannelModel& model,
                                  const std::vector<Point>& vertices,
                                  const HandoverSpec& spec = {});
// The points sampled: the first vertex, then every `sample_m` of flown distance, then the
// last vertex. Collinear vertices change nothing.
std::vector<Point> samplesAlong(const std::vector<Point>& vertices, double sample_m);

// countHandovers for many paths of one scenario, each distinct path counted once (seeds
// often share a greedy path). Keeps references: the scenario and model must outlive it.
class HandoverCounter {
 public:
  HandoverCounter(const Scenario& scenario, const ChannelModel& model, HandoverSpec spec = {})
      : scenario_(scenario), model_(model), spec_(spec) {}
  int count(const std::vector<Cell>& path);
  const HandoverSpec& spec() const { return spec_; }

 private:
  const Scenario& scenario_;
  const ChannelModel& model_;
  HandoverSpec spec_;
  std::map<std::vector<Cell>, int> counted_;
};

}  // namespace skyroute
