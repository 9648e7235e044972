// The common end of every run, in process or distributed: Table II on the terminal,
// summary.json / curves.csv / paths.csv with --out, and the figures and table files with
// --figures (drawn as `skyroute render` draws the run file).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "results/run_contents.h"

namespace skyroute {

struct ReportOptions {
  std::string out;      // result files; empty: none
  std::string figures;  // figures and tables; empty: none
  bool quiet = false;
  std::vector<std::string> notes;  // lines printed after the table (where the run went)
};

// Returns the exit status (non-zero only when a figure could not be drawn).
int reportExperiment(const Scenario& scenario, const ChannelModel& model,
                     const Experiment& experiment, const std::vector<std::string>& algorithms,
                     const std::vector<std::uint64_t>& seeds, const ReportOptions& options,
                     std::ostream& out, std::ostream& err);

}  // namespace skyroute
