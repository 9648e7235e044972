// The coverage field: RSRP, RSRQ and SINR sampled on a regular raster over the whole map
// at the flight altitude, finer than the planning grid. The channel component computes
// it; the renderer draws it, so drawing never depends on a particular channel model.
#pragma once

#include <vector>

#include "common/geometry.h"

namespace skyroute {

struct CoverageField {
  int cols = 0;             // samples west to east
  int rows = 0;             // samples south to north
  double sample_m = 0.0;    // spacing; sample (i, j) is at ((i + 0.5) s, (j + 0.5) s)
  std::vector<float> rsrp;  // dBm, of the serving (strongest) site; row-major, row 0 south
  std::vector<float> rsrq;  // dB, of the serving site as the model gives it
  std::vector<float> sinr;  // dB, serving site against every other site and noise
  // 0 where no site's link is known (a measured map without data there): the values
  // hold the reporting floors and the figures show "no data".
  std::vector<unsigned char> known;
  std::vector<Disc> reliable_zone;
  // The most the far-site aggregate can have moved any sample's SINR or RSRQ (dB); 0
  // when every site's power was summed (channel.interference.exact_within_m unset).
  double interference_error_db = 0.0;

  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(col);
  }
  Point at(int col, int row) const { return {(col + 0.5) * sample_m, (row + 0.5) * sample_m}; }
};

}  // namespace skyroute
