#include "cellular_channel/shared_network.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "cellular_channel/interference.h"
#include "cellular_channel/shared_network_terms.h"
#include "common/parallel.h"
#include "common/vector_clones.h"

namespace skyroute {
namespace {

using network_terms::heardMw;
using network_terms::neededShare;
using network_terms::rbPowerDbm;
using network_terms::servingPathLossDb;

constexpr double kResourceBlockHz = 180e3;
constexpr int kMaxLoadIterations = 200;
constexpr double kLoadTolerance = 1e-12;

double riseDb(const NetworkMap& map, double interference_mw) {
  return 10.0 * std::log10(1.0 + interference_mw / map.site_noise_mw);
}

// The UAVs' uplink at every site each does not use, each received share x P_RB / PL
// (mW), PL = P_RS / RSRP in mW, added into `interference_mw` (per site) UAV after UAV,
// with the sites' 1 / P_RS (`rs_inverse_mw`) for the division; `sent_mw` per UAV its
// share x P_RB.
void addUplinkAtHeardSites(const NetworkMap& map, const std::vector<int>& states,
                           const std::vector<double>& sent_mw, const double* rs_inverse_mw,
                           double* interference_mw) {
  for (std::size_t u = 0; u < states.size(); ++u) {
    const int serving = map.serving[static_cast<std::size_t>(states[u])];
    const std::size_t first = map.firstHeard(states[u]);
    const double* rsrp_mw = map.heard_rsrp_mw.data() + first;
    const int* sites = map.heard_site.data() + first;
    for (int i = 0; i < map.heard; ++i)
      if (sites[i] != serving)
        interference_mw[sites[i]] += sent_mw[u] * rsrp_mw[i] * rs_inverse_mw[sites[i]];
  }
}

// Four doubles as one value (GCC's and Clang's vector extension): one AVX2 register, or
// two SSE2 ones; element-wise arithmetic, so the same bits either way.
using Lanes = double __attribute__((vector_size(32)));
constexpr std::size_t kLanes = 4, kVectors = 4;  // kBlock sums held in registers
constexpr std::size_t kBlock = kVectors * kLanes;

// (By reference: a vector value returned changes the ABI between the clones.)
void load(Lanes& v, const double* p) {
  std::memcpy(&v, p, sizeof v);
}

// sinr[u] = signal[u] / (floor[u] + sum_j above[j] gain[j x stride + u]), j in order, the
// UAVs (`stride` of them, a multiple of kBlock) kBlock at a time.
SKYROUTE_VECTOR_CLONES
void blockedSinr(const double* gain, std::size_t stride, const double* above, std::size_t loaded,
                 const double* floor, const double* signal, double* sinr) {
  for (std::size_t first = 0; first < stride; first += kBlock) {
    Lanes sum[kVectors];
    for (std::size_t b = 0; b < kVectors; ++b) load(sum[b], floor + first + b * kLanes);
    for (std::size_t j = 0; j < loaded; ++j) {
      const Lanes a = Lanes{} + above[j];
      const double* row = gain + j * stride + first;
      for (std::size_t b = 0; b < kVectors; ++b) {
        Lanes g;
        load(g, row + b * kLanes);
        sum[b] += a * g;
      }
    }
    for (std::size_t b = 0; b < kVectors; ++b) {
      Lanes ratio;
      load(ratio, signal + first + b * kLanes);
      ratio /= sum[b];
      std::memcpy(sinr + first + b * kLanes, &ratio, sizeof ratio);
    }
  }
}

// The same where every site is heard (`rows[u]` UAV u's RSRP in mW at every site), the
// sites kBlock at a time, each block's sums held in registers over the UAVs in order: a
// UAV adds an exact +0 at its serving site, so the same bits.
SKYROUTE_VECTOR_CLONES
void blockedUplink(const double* const* rows, const int* serving, const double* sent_mw,
                   std::size_t uavs, const double* rs_inverse_mw, std::size_t sites,
                   double* interference_mw) {
  std::size_t first = 0;
  for (; first + kBlock <= sites; first += kBlock) {
    Lanes sum[kVectors], inverse[kVectors];
    for (std::size_t b = 0; b < kVectors; ++b) {
      load(sum[b], interference_mw + first + b * kLanes);
      load(inverse[b], rs_inverse_mw + first + b * kLanes);
    }
    for (std::size_t u = 0; u < uavs; ++u) {
      const Lanes sent = Lanes{} + sent_mw[u];
      for (std::size_t b = 0; b < kVectors; ++b) {
        Lanes rsrp;
        load(rsrp, rows[u] + first + b * kLanes);
        Lanes term = sent * rsrp * inverse[b];
        const std::size_t at = static_cast<std::size_t>(serving[u]) - (first + b * kLanes);
        if (at < kLanes) term[at] = 0.0;
        sum[b] += term;
      }
    }
    for (std::size_t b = 0; b < kVectors; ++b)
      std::memcpy(interference_mw + first + b * kLanes, &sum[b], sizeof sum[b]);
  }
  for (; first < sites; ++first)
    for (std::size_t u = 0; u < uavs; ++u)
      if (static_cast<std::size_t>(serving[u]) != first)
        interference_mw[first] += sent_mw[u] * rows[u][first] * rs_inverse_mw[first];
}

// Per site, the UAVs' uplink received there (mW per resource block), `sent_mw` per UAV
// its share x P_RB.
std::vector<double> uplinkInterference(const NetworkMap& map, const std::vector<int>& states,
                                       const std::vector<int>& serving,
                                       const std::vector<double>& sent_mw) {
  const std::size_t sites = static_cast<std::size_t>(map.sites);
  std::vector<double> interference_mw(sites, 0.0), rs_inverse_mw(sites);
  for (std::size_t j = 0; j < sites; ++j) rs_inverse_mw[j] = 1.0 / map.rs_power_mw[j];
  if (map.heard != map.sites) {
    addUplinkAtHeardSites(map, states, sent_mw, rs_inverse_mw.data(), interference_mw.data());
    return interference_mw;
  }
  std::vector<const double*> rows(states.size());
  for (std::size_t u = 0; u < states.size(); ++u)
    rows[u] = map.heard_rsrp_mw.data() + map.firstHeard(states[u]);
  blockedUplink(rows.data(), serving.data(), sent_mw.data(), states.size(), rs_inverse_mw.data(),
                sites, interference_mw.data());
  return interference_mw;
}

// What each UAV of an instant hears of the sites serving UAVs, gathered once for the
// iterations: gain[j x stride + u] = P_uj of loaded site j (0 for u's own, so that adding
// its term adds nothing), and the rest of its SINR's terms,
//   N + g sum_{j != s} P_j + sum_{j loaded, j != s} (L_j - g) P_j,
// every other heard site at the ground load. The UAVs padded to whole blocks of kBlock:
// each block's sums held in registers over all the loaded sites (j in order, as one sum
// per UAV would take them: the same bits), not loaded and stored again for every site.
struct LoadedGains {
  LoadedGains(const NetworkMap& map, const std::vector<int>& states,
              const std::vector<int>& serving, const std::vector<int>& loaded)
      : uavs(states.size()),
        stride((uavs + kBlock - 1) / kBlock * kBlock),
        gain(loaded.size() * stride, 0.0),
        floor(stride, 1.0),
        signal(stride, 0.0) {
    for (std::size_t u = 0; u < uavs; ++u) {
      const std::size_t state = static_cast<std::size_t>(states[u]);
      floor[u] = map.ue_noise_mw + map.ground_load * map.others_mw[state];
      signal[u] = heardMw(map, states[u], serving[u]);
    }
    for (std::size_t u = 0; u < uavs; ++u) {
      const double* row =
          map.heard == map.sites ? map.heard_rsrp_mw.data() + map.firstHeard(states[u]) : nullptr;
      // The row two UAVs on fetched meanwhile: rows of some 2.7 kB in a map of some
      // 100 MB, read here at the loaded sites only (a fixed point over 78 UAVs on rows
      // not in cache measured 62 -> 44 us with it).
      if (row && u + 2 < uavs) {
        const double* ahead = map.heard_rsrp_mw.data() + map.firstHeard(states[u + 2]);
        for (int k = 0; k < map.sites; k += 8) __builtin_prefetch(ahead + k);
      }
      for (std::size_t j = 0; j < loaded.size(); ++j)
        gain[j * stride + u] = loaded[j] == serving[u] ? 0.0
                               : row                   ? row[loaded[j]]
                                                       : heardMw(map, states[u], loaded[j]);
    }
  }
  // Every UAV's SINR (linear) at the sites' `load` (sinr sized `stride`).
  void sinr(const NetworkMap& map, const std::vector<double>& load, const std::vector<int>& loaded,
            std::vector<double>& sinr) const {
    above.resize(loaded.size());
    for (std::size_t j = 0; j < loaded.size(); ++j)
      above[j] = load[static_cast<std::size_t>(loaded[j])] - map.ground_load;
    blockedSinr(gain.data(), stride, above.data(), above.size(), floor.data(), signal.data(),
                sinr.data());
  }
  std::size_t uavs, stride;
  std::vector<double> gain, floor, signal;
  mutable std::vector<double> above;  // the loaded sites' load above the ground's, per call
};

// The downlink's least fixed point of the loads, and every UAV's SINR (linear) at it.
std::vector<double> solveLoads(const NetworkMap& map, const std::vector<int>& states,
                               NetworkInstant& n) {
  const std::size_t sites = static_cast<std::size_t>(map.sites);
  n.site_load.assign(sites, map.ground_load);
  n.loaded_sites = n.serving;
  std::sort(n.loaded_sites.begin(), n.loaded_sites.end());
  n.loaded_sites.erase(std::unique(n.loaded_sites.begin(), n.loaded_sites.end()),
                       n.loaded_sites.end());
  if (states.empty()) return {};
  const LoadedGains gains(map, states, n.serving, n.loaded_sites);
  std::vector<double> sinr(gains.stride);
  std::vector<double> next(sites, map.ground_load);
  for (int iteration = 0; iteration < kMaxLoadIterations; ++iteration) {
    for (const int j : n.loaded_sites) next[static_cast<std::size_t>(j)] = map.ground_load;
    gains.sinr(map, n.site_load, n.loaded_sites, sinr);
    for (std::size_t u = 0; u < states.size(); ++u)
      next[static_cast<std::size_t>(n.serving[u])] += neededShare(map, sinr[u]);
    double change = 0.0;
    for (const int s : n.serving) {  // only the serving sites' loads move
      const std::size_t j = static_cast<std::size_t>(s);
      next[j] = std::min(1.0, next[j]);
      change = std::max(change, next[j] - n.site_load[j]);
    }
    n.site_load.swap(next);
    if (change < kLoadTolerance) break;
  }
  gains.sinr(map, n.site_load, n.loaded_sites, sinr);  // at the loads reached
  sinr.resize(states.size());
  return sinr;
}

}  // namespace

// Per state, its heard sites' RSRP but the serving site's, summed in site order.
static std::vector<double> othersOf(const NetworkMap& map) {
  std::vector<double> others(static_cast<std::size_t>(map.states), 0.0);
  for (int state = 0; state < map.states; ++state) {
    const std::size_t first = map.firstHeard(state);
    for (std::size_t i = first; i < first + static_cast<std::size_t>(map.heard); ++i)
      if (map.heard_site[i] != map.serving[static_cast<std::size_t>(state)])
        others[static_cast<std::size_t>(state)] += map.heard_rsrp_mw[i];
  }
  return others;
}

NetworkMap NetworkMap::everySite(int sites, const std::vector<double>& rsrp_dbm) {
  NetworkMap map;
  map.sites = map.heard = sites;
  map.states = static_cast<int>(rsrp_dbm.size()) / sites;
  map.heard_rsrp_dbm = rsrp_dbm;
  map.rs_power_dbm.assign(static_cast<std::size_t>(sites), 0.0);  // PL = -RSRP
  map.rs_power_mw.assign(static_cast<std::size_t>(sites), 1.0);
  for (int state = 0; state < map.states; ++state) {
    int best = 0;
    for (int site = 0; site < sites; ++site) {
      map.heard_site.push_back(site);
      map.heard_rsrp_mw.push_back(milliwatts(rsrp_dbm[map.firstHeard(state) + site]));
      if (rsrp_dbm[map.firstHeard(state) + site] > rsrp_dbm[map.firstHeard(state) + best])
        best = site;
    }
    map.serving.push_back(best);
    map.serving_rsrp_dbm.push_back(rsrp_dbm[map.firstHeard(state) + best]);
  }
  map.others_mw = othersOf(map);
  return map;
}

NetworkMap buildNetworkMap(const Scenario& scenario, const ChannelModel& model) {
  const SharedNetworkSpec& spec = scenario.fleet.network;
  const int sites = static_cast<int>(scenario.sites.size());
  const int heard = spec.heard_sites > 0 ? std::min(spec.heard_sites, sites) : sites;
  const int cells = scenario.grid.cellCount();
  const int layers = static_cast<int>(std::max<std::size_t>(scenario.altitudes_m.size(), 1));
  NetworkMap map;
  map.sites = sites;
  map.heard = heard;
  map.states = cells * layers;
  const std::size_t states = static_cast<std::size_t>(map.states);
  const std::size_t row = static_cast<std::size_t>(heard);
  map.serving.resize(states);
  map.serving_rsrp_dbm.resize(states);
  map.heard_site.resize(states * row);
  map.heard_rsrp_dbm.resize(states * row);
  map.heard_rsrp_mw.resize(states * row);
  for (int layer = 0; layer < layers; ++layer) {
    Scenario at = scenario;
    if (!scenario.altitudes_m.empty())
      at.altitude_m = scenario.altitudes_m[static_cast<std::size_t>(layer)];
    // Each cell's row on its own, so on every core: the same bits.
    parallelBlocks(cells, [&](int begin, int end) {
      std::vector<LinkMeasurement> links;
      std::vector<double> rsrp;
      std::vector<int> order(static_cast<std::size_t>(sites));
      for (int cell = begin; cell < end; ++cell) {
        const std::size_t state = static_cast<std::size_t>(layer * cells + cell);
        linksAt(at, model, scenario.grid.center(scenario.grid.cellAt(cell)), links, rsrp);
        map.serving[state] = strongestSite(rsrp);
        map.serving_rsrp_dbm[state] = rsrp[static_cast<std::size_t>(map.serving[state])];
        strongestSites(rsrp, heard, order);
        for (std::size_t k = 0; k < row; ++k) {
          const std::size_t site = static_cast<std::size_t>(order[k]);
          map.heard_site[state * row + k] = static_cast<int>(site);
          map.heard_rsrp_dbm[state * row + k] = rsrp[site];
          map.heard_rsrp_mw[state * row + k] = milliwatts(rsrp[site]);
        }
      }
    });
  }
  map.others_mw = othersOf(map);
  map.resource_blocks = spec.resourceBlocks();
  for (const Site& site : scenario.sites) {
    map.rs_power_dbm.push_back(site.tx_power_dbm - 10.0 * std::log10(12.0 * map.resource_blocks));
    map.rs_power_mw.push_back(milliwatts(map.rs_power_dbm.back()));
  }
  map.ground_load = scenario.channel.interference.load;
  map.ue_noise_mw = milliwatts(scenario.channel.interference.noisePerResourceElementDbm());
  map.site_noise_mw =
      milliwatts(-174.0 + 10.0 * std::log10(kResourceBlockHz) + spec.site_noise_figure_db);
  map.bandwidth_hz = spec.bandwidth_mhz * 1e6;
  map.demand_bps = scenario.fleet.c2_rate_kbps * 1e3;
  map.p0_dbm = spec.p0_dbm;
  map.alpha = spec.alpha;
  map.ue_max_power_dbm = spec.ue_max_power_dbm;
  return map;
}

NetworkInstant shareNetwork(const NetworkMap& map, const std::vector<int>& states,
                            InstantParts parts) {
  NetworkInstant n;
  const bool all = parts == InstantParts::kAll;
  const std::size_t sites = static_cast<std::size_t>(map.sites), uavs = states.size();
  for (std::vector<double>* per_uav : {&n.sinr_db, &n.share, &n.rate_kbps, &n.rb_power_dbm})
    per_uav->reserve(uavs);
  n.outage.reserve(uavs);
  n.serving.reserve(uavs);
  for (const int state : states) n.serving.push_back(map.serving[static_cast<std::size_t>(state)]);
  const std::vector<double> sinr = solveLoads(map, states, n);
  n.uav_need.assign(sites, 0.0);
  std::vector<double> need(uavs), sent_mw(uavs);
  for (std::size_t u = 0; u < uavs; ++u) {
    if (all) n.sinr_db.push_back(10.0 * std::log10(sinr[u]));
    need[u] = neededShare(map, sinr[u]);
    n.uav_need[static_cast<std::size_t>(n.serving[u])] += need[u];
  }
  const double room = 1.0 - map.ground_load;
  for (std::size_t u = 0; u < uavs; ++u) {
    const std::size_t s = static_cast<std::size_t>(n.serving[u]);
    const double scale = n.uav_need[s] > room ? room / n.uav_need[s] : 1.0;
    n.share.push_back(need[u] * scale);
    if (all)
      n.rate_kbps.push_back(n.share.back() * map.bandwidth_hz * std::log2(1.0 + sinr[u]) / 1e3);
    n.outage.push_back(scale < 1.0 ? 1 : 0);
    n.rb_power_dbm.push_back(rbPowerDbm(map, n.share.back(), servingPathLossDb(map, states[u])));
    sent_mw[u] = n.share.back() * milliwatts(n.rb_power_dbm.back());
  }
  n.interference_mw = uplinkInterference(map, states, n.serving, sent_mw);
  if (all)
    for (std::size_t j = 0; j < sites; ++j) n.rise_db.push_back(riseDb(map, n.interference_mw[j]));
  return n;
}

}  // namespace skyroute
