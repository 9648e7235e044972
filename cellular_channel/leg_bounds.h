// Whether a straight leg is quiet, shown from the channel model's values at a few points
// of it instead of at every point where the links are taken. For a model whose RSRP from
// a site depends only on the horizontal distance to it and does not rise with it
// (ChannelModel::rsrpFallsWithDistance), and since the distance from a site is convex
// along a straight segment, over any piece [p, q] of the leg
//
//   RSRP_j(x) <= RSRP_j(the point of [p, q] nearest site j)
//   RSRP_j(x) >= min(RSRP_j(p), RSRP_j(q))
//
// for every x in it. So the leg is quiet in the sense of the sampled check
// (handover.cc's PathRadioView::quietFrom: the serving cell's least RSRP leads every other
// site's greatest by more than hysteresis plus offset, and its SINR is at least Qout at
// every point) when the serving cell's least bound leads every other site's greatest
// bound, and when on each piece of the leg (halved up to kMaxHalvings times where the
// whole does not show it)
//
//   SINR(x) >= min(RSRP_s(p), RSRP_s(q)) - 10 log10(N + load sum_{j != s} 10^(RSRP_j^max / 10))
//
// is at least Qout, each with a margin of 1e-6 dB that covers the rounding of the nearest
// points. A leg these bounds cannot show quiet is flown through the state machine
// (LegFlier::fly), which gives the same outcome for a quiet leg.
#pragma once

#include "cellular_channel/channel_model.h"
#include "common/mobility_spec.h"

namespace skyroute {

// `layer`: the scenario at the leg's altitude, its interference summed over every site
// (no far aggregate). False when the model does not fall with distance.
bool quietByBounds(const Scenario& layer, const ChannelModel& model, Point from, Point to,
                   int serving, const MobilitySpec& spec);

}  // namespace skyroute
