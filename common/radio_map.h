// The radio map: what the channel says about every cell of the grid at the flight
// altitude. The channel component builds it; the world reads it to give rewards and
// observations, so the world never depends on a particular channel model.
#pragma once

#include <cstdint>
#include <vector>

#include "common/geometry.h"
#include "common/mobility_legs.h"

namespace skyroute {

// One site's link as the UAV measures it.
struct LinkMeasurement {
  int site = -1;            // index into Scenario::sites
  double rsrp_dbm = 0.0;    // reference signal received power
  double rsrq_db = 0.0;     // reference signal received quality
  double distance_m = 0.0;  // horizontal distance to the site
  // False where a measured model has no data: rsrp / rsrq then hold the reporting
  // floors (-140 dBm, -19.5 dB), never an invented value.
  bool known = true;
};

// What the channel says about one cell: from the radio map in one process, or from a
// link report when the channel is another process.
struct CellLink {
  int serving_site = -1;
  bool reliable = false;
  const LinkMeasurement* links = nullptr;  // nearest sites first
  int link_count = 0;
  // P(the C2 link is out) at the cell's centre, for rewards.outage_per_s; 0 without it.
  double outage_probability = 0.0;
};

// With altitude layers (flight.altitudes_m) a "cell" below is a state: layer * the
// grid's cellCount() + the grid's cell index, layer 0 the lowest.
struct RadioMap {
  Grid grid;
  int layers = 1;
  int neighbours = 0;                  // links per cell, nearest site first
  std::vector<LinkMeasurement> links;  // cells * layers * neighbours
  std::vector<int> serving_site;       // per cell: the strongest RSRP over all sites
  std::vector<char> reliable;          // per cell: its centre lies in the reliable zone
  // Per cell: P(the C2 link is out) at its centre (cellular_channel/outage_probability.h);
  // only with rewards.outage_per_s, empty otherwise.
  std::vector<double> outage_probability;
  // The (cell, serving cell) MDP's legs (common/mobility_legs.h); only with
  // rewards.handover or rewards.rlf, empty otherwise.
  MobilityLegs legs;
  // The reliable zone at the flight altitude (layer 0's) as a union of discs, so
  // coverage along a segment (eq. 4) is measured exactly rather than only at cell centres.
  std::vector<Disc> reliable_zone;
  std::vector<std::vector<Disc>> higher_zones;  // layers 1 ..: theirs

  const std::vector<Disc>& zoneOf(int layer) const {
    return layer == 0 ? reliable_zone : higher_zones[static_cast<std::size_t>(layer) - 1];
  }
  int stateCount() const { return grid.cellCount() * layers; }
  // The most the far-site aggregate (channel.interference.exact_within_m) can have moved
  // any cell's RSRQ, in dB; 0 when every site's power was summed.
  double interference_error_db = 0.0;

  // What a map of `cells` cells with `neighbours` links each holds.
  static std::uint64_t bytesFor(std::uint64_t cells, int neighbours) {
    return cells * (static_cast<std::uint64_t>(neighbours) * sizeof(LinkMeasurement) + sizeof(int) +
                    sizeof(char));
  }

  const LinkMeasurement* linksOf(int cell) const {
    return links.data() + static_cast<std::size_t>(cell) * static_cast<std::size_t>(neighbours);
  }
  bool isReliable(int cell) const { return reliable[static_cast<std::size_t>(cell)] != 0; }
  double outageProbability(int cell) const {
    return outage_probability.empty() ? 0.0 : outage_probability[static_cast<std::size_t>(cell)];
  }
  CellLink cellLink(int cell) const {
    return {serving_site[static_cast<std::size_t>(cell)], isReliable(cell), linksOf(cell),
            neighbours, outageProbability(cell)};
  }
};

}  // namespace skyroute
