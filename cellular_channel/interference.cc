#include "cellular_channel/interference.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace skyroute {

double milliwatts(double dbm) {
  return std::pow(10.0, dbm / 10.0);
}

double sinrDb(const std::vector<double>& rsrp_dbm, int serving, const InterferenceSpec& spec) {
  double interference_mw = milliwatts(spec.noisePerResourceElementDbm());
  for (std::size_t s = 0; s < rsrp_dbm.size(); ++s) {
    if (static_cast<int>(s) != serving) interference_mw += spec.load * milliwatts(rsrp_dbm[s]);
  }
  return rsrp_dbm[static_cast<std::size_t>(serving)] - 10.0 * std::log10(interference_mw);
}

double sinrDb(const double* rsrp_dbm, int sites, int serving, const double* load, double noise_mw) {
  double interference_mw = noise_mw;
  for (int s = 0; s < sites; ++s) {
    if (s != serving) interference_mw += load[s] * milliwatts(rsrp_dbm[s]);
  }
  return rsrp_dbm[serving] - 10.0 * std::log10(interference_mw);
}

double rsrqDenominatorDb(const std::vector<double>& rsrp_dbm, const InterferenceSpec& spec) {
  double rssi_mw = 12.0 * milliwatts(spec.noisePerResourceElementDbm());
  for (const double p : rsrp_dbm) rssi_mw += (2.0 + 10.0 * spec.load) * milliwatts(p);
  return 10.0 * std::log10(rssi_mw);
}

double rsrqDb(const std::vector<double>& rsrp_dbm, int serving, const InterferenceSpec& spec) {
  return rsrp_dbm[static_cast<std::size_t>(serving)] - rsrqDenominatorDb(rsrp_dbm, spec);
}

int strongestSite(const std::vector<double>& rsrp_dbm) {
  int best = 0;
  for (std::size_t s = 1; s < rsrp_dbm.size(); ++s) {
    if (rsrp_dbm[s] > rsrp_dbm[static_cast<std::size_t>(best)]) best = static_cast<int>(s);
  }
  return best;
}

void strongestSites(const std::vector<double>& rsrp_dbm, int count, std::vector<int>& sites) {
  sites.resize(rsrp_dbm.size());
  std::iota(sites.begin(), sites.end(), 0);
  // A total order, so the set is the stable sort's, picked in linear time (a full sort of
  // 1,300 sites per cell was a third of a 640,000-cell network map).
  const auto stronger = [&](int a, int b) {
    const double ra = rsrp_dbm[static_cast<std::size_t>(a)];
    const double rb = rsrp_dbm[static_cast<std::size_t>(b)];
    return ra > rb || (ra == rb && a < b);
  };
  std::nth_element(sites.begin(), sites.begin() + count, sites.end(), stronger);
  sites.resize(static_cast<std::size_t>(count));
  std::sort(sites.begin(), sites.end());
}

}  // namespace skyroute
