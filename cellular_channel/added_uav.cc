// A UAV added beside the others' instant (shared_network.h's AddedUavs, addUav) and the
// mean of instants: what the interference-aware planner prices (planner/
// fleet_interference.h).
#include "cellular_channel/shared_network.h"

#include <cmath>

#include "cellular_channel/interference.h"
#include "cellular_channel/shared_network_terms.h"

namespace skyroute {

using network_terms::heardMw;
using network_terms::neededShare;
using network_terms::rbPowerDbm;
using network_terms::servingPathLossDb;

PricingInstant::PricingInstant(const NetworkInstant& n)
    : loaded_sites(n.loaded_sites), interference_mw(n.interference_mw) {
  for (const int site : loaded_sites) {
    load.push_back(n.site_load[static_cast<std::size_t>(site)]);
    need.push_back(n.uav_need[static_cast<std::size_t>(site)]);
  }
}

AddedUavs::AddedUavs(const NetworkMap& map, const PricingInstant& others)
    : map_(map),
      need_(static_cast<std::size_t>(map.sites), 0.0),
      uplink_weight_(static_cast<std::size_t>(map.sites)) {
  for (std::size_t i = 0; i < others.loaded_sites.size(); ++i) {
    const int site = others.loaded_sites[i];
    need_[static_cast<std::size_t>(site)] = others.need[i];
    const double above = others.load[i] - map.ground_load;
    if (above == 0.0) continue;  // adds nothing
    loaded_.push_back(site);
    above_.push_back(above);
  }
  for (std::size_t j = 0; j < uplink_weight_.size(); ++j)
    uplink_weight_[j] =
        1.0 / (map.rs_power_mw[j] * (map.site_noise_mw + others.interference_mw[j]));
  if (map.heard == map.sites) {
    dense_above_.assign(static_cast<std::size_t>(map.sites), 0.0);
    for (std::size_t k = 0; k < loaded_.size(); ++k)
      dense_above_[static_cast<std::size_t>(loaded_[k])] = above_[k];
  }
}

// N + g sum_{j != s} P_j + sum_{j loaded, j != s} (L_j - g) P_j at `state`; when the
// state hears every site, over the dense loads in four running sums, in two runs around
// the serving site.
double AddedUavs::interferenceAt(int state, int serving) const {
  const double base =
      map_.ue_noise_mw + map_.ground_load * map_.others_mw[static_cast<std::size_t>(state)];
  if (map_.heard != map_.sites) {
    double sum = base;
    for (std::size_t k = 0; k < loaded_.size(); ++k)
      if (loaded_[k] != serving) sum += above_[k] * heardMw(map_, state, loaded_[k]);
    return sum;
  }
  const double* row = map_.heard_rsrp_mw.data() + map_.firstHeard(state);
  const double* above = dense_above_.data();
  double sum[4] = {base, 0.0, 0.0, 0.0};
  const auto run = [&](int begin, int end) {
    int j = begin;
    for (; j + 4 <= end; j += 4)
      for (int lane = 0; lane < 4; ++lane) sum[lane] += above[j + lane] * row[j + lane];
    for (; j < end; ++j) sum[0] += above[j] * row[j];
  };
  run(0, serving);
  run(serving + 1, map_.sites);
  return (sum[0] + sum[1]) + (sum[2] + sum[3]);
}

namespace {

// A product of factors each below 2^50 (an uplink's rise at one site: at most 23 dBm over
// the thermal floor), in four running products kept in range by exact powers of two, and
// its 10 log10.
class LaneProduct {
 public:
  template <class Factor>
  void run(int begin, int end, Factor factor) {
    int i = begin, steps = 0;
    for (; i + 4 <= end; i += 4) {
      for (int lane = 0; lane < 4; ++lane) product_[lane] *= factor(i + lane);
      if (++steps % 8 == 0) rescale();  // at most 400 bits more since the last
    }
    for (; i < end; ++i) product_[0] *= factor(i);
    rescale();
  }
  double db() const {
    long long exponent = exponent_;
    double mantissa = 1.0;
    for (const double p : product_) {
      int e = 0;
      mantissa *= std::frexp(p, &e);
      exponent += e;
    }
    return 10.0 * (std::log10(mantissa) + static_cast<double>(exponent) * std::log10(2.0));
  }

 private:
  void rescale() {
    for (double& p : product_)
      if (p > 0x1p512) {
        p *= 0x1p-512;
        exponent_ += 512;
      }
  }
  double product_[4] = {1.0, 1.0, 1.0, 1.0};
  long long exponent_ = 0;  // of 2
};

}  // namespace

// 10 log10 prod_j (1 + sent P_uj / (P_RS,j (N_RB0 + I_j))) over the heard sites j but the
// serving one: the rises summed in dB.
double AddedUavs::riseDbAt(int state, int serving, double sent_mw) const {
  const std::size_t first = map_.firstHeard(state);
  const double* rsrp_mw = map_.heard_rsrp_mw.data() + first;
  const double* weight = uplink_weight_.data();
  LaneProduct product;
  if (map_.heard != map_.sites) {
    const int* sites = map_.heard_site.data() + first;
    product.run(0, map_.heard, [&](int i) {
      return sites[i] == serving ? 1.0 : 1.0 + sent_mw * rsrp_mw[i] * weight[sites[i]];
    });
    return product.db();
  }
  const auto factor = [&](int j) { return 1.0 + sent_mw * rsrp_mw[j] * weight[j]; };
  product.run(0, serving, factor);
  product.run(serving + 1, map_.sites, factor);
  return product.db();
}

AddedUav AddedUavs::at(int state) const {
  const int serving = map_.serving[static_cast<std::size_t>(state)];
  const double sinr = heardMw(map_, state, serving) / interferenceAt(state, serving);
  const double need = neededShare(map_, sinr);
  const double room = 1.0 - map_.ground_load;
  const double total = need_[static_cast<std::size_t>(serving)] + need;
  AddedUav added;
  added.outage = total > room;
  const double share = added.outage ? need * room / total : need;
  const double rb_dbm = rbPowerDbm(map_, share, servingPathLossDb(map_, state));
  added.rise_db = riseDbAt(state, serving, share * milliwatts(rb_dbm));
  return added;
}

AddedUav addUav(const NetworkMap& map, const NetworkInstant& others, int state) {
  return AddedUavs(map, PricingInstant(others)).at(state);
}

PricingInstant meanInstant(const NetworkMap& map,
                           const std::vector<const PricingInstant*>& instants) {
  const std::size_t sites = static_cast<std::size_t>(map.sites);
  PricingInstant mean;
  mean.interference_mw.assign(sites, 0.0);
  if (instants.empty()) return mean;
  // Sums of what the loaded sites add above the ground load and need, densely.
  std::vector<double> above(sites, 0.0), need(sites, 0.0);
  std::vector<char> loaded(sites, 0);
  for (const PricingInstant* i : instants) {
    for (std::size_t k = 0; k < i->loaded_sites.size(); ++k) {
      const std::size_t site = static_cast<std::size_t>(i->loaded_sites[k]);
      above[site] += i->load[k] - map.ground_load;
      need[site] += i->need[k];
    }
    for (std::size_t j = 0; j < sites; ++j) mean.interference_mw[j] += i->interference_mw[j];
    for (const int site : i->loaded_sites) loaded[static_cast<std::size_t>(site)] = 1;
  }
  for (std::size_t j = 0; j < sites; ++j)
    if (loaded[j]) mean.loaded_sites.push_back(static_cast<int>(j));
  const double count = static_cast<double>(instants.size());
  for (const int site : mean.loaded_sites) {
    const std::size_t j = static_cast<std::size_t>(site);
    mean.load.push_back(map.ground_load + above[j] / count);
    mean.need.push_back(need[j] / count);
  }
  for (double& mw : mean.interference_mw) mw /= count;
  return mean;
}

}  // namespace skyroute
