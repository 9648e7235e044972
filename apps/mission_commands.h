// `skyroute export` (a route of a run as a flight plan, GeoJSON or KML) and `skyroute
// evaluate` (a mission made elsewhere flown through a scenario's coverage), over the
// mission library (mission/).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "apps/export_options.h"

namespace CLI {
class App;
}

namespace skyroute {

struct EvaluateOptions {
  std::string mission;
  std::string scenario;
  std::string out;  // evaluation.json and evaluation.png; none when empty
  bool json = false;
  std::optional<double> speed_mps;
  int width_px = 1600;
};

CLI::App* addExportCommand(CLI::App& app, ExportOptions& options);
CLI::App* addEvaluateCommand(CLI::App& app, EvaluateOptions& options);

// 0; 2 for bad input (no such run, algorithm or seed; a scenario not on the earth);
// 1 when a file cannot be written.
int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err);
// 0; 2 for a mission that cannot be read or flown here.
int runEvaluate(const EvaluateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
