// A run as it happens on the DDS domain, gathered the way a run file would hold it:
// its scenario, radio-map model name and policies, until every policy has arrived or
// the run shuts down. Lets the renderer draw a live (or replayed) run when it ends.
#pragma once

#include <iosfwd>
#include <string>

#include "results/run_contents.h"

namespace skyroute {

struct LiveRunOptions {
  int domain = 0;
  std::string run_id;        // empty: the first run whose scenario appears
  double timeout_s = 600.0;  // longest wait for the run to appear and to end
  bool progress = false;     // a status line on `progress_out`
  std::string security_dir;  // DDS Security as the renderer role; empty: off
};

// Throws std::runtime_error when no run appears in time or the wait is interrupted.
RunContents collectLiveRun(const LiveRunOptions& options, std::ostream& progress_out);

}  // namespace skyroute
