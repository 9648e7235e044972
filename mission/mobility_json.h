// The mobility metrics (cellular_channel/mobility.h) as every mission export and
// `evaluate --json` write them: one list of keys, in one order.
#pragma once

#include <nlohmann/json.hpp>

#include "cellular_channel/mobility.h"

namespace skyroute {

inline void addMobilityJson(nlohmann::ordered_json& json, const MobilityMetrics& m) {
  json["handovers"] = m.handovers;
  json["handovers_per_km"] = m.handoversPerKm();
  json["ping_pongs"] = m.ping_pongs;
  json["handover_failures"] = m.handover_failures;
  json["radio_link_failures"] = m.radio_link_failures;
  json["interruption_s"] = m.interruption_s;
}

}  // namespace skyroute
