#include <algorithm>
#include <numeric>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/interference.h"

namespace skyroute {

void linksAt(const Scenario& scenario, const ChannelModel& model, Point p,
             std::vector<LinkMeasurement>& links, std::vector<double>& rsrp_dbm) {
  const std::size_t site_count = scenario.sites.size();
  links.resize(site_count);
  rsrp_dbm.resize(site_count);
  for (std::size_t s = 0; s < site_count; ++s) {
    links[s] = model.link(scenario.sites, static_cast<int>(s), p, scenario.altitude_m);
    rsrp_dbm[s] = links[s].rsrp_dbm;
  }
  if (model.rsrqFromInterference()) {
    const double denominator_db = rsrqDenominatorDb(rsrp_dbm, scenario.channel.interference);
    for (std::size_t s = 0; s < site_count; ++s) links[s].rsrq_db = rsrp_dbm[s] - denominator_db;
  }
}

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

  std::vector<LinkMeasurement> all;
  std::vector<int> order(static_cast<std::size_t>(site_count));
  std::vector<double> rsrp;
  for (int cell = 0; cell < grid.cellCount(); ++cell) {
    const Point centre = grid.center(grid.cellAt(cell));
    linksAt(scenario, model, centre, all, rsrp);
    // Serving site: strongest RSRP; the lower index wins a tie.
    map.serving_site.push_back(strongestSite(rsrp));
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
