// Which sites a point on the map asks, so that a radio map of a million cells does not
// compute a link to every site from every cell. Sites are asked nearest first, ring by
// ring of a bucket grid (point_index.h), until nothing farther can change the answer:
//
//   - the serving site: no farther site can be the strongest, because the model's
//     rsrpCeilingDbm at the next ring's distance is below the strongest RSRP found;
//   - the k nearest: the k-th nearest distance found is below the next ring's distance;
//   - the interference sum (RSRQ of rsrqFromInterference models, SINR): all sites, or,
//     with channel.interference.exact_within_m, the sites in the rings that reach that far
//     one by one and the rest in aggregate per bucket, bracketed by the model's
//     rsrpFloorDbm and rsrpCeilingDbm over the bucket's nearest and farthest distance.
//
// The first two are exact: the same serving site and neighbours, bit for bit, as asking
// every site. The aggregate is an estimate, the middle of its bracket; the true sum lies
// in the bracket, so the error of RSRQ and SINR in dB is at most
//   10 log10((S + F_mid) / (S + F_low))
// with S the exactly summed part (noise included) and F the far part: `errorBoundDb`.
#pragma once

#include <optional>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/point_index.h"

namespace skyroute {

struct NearbyLinks {
  std::vector<LinkMeasurement> links;  // the sites asked, ascending site index
  std::vector<double> rsrp_dbm;        // their RSRP
  std::vector<char> summed;            // 1: this site's power is in the exact sum
  double far_mid_mw = 0.0;             // the aggregate of the sites not summed exactly
  double far_low_mw = 0.0;             // the lower end of its bracket
};

class SiteSearch {
 public:
  SiteSearch(const Scenario& scenario, const ChannelModel& model);

  // The links at `p` that decide its serving site, its `nearest` nearest sites and, when
  // `need_power`, its interference sum; RSRQ formed from them where the model asks.
  void linksAt(Point p, int nearest, bool need_power, NearbyLinks& out) const;

  // Whether far sites are summed in aggregate (exact_within_m set and the model bounds).
  bool aggregates() const { return exact_rings_.has_value(); }

 private:
  double ceilingAt(double distance_m) const;
  bool enough(Point p, int ring, int nearest, int min_ring, const NearbyLinks& out,
              double strongest) const;
  void addFarPower(Point p, NearbyLinks& out) const;

  const Scenario& scenario_;
  const ChannelModel& model_;
  double bucket_m_;
  PointIndex index_;
  std::vector<double> ceiling_table_;  // ceiling at k * ceiling_step_
  double ceiling_step_;
  std::optional<int> exact_rings_;  // rings summed one by one when aggregating
  // Per bucket of the index: the far sites' power bracket (mW).
  std::vector<double> far_low_mw_, far_high_mw_;
  int cols_ = 0, rows_ = 0;
};

// SINR of `serving` (a position in out.links) and RSRQ's denominator, with the far
// aggregate; and the bound in dB on what the aggregate can change in either.
double sinrDb(const NearbyLinks& near, int serving, const InterferenceSpec& spec);
double rsrqDenominatorDb(const NearbyLinks& near, const InterferenceSpec& spec);
double errorBoundDb(const NearbyLinks& near, const InterferenceSpec& spec);

}  // namespace skyroute
