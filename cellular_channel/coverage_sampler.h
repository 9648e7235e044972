// Samples a channel model over the whole map for pictures and coverage statistics, and
// forms SINR from the links of every site (the interference of channel.interference).
#pragma once

#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/interference.h"
#include "common/coverage_field.h"

namespace skyroute {

// The field at `sample_m` spacing (the last row and column may reach past the map's
// edge by less than one sample). Throws std::invalid_argument for sample_m <= 0.
CoverageField sampleCoverage(const Scenario& scenario, const ChannelModel& model, double sample_m);

// The coverage raster's spacing for a figure: `requested_m`, or a tenth of a cell with at
// most 400k samples over the map when 0.
double coverageSpacing(const Scenario& scenario, double requested_m);

}  // namespace skyroute
