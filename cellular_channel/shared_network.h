// The network a fleet shares (fleet.network, common/fleet_spec.h): at one instant, with
// every airborne UAV over the centre of its state's cell, what each UAV gets from its
// serving site and what the UAVs cost the ground users.
//
// Downlink (a load-coupled network, Siomina and Yuan 2012): each UAV u is served by the
// strongest site s(u) (the radio map's); the load of site j is its ground load g
// (channel.interference.load) plus the resource shares of the UAVs it serves,
//
//   SINR_u = P_us / (sum_{j != s} L_j P_uj + N_RE)               (interference.h's form)
//   rho_u  = R / (B log2(1 + SINR_u))                             share to carry demand R
//   L_j    = min(1, g + sum_{u : s(u) = j} rho_u)
//
// solved from L = g upwards (the map is monotone, so the iteration rises to its least
// fixed point); at most 1 - g is left to UAVs: a site whose UAVs need more scales their
// shares down alike, and a UAV whose share times B log2(1 + SINR) is below R is in
// outage.
//
// Uplink: each UAV transmits on its share of the N_RB resource blocks (M = rho N_RB) with
// open-loop power control (TS 36.213 5.1.1.1, closed-loop term 0), per resource block
//
//   P_RB = min(Pmax - 10 log10 max(M, 1), P0 + alpha PL_s),    PL_j = P_RS,j - RSRP_uj
//
// (PL as the UE estimates it: the site's reference-signal power per resource element
// less its RSRP). Its signal, received at every site j it does not use, occupies M / N_RB
// of the band on average; the rise over thermal at j is
//
//   RoT_j = 10 log10(1 + sum_u (M_u / N_RB) P_RB,u / PL_uj / N_RB0),
//   N_RB0 = -174 dBm/Hz + 10 log10(180 kHz) + NF_site.
//
// The uplink share is taken equal to the downlink's (C2 runs both ways at the same rate).
#pragma once

#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/scenario.h"

namespace skyroute {

// What the shared network needs of the channel: at every state's centre (cell and layer)
// the RSRP of the sites it hears (the fleet.network.heard_sites strongest, all of them
// by default: the sites left out are neither interference nor interfered with there),
// and the constants of the formulas above.
struct NetworkMap {
  int sites = 0;
  int states = 0;
  int heard = 0;                         // sites per state
  std::vector<int> heard_site;           // states x heard, in site order
  std::vector<double> heard_rsrp_dbm;    // the same, their RSRP
  std::vector<double> heard_rsrp_mw;     // and in mW
  std::vector<double> others_mw;         // per state: the heard sites' but the serving's, summed
  std::vector<int> serving;              // per state: the strongest site (the radio map's)
  std::vector<double> serving_rsrp_dbm;  // and its RSRP (for the path loss: off the rows)
  std::vector<double> rs_power_dbm;      // per site: reference-signal power per resource element
  std::vector<double> rs_power_mw;       // and in mW
  double ground_load = 0.5;
  double ue_noise_mw = 0.0;    // N_RE at the UAV
  double site_noise_mw = 0.0;  // N_RB0 at a site
  double bandwidth_hz = 10e6;
  int resource_blocks = 50;
  double demand_bps = 100e3;
  double p0_dbm = -80.0, alpha = 0.8, ue_max_power_dbm = 23.0;

  std::size_t firstHeard(int state) const {
    return static_cast<std::size_t>(state) * static_cast<std::size_t>(heard);
  }
  // A map that hears every site, from `rsrp_dbm` (states x sites), the sites' reference
  // signals at 0 dBm (so PL = -RSRP) and the other constants their defaults: for tests.
  static NetworkMap everySite(int sites, const std::vector<double>& rsrp_dbm);
};

NetworkMap buildNetworkMap(const Scenario& scenario, const ChannelModel& model);

// One instant of the shared network.
struct NetworkInstant {
  std::vector<double> site_load;        // per site, ground and UAVs, at most 1
  std::vector<double> rise_db;          // per site: the UAVs' uplink rise over thermal
  std::vector<double> interference_mw;  // per site: their summed power per resource block
  std::vector<double> uav_need;         // per site: its UAVs' shares before scaling down
  std::vector<int> loaded_sites;        // the sites serving UAVs (load above ground), in order
  // Per UAV, in the order given:
  std::vector<int> serving;
  std::vector<double> sinr_db;
  std::vector<double> share;         // of the site's resource blocks, after any scaling down
  std::vector<double> rate_kbps;     // share x B log2(1 + SINR)
  std::vector<char> outage;          // rate below demand
  std::vector<double> rb_power_dbm;  // uplink power per resource block
};

// The network with UAVs at `states` (each a state index). No UAV: the ground load alone.
// kForPricing leaves rise_db, sinr_db and rate_kbps empty: the pricing (PricingInstant,
// AddedUavs, meanInstant) does not read them.
enum class InstantParts { kAll, kForPricing };
NetworkInstant shareNetwork(const NetworkMap& map, const std::vector<int>& states,
                            InstantParts parts = InstantParts::kAll);

// An instant as the pricing reads it (AddedUavs): the loads and the UAVs' needs at the
// sites serving UAVs (the others are at the ground load and need nothing) and every
// site's uplink interference; a third of the whole, what the interference-aware planner
// keeps of each of the many it solves.
struct PricingInstant {
  std::vector<int> loaded_sites;
  std::vector<double> load, need;  // per loaded site
  std::vector<double> interference_mw;

  PricingInstant() = default;
  explicit PricingInstant(const NetworkInstant& n);
};

// What one more UAV at `state` would get and cost, with the others' instant fixed: its
// outage (its share at its serving site beside theirs) and the rise over thermal it adds,
// summed over the sites it does not use (dB).
struct AddedUav {
  bool outage = false;
  double rise_db = 0.0;
};
AddedUav addUav(const NetworkMap& map, const NetworkInstant& others, int state);
// addUav at many states against one instant, its per-site terms taken once.
class AddedUavs {
 public:
  AddedUavs(const NetworkMap& map, const PricingInstant& others);
  AddedUav at(int state) const;

 private:
  double interferenceAt(int state, int serving) const;
  double riseDbAt(int state, int serving, double sent_mw) const;
  const NetworkMap& map_;
  std::vector<int> loaded_;            // the others' sites above the ground load
  std::vector<double> above_;          // and by how much
  std::vector<double> dense_above_;    // the same per site (0 elsewhere), if every one heard
  std::vector<double> need_;           // per site: the others' needs
  std::vector<double> uplink_weight_;  // per site: 1 / (P_RS (N_RB0 + I))
};

// The mean of instants, site by site (load, need, interference): what a UAV planned
// against the others' time-averaged network sees (planner/fleet_interference.h).
// No instants: the ground load alone.
PricingInstant meanInstant(const NetworkMap& map,
                           const std::vector<const PricingInstant*>& instants);

}  // namespace skyroute
