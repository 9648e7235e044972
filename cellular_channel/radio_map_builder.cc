#include <algorithm>
#include <numeric>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/interference.h"

namespace skyroute {

RadioMap buildRadioMap(const Scenario& scenario, const ChannelModel& model) {
  const Grid& grid = scenario.grid;
  const int site_count = static_cast<int>(scenario.sites.size());
  RadioMap map;
  map.grid = grid;
  map.neighbours = std::min(scenario.channel.neighbours, site_count);
  map.reliable_zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);
  map.links.reserve(static_cast<std::size_t>(grid.cellCount() * map.neighbours));
  map.serving_site.reserve(static_cast<std::size_t>(grid.cellCount()));
  map.reliable.reserve(static_cast<std::size_t>(grid.cellCount()));

  std::vector<LinkMeasurement> all(static_cast<std::size_t>(site_count));
  std::vector<int> order(static_cast<std::size_t>(site_count));
  std::vector<double> rsrp(static_cast<std::size_t>(site_count));
  for (int cell = 0; cell < grid.cellCount(); ++cell) {
    const Point centre = grid.center(grid.cellAt(cell));
    for (int s = 0; s < site_count; ++s) {
      all[static_cast<std::size_t>(s)] = model.link(scenario.sites, s, centre, scenario.altitude_m);
    }
    for (int s = 0; s < site_count; ++s)
      rsrp[static_cast<std::size_t>(s)] = all[static_cast<std::size_t>(s)].rsrp_dbm;
    // Serving site: strongest RSRP; the lower index wins a tie.
    const int serving = strongestSite(rsrp);
    map.serving_site.push_back(serving);
    if (model.rsrqFromInterference()) {
      for (int s = 0; s < site_count; ++s) {
        all[static_cast<std::size_t>(s)].rsrq_db = rsrqDb(rsrp, s, scenario.channel.interference);
      }
    }
    // Neighbours: nearest first; stable sort keeps the lower index first on a tie.
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return all[static_cast<std::size_t>(a)].distance_m <
             all[static_cast<std::size_t>(b)].distance_m;
    });
    for (int k = 0; k < map.neighbours; ++k) {
      map.links.push_back(all[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]);
    }
    map.reliable.push_back(insideAnyDisc(centre, map.reliable_zone) ? 1 : 0);
  }
  return map;
}

}  // namespace skyroute
