#include "cellular_channel/coverage_sampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cellular_channel/site_search.h"
#include "common/parallel.h"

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

  const SiteSearch search(scenario, model);
  std::vector<double> error_db(static_cast<std::size_t>(field.rows), 0.0);
  parallelBlocks(field.rows, [&](int begin, int end) {
    NearbyLinks near;
    for (int row = begin; row < end; ++row) {
      for (int col = 0; col < field.cols; ++col) {
        search.linksAt(field.at(col, row), 1, /*need_power=*/true, near);
        bool any_known = false;
        for (const LinkMeasurement& link : near.links) any_known = any_known || link.known;
        const int serving = strongestSite(near.rsrp_dbm);  // as in the radio map
        const std::size_t i = field.index(col, row);
        field.known[i] = any_known ? 1 : 0;
        field.rsrp[i] = static_cast<float>(near.rsrp_dbm[static_cast<std::size_t>(serving)]);
        field.rsrq[i] = static_cast<float>(near.links[static_cast<std::size_t>(serving)].rsrq_db);
        field.sinr[i] = static_cast<float>(sinrDb(near, serving, scenario.channel.interference));
        const std::size_t r = static_cast<std::size_t>(row);
        error_db[r] = std::max(error_db[r], errorBoundDb(near, scenario.channel.interference));
      }
    }
  });
  field.interference_error_db = *std::max_element(error_db.begin(), error_db.end());
  return field;
}

double coverageSpacing(const Scenario& scenario, double requested_m) {
  constexpr double kMaxCoverageSamples = 400000.0;
  if (requested_m > 0.0) return requested_m;
  const double width_m = scenario.grid.cols() * scenario.grid.cellSize();
  const double height_m = scenario.grid.rows() * scenario.grid.cellSize();
  return std::max(scenario.grid.cellSize() / 10.0,
                  std::sqrt(width_m * height_m / kMaxCoverageSamples));
}

}  // namespace skyroute
