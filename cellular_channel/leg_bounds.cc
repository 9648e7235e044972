#include "cellular_channel/leg_bounds.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cellular_channel/interference.h"

namespace skyroute {
namespace {

// Above the sampled check's own margin (1e-6 dB), so that a leg shown quiet here is quiet
// there; the nearest points' rounding moves an RSRP by far less.
constexpr double kBoundMarginDb = 2e-6;
// A piece is halved at most this often (8 pieces of a 250 m leg, 31 m each) before the
// leg is left to the sampled check.
constexpr int kMaxHalvings = 3;

Point nearestOnSegment(Point p, Point q, Point c) {
  const double dx = q.x - p.x, dy = q.y - p.y;
  const double length2 = dx * dx + dy * dy;
  if (length2 == 0.0) return p;
  const double t = std::clamp(((c.x - p.x) * dx + (c.y - p.y) * dy) / length2, 0.0, 1.0);
  return {p.x + dx * t, p.y + dy * t};
}

class LegBounds {
 public:
  LegBounds(const Scenario& layer, const ChannelModel& model, int serving)
      : layer_(layer), model_(model), serving_(serving) {}

  double rsrpAt(int site, Point p) const {
    return model_.link(layer_.sites, site, p, layer_.altitude_m).rsrp_dbm;
  }
  double greatestOn(int site, Point p, Point q) const {
    return rsrpAt(site,
                  nearestOnSegment(p, q, layer_.sites[static_cast<std::size_t>(site)].position));
  }

  // Every other site's greatest RSRP on the leg under the serving cell's least by more
  // than hysteresis plus offset.
  bool servingLeads(Point from, Point to, const A3Spec& a3) const {
    const double least = std::min(rsrpAt(serving_, from), rsrpAt(serving_, to));
    for (int j = 0; j < static_cast<int>(layer_.sites.size()); ++j) {
      if (j != serving_ &&
          greatestOn(j, from, to) - least >= a3.hysteresis_db + a3.offset_db - kBoundMarginDb)
        return false;
    }
    return true;
  }

  // The SINR's lower bound on [p, q] at least Qout, halving the piece where it is not;
  // `serving_p`, `serving_q`: the serving cell's RSRP at its ends.
  bool sinrHolds(Point p, Point q, double serving_p, double serving_q, double qout_db,
                 int halvings) const {
    const InterferenceSpec& spec = layer_.channel.interference;
    double interference_mw = milliwatts(spec.noisePerResourceElementDbm());
    for (int j = 0; j < static_cast<int>(layer_.sites.size()); ++j)
      if (j != serving_) interference_mw += spec.load * milliwatts(greatestOn(j, p, q));
    const double least_sinr = std::min(serving_p, serving_q) - 10.0 * std::log10(interference_mw);
    if (least_sinr >= qout_db + kBoundMarginDb) return true;
    if (halvings == kMaxHalvings) return false;
    const Point mid{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
    const double serving_mid = rsrpAt(serving_, mid);
    return sinrHolds(p, mid, serving_p, serving_mid, qout_db, halvings + 1) &&
           sinrHolds(mid, q, serving_mid, serving_q, qout_db, halvings + 1);
  }

 private:
  const Scenario& layer_;
  const ChannelModel& model_;
  const int serving_;
};

}  // namespace

bool quietByBounds(const Scenario& layer, const ChannelModel& model, Point from, Point to,
                   int serving, const MobilitySpec& spec) {
  if (!model.rsrpFallsWithDistance() || serving < 0 ||
      serving >= static_cast<int>(layer.sites.size()))
    return false;
  const LegBounds bounds(layer, model, serving);
  if (!bounds.servingLeads(from, to, spec.a3At(layer.altitude_m))) return false;
  return bounds.sinrHolds(from, to, bounds.rsrpAt(serving, from), bounds.rsrpAt(serving, to),
                          spec.qout_db, 0);
}

}  // namespace skyroute
