// The shared network worked by hand on a map of two sites and two states: the load's
// fixed point (checked against a bisection of its scalar equation), the overloaded site,
// the uplink power and rise over thermal, one UAV alone seeing interference.h's SINR, and
// a UAV added beside others (addUav) against the formulas summed term by term on a map of
// 301 sites, where the product of its rises leaves a double's range; and many UAVs at
// many sites against plain loops summing the same terms in the same order, bit for bit.
#include "cellular_channel/shared_network.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "cellular_channel/interference.h"

namespace skyroute {
namespace {

// State 0 hears A at -80 dBm and B at -90; state 1 the other way round. Both sites send
// 0 dBm per resource element, so the path loss is minus the RSRP.
NetworkMap twoSites() {
  NetworkMap m = NetworkMap::everySite(2, {-80.0, -90.0, -90.0, -80.0});
  m.rs_power_dbm = {0.0, 0.0};
  m.rs_power_mw = {1.0, 1.0};
  m.ground_load = 0.5;
  m.ue_noise_mw = 0.0;      // so that SINR = 10 / L_other
  m.site_noise_mw = 1e-12;  // -120 dBm per resource block
  m.bandwidth_hz = 1e6;
  m.resource_blocks = 5;
  m.demand_bps = 1e6;
  m.p0_dbm = -80.0;
  m.alpha = 0.8;
  m.ue_max_power_dbm = 23.0;
  return m;
}

TEST(SharedNetwork, TheLoadsRiseToTheFixedPointOfTheirEquation) {
  // Symmetric UAVs at states 0 and 1: L = 0.5 + rho(L), rho(L) = 1 / log2(1 + 10 / L).
  const NetworkInstant n = shareNetwork(twoSites(), {0, 1});
  double lo = 0.5, hi = 1.0;
  const auto excess = [](double L) { return 0.5 + 1.0 / std::log2(1.0 + 10.0 / L) - L; };
  for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(n.site_load[0], lo, 1e-10);
  EXPECT_NEAR(n.site_load[1], lo, 1e-10);
  EXPECT_NEAR(n.sinr_db[0], 10.0 * std::log10(10.0 / lo), 1e-9);
  EXPECT_NEAR(n.share[0], lo - 0.5, 1e-10);  // under the room of 0.5: carried in full
  EXPECT_NEAR(n.rate_kbps[0], 1000.0, 1e-6);
  EXPECT_FALSE(n.outage[0]);
  EXPECT_EQ(n.serving, (std::vector<int>{0, 1}));
}

TEST(SharedNetwork, ASiteNotHeardIsNeitherInterferenceNorInterferedWith) {
  // Three sites, each state hearing its two strongest: state 0 hears A (-80) and B (-90),
  // not C (-95); state 1 hears B (-80) and C (-85), not A (-100).
  NetworkMap m = NetworkMap::everySite(3, {-80.0, -90.0, -95.0, -100.0, -80.0, -85.0});
  NetworkMap all = m;
  m.heard = 2;
  m.heard_site = {0, 1, 1, 2};
  m.heard_rsrp_dbm = {-80.0, -90.0, -80.0, -85.0};
  m.heard_rsrp_mw = {1e-8, 1e-9, 1e-8, std::pow(10.0, -8.5)};
  m.others_mw = {1e-9, std::pow(10.0, -8.5)};  // the heard but the serving
  for (NetworkMap* map : {&m, &all}) {
    map->rs_power_dbm = {0.0, 0.0, 0.0};
    map->rs_power_mw = {1.0, 1.0, 1.0};
    map->ue_noise_mw = 0.0;
    map->site_noise_mw = 1e-12;
    map->bandwidth_hz = 1e6;
    map->resource_blocks = 5;
    map->demand_bps = 1e5;
  }
  const NetworkInstant n = shareNetwork(m, {0});
  EXPECT_NEAR(n.sinr_db[0], -80.0 - 10.0 * std::log10(0.5 * 1e-9), 1e-9);  // B alone
  EXPECT_EQ(n.rise_db[2], 0.0);                                            // C hears nothing of it
  EXPECT_GT(n.rise_db[1], 0.0);
  EXPECT_LT(shareNetwork(all, {0}).sinr_db[0], n.sinr_db[0]);  // all of them: C interferes too
  EXPECT_GT(shareNetwork(all, {0}).rise_db[2], 0.0);
}

TEST(SharedNetwork, AnOverloadedSiteScalesItsUavsDownAndPutsThemInOutage) {
  NetworkMap m = twoSites();
  m.demand_bps = 4e6;
  // Two UAVs at state 0 on site A; B at its ground load 0.5: SINR = 10 / 0.5 = 20,
  // rho = 4 / log2(21) = 0.9107 each; they need 1.82 of a room of 0.5.
  const NetworkInstant n = shareNetwork(m, {0, 0});
  const double rho = 4.0 / std::log2(21.0);
  EXPECT_DOUBLE_EQ(n.site_load[1], 0.5);
  EXPECT_DOUBLE_EQ(n.site_load[0], 1.0);
  EXPECT_NEAR(n.uav_need[0], 2.0 * rho, 1e-12);
  EXPECT_NEAR(n.share[0], 0.25, 1e-12);
  EXPECT_NEAR(n.rate_kbps[0], 0.25 * 1e3 * std::log2(21.0), 1e-9);
  EXPECT_TRUE(n.outage[0] && n.outage[1]);
}

TEST(SharedNetwork, TheUplinkPowerAndTheRiseOverThermalAreTheFormulas) {
  const NetworkMap m = twoSites();
  const NetworkInstant n = shareNetwork(m, {0});
  // Alone at state 0: SINR = 10 / 0.5 = 20, share rho = 1 / log2(21) = 0.2277, so
  // M = 1.14 blocks; P_RB = min(23 - 10 log10 M, -80 + 0.8 x 80) = -16 dBm. At B
  // (90 dB away): share x 10^((-16 - 90) / 10) mW over the -120 dBm noise.
  const double rho = 1.0 / std::log2(21.0);
  EXPECT_NEAR(n.share[0], rho, 1e-12);
  EXPECT_DOUBLE_EQ(n.rb_power_dbm[0], -16.0);
  EXPECT_NEAR(n.rise_db[1], 10.0 * std::log10(1.0 + rho * std::pow(10.0, -10.6) / 1e-12), 1e-9);
  EXPECT_EQ(n.rise_db[0], 0.0);  // its own site: signal, not interference
  // Capped: a far UAV (PL 160 dB) on a share of 2 blocks sends 23 - 3.01 dBm per block.
  NetworkMap far = NetworkMap::everySite(2, {-160.0, -170.0, -90.0, -80.0});
  far.rs_power_dbm = m.rs_power_dbm;
  far.rs_power_mw = m.rs_power_mw;
  far.ground_load = m.ground_load;
  far.site_noise_mw = m.site_noise_mw;
  far.bandwidth_hz = m.bandwidth_hz;
  far.resource_blocks = m.resource_blocks;
  far.demand_bps = m.demand_bps;
  far.ue_noise_mw = 1e-20;
  const NetworkInstant f = shareNetwork(far, {0});
  EXPECT_NEAR(f.rb_power_dbm[0], 23.0 - 10.0 * std::log10(std::max(f.share[0] * 5.0, 1.0)), 1e-12);
}

TEST(SharedNetwork, OneUavAloneSeesTheUniformLoadsSinr) {
  NetworkMap m = twoSites();
  InterferenceSpec spec;
  spec.load = m.ground_load;
  m.ue_noise_mw = milliwatts(spec.noisePerResourceElementDbm());
  const NetworkInstant n = shareNetwork(m, {1});
  EXPECT_NEAR(n.sinr_db[0], sinrDb({-90.0, -80.0}, 1, spec), 1e-12);
  // What a UAV added to nobody would get and cost is what it gets alone.
  const AddedUav added = addUav(m, shareNetwork(m, {}), 1);
  EXPECT_FALSE(added.outage);
  EXPECT_NEAR(added.rise_db, n.rise_db[0], 1e-12);
}

// One state hearing `sites` sites (the strongest `heard` of them), site s at -10 - s % 7
// dBm but site 3 at -5 (the serving one), every site's reference signal at 0 dBm: a path
// loss of 10 dB or so, so that an uplink rises hundreds of sites 20 dB and more each.
NetworkMap oneStateHearing(int sites, int heard) {
  std::vector<double> rsrp(static_cast<std::size_t>(sites));
  for (int j = 0; j < sites; ++j) rsrp[static_cast<std::size_t>(j)] = -10.0 - j % 7;
  rsrp[3] = -5.0;
  NetworkMap m = NetworkMap::everySite(sites, rsrp);
  if (heard < sites) {
    std::vector<int> order(static_cast<std::size_t>(sites));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return rsrp[static_cast<std::size_t>(a)] > rsrp[static_cast<std::size_t>(b)];
    });
    std::sort(order.begin(), order.begin() + heard);
    m.heard = heard;
    m.heard_site.assign(order.begin(), order.begin() + heard);
    m.heard_rsrp_dbm.clear();
    m.heard_rsrp_mw.clear();
    m.others_mw = {0.0};
    for (const int j : m.heard_site) {
      m.heard_rsrp_dbm.push_back(rsrp[static_cast<std::size_t>(j)]);
      m.heard_rsrp_mw.push_back(milliwatts(rsrp[static_cast<std::size_t>(j)]));
      if (j != 3) m.others_mw[0] += m.heard_rsrp_mw.back();
    }
  }
  m.ue_noise_mw = 1e-9;
  m.site_noise_mw = 1e-12;
  m.bandwidth_hz = 1e6;
  m.resource_blocks = 5;
  m.demand_bps = 1e5;
  return m;
}

TEST(SharedNetwork, AUavAddedBesideOthersGetsTheirLoadsAndAddsItsRiseAtEachSiteItHears) {
  for (const int heard : {301, 150}) {
    const NetworkMap m = oneStateHearing(301, heard);
    ASSERT_EQ(m.serving[0], 3);
    // The others load sites 3 (its own) and 10, and interfere at every site.
    PricingInstant others;
    others.loaded_sites = {3, 10};
    others.load = {0.9, 0.7};
    others.need = {0.35, 0.2};
    for (int j = 0; j < 301; ++j) others.interference_mw.push_back(1e-12 * (1 + j % 5));
    const auto heardMw = [&](int site) {
      for (int i = 0; i < m.heard; ++i)
        if (m.heard_site[static_cast<std::size_t>(i)] == site)
          return m.heard_rsrp_mw[static_cast<std::size_t>(i)];
      return 0.0;
    };
    // By the formulas (shared_network.h), term by term.
    double interference = m.ue_noise_mw;
    for (int i = 0; i < m.heard; ++i)
      if (m.heard_site[static_cast<std::size_t>(i)] != 3)
        interference += m.ground_load * m.heard_rsrp_mw[static_cast<std::size_t>(i)];
    interference += (0.7 - m.ground_load) * heardMw(10);  // site 3 is its own
    const double sinr = heardMw(3) / interference;
    const double need = m.demand_bps / (m.bandwidth_hz * std::log2(1.0 + sinr));
    const bool outage = 0.35 + need > 1.0 - m.ground_load;
    const double share = outage ? need * (1.0 - m.ground_load) / (0.35 + need) : need;
    const double blocks = std::max(share * m.resource_blocks, 1.0);
    const double rb_dbm = std::min(m.ue_max_power_dbm - 10.0 * std::log10(blocks),
                                   m.p0_dbm + m.alpha * (0.0 - (-5.0)));
    double rise_db = 0.0;
    for (int i = 0; i < m.heard; ++i) {
      const int j = m.heard_site[static_cast<std::size_t>(i)];
      if (j == 3) continue;
      const double mw = share * milliwatts(rb_dbm) * m.heard_rsrp_mw[static_cast<std::size_t>(i)];
      rise_db += 10.0 * std::log10(1.0 + mw / (m.site_noise_mw + others.interference_mw[j]));
    }
    ASSERT_GT(rise_db, 3100.0) << heard;  // a product of 10^310 and more: past a double
    const AddedUav added = AddedUavs(m, others).at(0);
    EXPECT_EQ(added.outage, outage) << heard;
    EXPECT_NEAR(added.rise_db, rise_db, 1e-9 * rise_db) << heard;
  }
}

TEST(SharedNetwork, TheMeanInstantIsTheSiteBySiteMean) {
  const NetworkMap m = twoSites();  // ground load 0.5
  PricingInstant a, b;
  a.loaded_sites = {0};
  a.load = {0.9};
  a.need = {0.4};
  a.interference_mw = {1e-12, 3e-12};
  b.loaded_sites = {0, 1};
  b.load = {0.7, 0.6};
  b.need = {0.2, 0.1};
  b.interference_mw = {3e-12, 5e-12};
  const PricingInstant mean = meanInstant(m, {&a, &b});
  EXPECT_EQ(mean.loaded_sites, (std::vector<int>{0, 1}));
  EXPECT_NEAR(mean.load[0], 0.8, 1e-15);
  EXPECT_NEAR(mean.load[1], 0.55, 1e-15);  // at the ground load in a
  EXPECT_NEAR(mean.need[0], 0.3, 1e-15);
  EXPECT_NEAR(mean.need[1], 0.05, 1e-15);
  EXPECT_NEAR(mean.interference_mw[0], 2e-12, 1e-27);
  EXPECT_NEAR(mean.interference_mw[1], 4e-12, 1e-27);
  EXPECT_TRUE(meanInstant(m, {}).loaded_sites.empty());  // nobody: the ground load alone
}

// The instant by plain loops, one term at a time in the order the header's sums name
// them (UAVs in the order given, loaded sites in site order): what the blocked kernels of
// shared_network.cc, vectorised across UAVs and across sites, must give bit for bit.
struct PlainInstant {
  std::vector<double> load, interference_mw;
  std::vector<char> outage;
};
PlainInstant plainInstant(const NetworkMap& m, const std::vector<int>& states) {
  const std::size_t sites = static_cast<std::size_t>(m.sites), uavs = states.size();
  const auto rsrp = [&](std::size_t u, std::size_t j) {
    return m.heard_rsrp_mw[m.firstHeard(states[u]) + j];
  };
  std::vector<std::size_t> serving(uavs), loaded;
  for (std::size_t u = 0; u < uavs; ++u) {
    serving[u] = static_cast<std::size_t>(m.serving[static_cast<std::size_t>(states[u])]);
    loaded.push_back(serving[u]);
  }
  std::sort(loaded.begin(), loaded.end());
  loaded.erase(std::unique(loaded.begin(), loaded.end()), loaded.end());
  const auto sinrAt = [&](const std::vector<double>& load, std::size_t u) {
    double sum = m.ue_noise_mw + m.ground_load * m.others_mw[static_cast<std::size_t>(states[u])];
    for (const std::size_t j : loaded)
      sum += (load[j] - m.ground_load) * (j == serving[u] ? 0.0 : rsrp(u, j));
    return rsrp(u, serving[u]) / sum;
  };
  const auto needAt = [&](double sinr) {
    return m.demand_bps / (m.bandwidth_hz * std::log2(1.0 + sinr));
  };
  PlainInstant p;
  p.load.assign(sites, m.ground_load);
  for (int iteration = 0; iteration < 200; ++iteration) {
    std::vector<double> next(sites, m.ground_load);
    for (std::size_t u = 0; u < uavs; ++u) next[serving[u]] += needAt(sinrAt(p.load, u));
    double change = 0.0;
    for (const std::size_t j : loaded) {
      next[j] = std::min(1.0, next[j]);
      change = std::max(change, next[j] - p.load[j]);
    }
    p.load = next;
    if (change < 1e-12) break;
  }
  std::vector<double> need(uavs), site_need(sites, 0.0);
  for (std::size_t u = 0; u < uavs; ++u)
    site_need[serving[u]] += need[u] = needAt(sinrAt(p.load, u));
  p.interference_mw.assign(sites, 0.0);
  const double room = 1.0 - m.ground_load;
  for (std::size_t u = 0; u < uavs; ++u) {
    const double scale = site_need[serving[u]] > room ? room / site_need[serving[u]] : 1.0;
    p.outage.push_back(scale < 1.0 ? 1 : 0);
    const double share = need[u] * scale;
    const double path_loss_db =
        m.rs_power_dbm[serving[u]] - m.serving_rsrp_dbm[static_cast<std::size_t>(states[u])];
    const double rb_dbm =
        std::min(m.ue_max_power_dbm - 10.0 * std::log10(std::max(share * m.resource_blocks, 1.0)),
                 m.p0_dbm + m.alpha * path_loss_db);
    const double sent_mw = share * milliwatts(rb_dbm);
    for (std::size_t j = 0; j < sites; ++j)
      if (j != serving[u]) p.interference_mw[j] += sent_mw * rsrp(u, j) * (1.0 / m.rs_power_mw[j]);
  }
  return p;
}

TEST(SharedNetwork, ManyUavsAtManySitesAreThePlainSumsBitForBit) {
  // 37 sites (two blocks of 16 and 5 more), 60 states, 21 UAVs (a block and 5 more).
  std::mt19937 draw(3);
  std::uniform_real_distribution<double> dbm(-110.0, -60.0);
  std::vector<double> rsrp(37 * 60);
  for (double& r : rsrp) r = dbm(draw);
  NetworkMap m = NetworkMap::everySite(37, rsrp);
  m.others_mw.assign(60, 0.0);
  for (int state = 0; state < 60; ++state)
    for (int j = 0; j < 37; ++j)
      if (j != m.serving[static_cast<std::size_t>(state)])
        m.others_mw[static_cast<std::size_t>(state)] +=
            m.heard_rsrp_mw[m.firstHeard(state) + static_cast<std::size_t>(j)];
  m.ground_load = 0.3;
  m.ue_noise_mw = 1e-12;
  m.site_noise_mw = 1e-13;
  m.demand_bps = 3e5;
  std::uniform_int_distribution<int> state(0, 59);
  for (int draws = 0; draws < 20; ++draws) {
    std::vector<int> states(21);
    for (int& s : states) s = state(draw);
    const NetworkInstant n = shareNetwork(m, states);
    const PlainInstant p = plainInstant(m, states);
    ASSERT_EQ(n.site_load, p.load) << "draw " << draws;
    ASSERT_EQ(n.interference_mw, p.interference_mw) << "draw " << draws;
    ASSERT_EQ(n.outage, p.outage) << "draw " << draws;
    const NetworkInstant priced = shareNetwork(m, states, InstantParts::kForPricing);
    ASSERT_EQ(priced.interference_mw, p.interference_mw);
  }
}

}  // namespace
}  // namespace skyroute
