// RSRQ and SINR of a serving site against every other site and thermal noise, from the
// sites' RSRP at one point (channel.interference: load, noise figure, subcarrier).
//
//   N      = -174 dBm/Hz + 10 log10(subcarrier) + NF        noise in one resource element
//   SINR   = P_s / (load * sum_{j != s} P_j + N)
//   RSRQ   = P_s / sum_j (2 + 10 load) P_j + 12 N)          (N_RB RSRP / RSSI over N_RB)
//
// P are linear RSRP (power per resource element). RSSI is measured in the OFDM symbols
// that carry reference signals: of the 12 subcarriers of a resource block, 2 carry
// reference signals (always sent) and 10 carry data (sent with probability `load`).
// One unloaded cell without noise gives RSRQ = -3 dB, a fully loaded one -10.8 dB.
#pragma once

#include <vector>

#include "common/scenario.h"

namespace skyroute {

// Linear power of a level in dBm (-inf gives 0).
double milliwatts(double dbm);

double sinrDb(const std::vector<double>& rsrp_dbm, int serving, const InterferenceSpec& spec);
// The same with each site at a load of its own (a fleet's shared network): the uniform
// load of `spec` in every entry of `load` gives sinrDb's bits.
double sinrDb(const double* rsrp_dbm, int sites, int serving, const double* load, double noise_mw);
double rsrqDb(const std::vector<double>& rsrp_dbm, int serving, const InterferenceSpec& spec);
// RSRQ's denominator in dB, the same for every site at a point: RSRQ_s = RSRP_s - it.
double rsrqDenominatorDb(const std::vector<double>& rsrp_dbm, const InterferenceSpec& spec);

// The strongest site (the lower index on a tie).
int strongestSite(const std::vector<double>& rsrp_dbm);
// The `count` strongest sites (a tie to the lower index: the first `count` of a stable
// sort by descending RSRP), in site order, into `sites` (its room reused).
void strongestSites(const std::vector<double>& rsrp_dbm, int count, std::vector<int>& sites);

}  // namespace skyroute
