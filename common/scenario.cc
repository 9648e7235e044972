#include "common/scenario.h"

#include <cmath>

#include "common/file_io.h"

namespace skyroute {

Scenario loadScenario(const std::string& path) {
  if (const auto why = unreadableDataFile(path, kMaxScenarioBytes))
    throw ConfigError({path, 0, 0}, "", "the scenario file " + *why);
  const std::optional<std::string> text = readFile(path);
  if (!text) throw ConfigError({path, 0, 0}, "", "cannot read the scenario file");
  return parseScenario(*text, path);
}

double InterferenceSpec::noisePerResourceElementDbm() const {
  return -174.0 + 10.0 * std::log10(subcarrier_khz * 1e3) + noise_figure_db;
}

const char* epsilonScheduleName(EpsilonSchedule schedule) {
  return nameOf(kEpsilonScheduleNames, schedule);
}

const char* stateEncodingName(StateEncoding encoding) {
  return nameOf(kStateEncodingNames, encoding);
}

}  // namespace skyroute

namespace skyroute {

MapProjection mapProjection(const Scenario& scenario, const std::string& needed_by) {
  if (!scenario.geo_origin) {
    throw InputError(scenario.source_file + ": " + needed_by +
                     " needs the scenario placed on the earth: add area.origin "
                     "{latitude_deg, longitude_deg} (its south-west corner)");
  }
  return MapProjection(*scenario.geo_origin, scenario.grid.cols() * scenario.grid.cellSize(),
                       scenario.grid.rows() * scenario.grid.cellSize());
}

}  // namespace skyroute
