#include "cellular_channel/link_profile.h"

#include <algorithm>
#include <cmath>

#include "cellular_channel/interference.h"
#include "cellular_channel/outage_probability.h"

namespace skyroute {
namespace {

constexpr double kLocateM = 1e-3;  // bisection stops when the bracket is this short

class LinkProbe {
 public:
  LinkProbe(const Scenario& scenario, const ChannelModel& model)
      : scenario_(scenario), model_(model), spec_(scenario.metrics.outage) {}

  // The sample at p; `expected` adds its outage probability (the bisection needs none).
  LinkSample at(Point p, double flown_m, bool expected = true) {
    linksAt(scenario_, model_, p, links_, rsrp_);
    LinkSample s;
    s.flown_m = flown_m;
    s.at = p;
    if (rsrp_.empty()) {
      s.out = true;  // no site: no link
      s.rsrp_dbm = s.sinr_db = -INFINITY;
      s.outage_probability = 1.0;
      return s;
    }
    s.serving_site = strongestSite(rsrp_);
    s.rsrp_dbm = rsrp_[static_cast<std::size_t>(s.serving_site)];
    s.sinr_db = sinrDb(rsrp_, s.serving_site, scenario_.channel.interference);
    s.out = s.sinr_db < spec_.sinr_db || (spec_.rsrp_dbm && s.rsrp_dbm < *spec_.rsrp_dbm);
    if (expected) s.outage_probability = expectedOutage(p);
    return s;
  }

  // True once a sample met shadowing, or when fading is on: the expectation differs
  // from the realised outage.
  bool uncertain() const { return uncertain_ || scenario_.channel.fading.has_value(); }

  // P(out) at p around the median links (rsrp_ holds p's realised ones).
  double expectedOutage(Point p) {
    median_ = rsrp_;
    sigma_.resize(rsrp_.size());
    for (std::size_t j = 0; j < rsrp_.size(); ++j) {
      const auto shadow =
          model_.shadowing(scenario_.sites, static_cast<int>(j), p, scenario_.altitude_m);
      median_[j] += shadow.realised_db;
      sigma_[j] = shadow.sigma_db;
    }
    const int serving = strongestSite(median_);
    const Site& site = scenario_.sites[static_cast<std::size_t>(serving)];
    const double los =
        model_.budget(site, distance(p, site.position), scenario_.altitude_m).los_probability;
    MedianLink link;
    link.sinr_db = sinrDb(median_, serving, scenario_.channel.interference);
    link.rsrp_dbm = median_[static_cast<std::size_t>(serving)];
    link.shadowing_sigma_db = sigma_[static_cast<std::size_t>(serving)];
    link.los_probability = std::isnan(los) ? 1.0 : los;  // no LoS notion: line of sight
    uncertain_ = uncertain_ || link.shadowing_sigma_db > 0.0;
    return outageProbability(link, spec_, scenario_.channel.fading);
  }

  // The flown distance where the state changes between samples a and b of one leg.
  double locateChange(const LinkSample& a, const LinkSample& b) {
    double lo = 0.0, hi = 1.0;  // along a -> b; the state of a at lo, of b at hi
    while ((hi - lo) * (b.flown_m - a.flown_m) > kLocateM) {
      const double mid = 0.5 * (lo + hi);
      const Point p{a.at.x + (b.at.x - a.at.x) * mid, a.at.y + (b.at.y - a.at.y) * mid};
      (at(p, 0.0, /*expected=*/false).out == a.out ? lo : hi) = mid;
    }
    return a.flown_m + 0.5 * (lo + hi) * (b.flown_m - a.flown_m);
  }

 private:
  const Scenario& scenario_;
  const ChannelModel& model_;
  const OutageSpec& spec_;
  std::vector<LinkMeasurement> links_;
  std::vector<double> rsrp_, median_, sigma_;  // reused from sample to sample
  bool uncertain_ = false;
};

}  // namespace

double LinkProfile::outageShare() const {
  double out_m = 0.0;
  for (const OutageStretch& o : outages) out_m += o.lengthM();
  return length_m > 0.0 ? out_m / length_m : 0.0;
}

double LinkProfile::longestOutageM() const {
  double longest = 0.0;
  for (const OutageStretch& o : outages) longest = std::max(longest, o.lengthM());
  return longest;
}

double outageProbabilityAt(const Scenario& scenario, const ChannelModel& model, Point p) {
  LinkProbe probe(scenario, model);
  return probe.at(p, 0.0).outage_probability;
}

LinkProfile linkProfile(const Scenario& scenario, const ChannelModel& model,
                        const std::vector<Point>& vertices) {
  LinkProfile profile;
  if (vertices.empty()) return profile;
  LinkProbe probe(scenario, model);
  profile.samples.push_back(probe.at(vertices.front(), 0.0));
  double out_since_m = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Point a = vertices[i - 1], b = vertices[i];
    const double leg_m = distance(a, b);
    if (leg_m == 0.0) continue;
    const int steps = static_cast<int>(std::ceil(leg_m / scenario.metrics.outage.sample_m));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const LinkSample s =
          probe.at({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}, profile.length_m + leg_m * t);
      const LinkSample& last = profile.samples.back();
      if (s.out != last.out) {
        const double change_m = probe.locateChange(last, s);
        if (s.out) out_since_m = change_m;
        if (!s.out) profile.outages.push_back({out_since_m, change_m});
      }
      profile.samples.push_back(s);
    }
    profile.length_m += leg_m;
  }
  if (profile.samples.back().out) profile.outages.push_back({out_since_m, profile.length_m});
  if (probe.uncertain()) {
    double expected = 0.0;
    const auto& samples = profile.samples;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      expected += 0.5 * (samples[i - 1].outage_probability + samples[i].outage_probability) *
                  (samples[i].flown_m - samples[i - 1].flown_m);
    }
    profile.expected_outage_share =
        profile.length_m > 0.0 ? expected / profile.length_m : samples.front().outage_probability;
  }
  return profile;
}

LinkProfile linkProfile(const Scenario& scenario, const ChannelModel& model,
                        const std::vector<Cell>& path) {
  std::vector<Point> vertices;
  for (Cell c : path) vertices.push_back(scenario.grid.center(c));
  return linkProfile(scenario, model, vertices);
}

OutageMetrics outageMetrics(const Scenario& scenario, const LinkProfile& profile) {
  OutageMetrics m;
  m.share = profile.outageShare();
  m.count = static_cast<int>(profile.outages.size());
  m.longest_m = profile.longestOutageM();
  m.longest_s = m.longest_m / scenario.speed_mps;
  m.expected_share = profile.expected_outage_share;
  return m;
}

const OutageMetrics& OutageCounter::measure(const std::vector<Cell>& path) {
  const auto it = measured_.find(path);
  if (it != measured_.end()) return it->second;
  return measured_.emplace(path, outageMetrics(scenario_, linkProfile(scenario_, model_, path)))
      .first->second;
}

}  // namespace skyroute
