// The altitude profile of the paths over altitude layers (flight.altitudes_m): height
// above the take-off against the distance flown over the ground, one line per path in
// its map colour, climbs and descents as vertical steps. Drawn under the paths map when
// the scenario has more than one layer.
#pragma once

#include <opencv2/core.hpp>

#include "viz_render/render_input.h"

namespace skyroute {

// The profile of `input.paths` as an image `options.width_px` wide.
cv::Mat drawAltitudeProfile(const RenderInput& input, const RenderOptions& options);

// The profile's points of one path: (distance flown over the ground in m, altitude in m),
// one per cell of `cells`.
std::vector<std::pair<double, double>> altitudeProfile(const Scenario& scenario,
                                                       const std::vector<Cell>& cells);

}  // namespace skyroute
