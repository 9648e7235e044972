// What `skyroute export` is asked for: one command for two kinds of format, a route of a
// run as a mission (mission_commands.h) or a whole run file (run_export_command.h); both
// read these options, so they live apart from either.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/run_result.h"
#include "mission/mission_document.h"

namespace skyroute {

struct ExportOptions {
  std::string source;         // RUN.db or a train --out folder
  std::string scenario_file;  // overrides the one an --out folder names
  std::string algorithm = kOptimalName;
  std::optional<std::uint64_t> seed;
  std::string format;
  bool all = false;
  std::string out;
  std::string end = "rtl";        // kMissionEndNames
  std::string autopilot = "px4";  // kAutopilotNames
  MissionOptions mission;         // end and autopilot set from the names above
  std::string topics;             // mcap / csv: comma-separated topics ("" = every one)
  std::string rows;               // csv: the sequence field that gives the rows
};

}  // namespace skyroute
