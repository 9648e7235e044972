// Samples a channel model over the whole map for pictures and coverage statistics, and
// forms SINR from the links of every site (the interference of channel.interference).
#pragma once

#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/coverage_field.h"

namespace skyroute {

// SINR in dB of site `serving` given every site's RSRP (dBm) at one point: its power
// over `load` times the sum of the others' plus the noise of one resource element.
double sinrDb(const std::vector<double>& rsrp_dbm, int serving, const InterferenceSpec& spec);

// The field at `sample_m` spacing (the last row and column may reach past the map's
// edge by less than one sample). Throws std::invalid_argument for sample_m <= 0.
CoverageField sampleCoverage(const Scenario& scenario, const ChannelModel& model, double sample_m);

}  // namespace skyroute
