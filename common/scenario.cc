#include "common/scenario.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace skyroute {

Scenario loadScenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError({path, 0, 0}, "", "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError({path, 0, 0}, "", "cannot read the scenario file");
  return parseScenario(text.str(), path);
}

double InterferenceSpec::noisePerResourceElementDbm() const {
  return -174.0 + 10.0 * std::log10(subcarrier_khz * 1e3) + noise_figure_db;
}

const char* epsilonScheduleName(EpsilonSchedule schedule) {
  switch (schedule) {
    case EpsilonSchedule::kConstant:
      return "constant";
    case EpsilonSchedule::kLinear:
      return "linear";
    case EpsilonSchedule::kExponential:
      return "exponential";
  }
  return "?";
}

const char* stateEncodingName(StateEncoding encoding) {
  return encoding == StateEncoding::kCell ? "cell" : "cell_heading";
}

}  // namespace skyroute
