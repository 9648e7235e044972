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
// leg is left to the state machine.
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
  // Every site's greatest RSRP on [p, q] (the serving cell's too, unused).
  std::vector<double> greatestOn(Point p, Point q) const {
    std::vector<double> greatest(layer_.sites.size());
    for (std::size_t j = 0; j < greatest.size(); ++j)
      greatest[j] = rsrpAt(static_cast<int>(j), nearestOnSegment(p, q, layer_.sites[j].position));
    return greatest;
  }

  // Every other site's greatest RSRP under the serving cell's least by more than
  // hysteresis plus offset.
  bool servingLeads(const std::vector<double>& greatest, double least, const A3Spec& a3) const {
    for (int j = 0; j < static_cast<int>(greatest.size()); ++j) {
      if (j != serving_ && greatest[static_cast<std::size_t>(j)] - least >=
                               a3.hysteresis_db + a3.offset_db - kBoundMarginDb)
        return false;
    }
    return true;
  }

  // The SINR's lower bound on [p, q] at least Qout, halving the piece where it is not;
  // `serving_p`, `serving_q`: the serving cell's RSRP at its ends; `greatest`: every
  // site's greatest RSRP on the piece (greatestOn).
  bool sinrHolds(Point p, Point q, double serving_p, double serving_q,
                 const std::vector<double>& greatest, double qout_db, int halvings) const {
    const InterferenceSpec& spec = layer_.channel.interference;
    double interference_mw = milliwatts(spec.noisePerResourceElementDbm());
    for (int j = 0; j < static_cast<int>(greatest.size()); ++j)
      if (j != serving_)
        interference_mw += spec.load * milliwatts(greatest[static_cast<std::size_t>(j)]);
    const double least_sinr = std::min(serving_p, serving_q) - 10.0 * std::log10(interference_mw);
    if (least_sinr >= qout_db + kBoundMarginDb) return true;
    if (halvings == kMaxHalvings) return false;
    const Point mid{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)};
    const double serving_mid = rsrpAt(serving_, mid);
    return sinrHolds(p, mid, serving_p, serving_mid, greatestOn(p, mid), qout_db, halvings + 1) &&
           sinrHolds(mid, q, serving_mid, serving_q, greatestOn(mid, q), qout_db, halvings + 1);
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
  // The whole leg's greatest and the serving cell's ends, taken once for both checks.
  const std::vector<double> greatest = bounds.greatestOn(from, to);
  const double serving_from = bounds.rsrpAt(serving, from), serving_to = bounds.rsrpAt(serving, to);
  if (!bounds.servingLeads(greatest, std::min(serving_from, serving_to),
                           spec.a3At(layer.altitude_m)))
    return false;
  return bounds.sinrHolds(from, to, serving_from, serving_to, greatest, spec.qout_db, 0);
}

}  // namespace skyroute
