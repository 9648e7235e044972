#include <algorithm>
#include <numeric>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/interference.h"
#include "cellular_channel/link_profile.h"
#include "cellular_channel/mobility_legs.h"
#include "cellular_channel/site_search.h"
#include "common/disc_index.h"
#include "common/parallel.h"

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

namespace {
RadioMap buildLayer(const Scenario& scenario, const ChannelModel& model);
RadioMap buildLayers(const Scenario& scenario, const ChannelModel& model);
}  // namespace

RadioMap buildRadioMap(const Scenario& scenario, const ChannelModel& model) {
  RadioMap map = buildLayers(scenario, model);
  if (scenario.rewards.paysMobility()) map.legs = buildMobilityLegs(scenario, model);
  return map;
}

namespace {

RadioMap buildLayers(const Scenario& scenario, const ChannelModel& model) {
  if (scenario.altitudes_m.size() <= 1) return buildLayer(scenario, model);
  // One map per layer at its altitude, the layers one after the other.
  RadioMap map;
  for (std::size_t layer = 0; layer < scenario.altitudes_m.size(); ++layer) {
    Scenario at = scenario;
    at.altitude_m = scenario.altitudes_m[layer];
    at.altitudes_m = {at.altitude_m};
    RadioMap one = buildLayer(at, model);
    if (layer == 0) {
      map = std::move(one);
      continue;
    }
    ++map.layers;
    map.links.insert(map.links.end(), one.links.begin(), one.links.end());
    map.serving_site.insert(map.serving_site.end(), one.serving_site.begin(),
                            one.serving_site.end());
    map.reliable.insert(map.reliable.end(), one.reliable.begin(), one.reliable.end());
    map.outage_probability.insert(map.outage_probability.end(), one.outage_probability.begin(),
                                  one.outage_probability.end());
    map.higher_zones.push_back(std::move(one.reliable_zone));
    map.interference_error_db = std::max(map.interference_error_db, one.interference_error_db);
  }
  return map;
}

RadioMap buildLayer(const Scenario& scenario, const ChannelModel& model) {
  const Grid& grid = scenario.grid;
  const int site_count = static_cast<int>(scenario.sites.size());
  RadioMap map;
  map.grid = grid;
  map.neighbours = std::min(scenario.channel.neighbours, site_count);
  map.reliable_zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);
  const std::size_t cells = static_cast<std::size_t>(grid.cellCount());
  map.links.resize(cells * static_cast<std::size_t>(map.neighbours));
  map.serving_site.resize(cells);
  map.reliable.resize(cells);
  const bool need_outage = scenario.rewards.outage_per_s != 0.0;
  if (need_outage) map.outage_probability.resize(cells);

  const SiteSearch search(scenario, model);
  const DiscIndex zone(map.reliable_zone, grid.cellSize(), {0.0, 0.0},
                       {grid.cols() * grid.cellSize(), grid.rows() * grid.cellSize()});
  const bool need_power = model.rsrqFromInterference();
  std::vector<double> error_db(cells, 0.0);
  parallelBlocks(grid.cellCount(), [&](int begin, int end) {
    NearbyLinks near;
    std::vector<int> order;
    for (int cell = begin; cell < end; ++cell) {
      const Point centre = grid.center(grid.cellAt(cell));
      search.linksAt(centre, map.neighbours, need_power, near);
      const std::size_t c = static_cast<std::size_t>(cell);
      // Serving site: strongest RSRP; the lower index wins a tie.
      map.serving_site[c] = near.links[static_cast<std::size_t>(strongestSite(near.rsrp_dbm))].site;
      // Neighbours: nearest first; stable sort keeps the lower index first on a tie.
      order.resize(near.links.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return near.links[static_cast<std::size_t>(a)].distance_m <
               near.links[static_cast<std::size_t>(b)].distance_m;
      });
      for (int k = 0; k < map.neighbours; ++k) {
        map.links[c * static_cast<std::size_t>(map.neighbours) + static_cast<std::size_t>(k)] =
            near.links[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
      }
      map.reliable[c] = zone.inside(centre) ? 1 : 0;
      if (need_power) error_db[c] = errorBoundDb(near, scenario.channel.interference);
      if (need_outage) map.outage_probability[c] = outageProbabilityAt(scenario, model, centre);
    }
  });
  map.interference_error_db = *std::max_element(error_db.begin(), error_db.end());
  return map;
}

}  // namespace

}  // namespace skyroute
