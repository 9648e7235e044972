// The C2 link along a flown path, and where it is out. The UAV flies straight legs
// between `vertices` (metres on the map) at the scenario's altitude and speed; each leg
// is sampled at equal steps of at most OutageSpec::sample_m, its ends included. At a
// sample the strongest site serves (the lower index on a tie), and the link is
//   RSRP  the serving site's, and
//   SINR  sinrDb (cellular_channel/interference.h) against every other site,
// and it is out where SINR < sinr_db, or RSRP < rsrp_dbm when that is given. Where two
// neighbouring samples differ, the change is located between them by bisection to 1 mm,
// so outage stretches are exact to a millimetre wherever the samples resolve them (an
// outage shorter than the sample step can fall between two samples and be missed).
//
// Outage metrics of the path (docs/metrics.md):
//   expected the mean outage probability along the path (cellular_channel/
//            outage_probability.h) for a model with shadowing or with channel.fading
//   share    the outage stretches' total length over the path's length, which at
//            constant speed is the share of flight time
//   count    the number of separate stretches
//   longest  the longest stretch in m, and in s at the scenario's speed: what an
//            operator compares with the autopilot's lost-link timeout
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "cellular_channel/channel_model.h"

namespace skyroute {

struct LinkSample {
  double flown_m = 0.0;  // distance from the first vertex along the path
  Point at;
  int serving_site = -1;
  double rsrp_dbm = 0.0;
  double sinr_db = 0.0;
  bool out = false;
  // P(out) with the model's shadowing and channel.fading taken as unknown around the
  // median link (cellular_channel/outage_probability.h).
  double outage_probability = 0.0;
};

struct OutageStretch {
  double from_m = 0.0, to_m = 0.0;  // flown distances
  double lengthM() const { return to_m - from_m; }
};

struct LinkProfile {
  std::vector<LinkSample> samples;
  std::vector<OutageStretch> outages;
  double length_m = 0.0;
  // The expected share of flight time in outage, the samples' outage_probability
  // averaged along the path (trapezoids); only for a model with shadowing or with
  // channel.fading, where it differs from the realised share.
  std::optional<double> expected_outage_share;

  double outageShare() const;
  double longestOutageM() const;
};

LinkProfile linkProfile(const Scenario& scenario, const ChannelModel& model,
                        const std::vector<Point>& vertices);

// A sample's outage_probability at p, at the scenario's altitude: what the radio map
// holds per cell centre for rewards.outage_per_s. Where the model has neither shadowing
// nor channel.fading it is 1 where the link is out and 0 where it is not.
double outageProbabilityAt(const Scenario& scenario, const ChannelModel& model, Point p);

// The same for a path of the grid (its cells' centres, take-off first).
LinkProfile linkProfile(const Scenario& scenario, const ChannelModel& model,
                        const std::vector<Cell>& path);

// The outage metrics of a path, as the tables show them.
struct OutageMetrics {
  double share = 0.0;  // of the flight time
  int count = 0;
  double longest_m = 0.0;
  double longest_s = 0.0;  // at the scenario's speed
  std::optional<double> expected_share;
};
OutageMetrics outageMetrics(const Scenario& scenario, const LinkProfile& profile);

// outageMetrics for many paths of one scenario, each distinct path measured once (seeds
// often share a greedy path). Keeps references: the scenario and model must outlive it.
class OutageCounter {
 public:
  OutageCounter(const Scenario& scenario, const ChannelModel& model)
      : scenario_(scenario), model_(model) {}
  const OutageMetrics& measure(const std::vector<Cell>& path);
  const OutageSpec& spec() const { return scenario_.metrics.outage; }

 private:
  const Scenario& scenario_;
  const ChannelModel& model_;
  std::map<std::vector<Cell>, OutageMetrics> measured_;
};

}  // namespace skyroute
