#include "cellular_channel/coverage_sampler.h"

#include <cmath>
#include <stdexcept>

namespace skyroute {

CoverageField sampleCoverage(const Scenario& scenario, const ChannelModel& model, double sample_m) {
  if (!(sample_m > 0.0)) throw std::invalid_argument("coverage sample spacing must be positive");
  CoverageField field;
  field.sample_m = sample_m;
  const double width_m = scenario.grid.cols() * scenario.grid.cellSize();
  const double height_m = scenario.grid.rows() * scenario.grid.cellSize();
  field.cols = static_cast<int>(std::ceil(width_m / sample_m));
  field.rows = static_cast<int>(std::ceil(height_m / sample_m));
  const std::size_t count = static_cast<std::size_t>(field.cols) * field.rows;
  field.rsrp.resize(count);
  field.rsrq.resize(count);
  field.sinr.resize(count);
  field.known.resize(count);
  field.reliable_zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);

  std::vector<LinkMeasurement> links;
  std::vector<double> rsrp;
  for (int row = 0; row < field.rows; ++row) {
    for (int col = 0; col < field.cols; ++col) {
      linksAt(scenario, model, field.at(col, row), links, rsrp);
      bool any_known = false;
      for (const LinkMeasurement& link : links) any_known = any_known || link.known;
      const int serving = strongestSite(rsrp);  // as in the radio map
      const std::size_t i = field.index(col, row);
      field.known[i] = any_known ? 1 : 0;
      field.rsrp[i] = static_cast<float>(rsrp[static_cast<std::size_t>(serving)]);
      field.rsrq[i] = static_cast<float>(links[static_cast<std::size_t>(serving)].rsrq_db);
      field.sinr[i] = static_cast<float>(sinrDb(rsrp, serving, scenario.channel.interference));
    }
  }
  return field;
}

}  // namespace skyroute
