// The shared network's terms (cellular_channel/shared_network.h), for its two halves:
// the instants (shared_network.cc) and a UAV priced beside them (added_uav.cc).
#pragma once

#include <algorithm>
#include <cmath>

#include "cellular_channel/shared_network.h"

namespace skyroute::network_terms {

// The share of the band a UAV needs at `sinr` (linear) to carry the demand (may exceed 1).
inline double neededShare(const NetworkMap& map, double sinr) {
  return map.demand_bps / (map.bandwidth_hz * std::log2(1.0 + sinr));
}

// Uplink power per resource block on a share of the band, towards a site `pl_db` away.
inline double rbPowerDbm(const NetworkMap& map, double share, double pl_db) {
  const double blocks = std::max(share * map.resource_blocks, 1.0);
  return std::min(map.ue_max_power_dbm - 10.0 * std::log10(blocks), map.p0_dbm + map.alpha * pl_db);
}

// The RSRP (mW) of `site` at `state`, 0 when the state does not hear it.
inline double heardMw(const NetworkMap& map, int state, int site) {
  const std::size_t first = map.firstHeard(state);
  if (map.heard == map.sites) return map.heard_rsrp_mw[first + static_cast<std::size_t>(site)];
  const auto begin = map.heard_site.begin() + static_cast<std::ptrdiff_t>(first);
  const auto it = std::lower_bound(begin, begin + map.heard, site);
  return it != begin + map.heard && *it == site
             ? map.heard_rsrp_mw[static_cast<std::size_t>(it - map.heard_site.begin())]
             : 0.0;
}

inline double servingPathLossDb(const NetworkMap& map, int state) {
  const std::size_t s = static_cast<std::size_t>(state);
  return map.rs_power_dbm[static_cast<std::size_t>(map.serving[s])] - map.serving_rsrp_dbm[s];
}

}  // namespace skyroute::network_terms
