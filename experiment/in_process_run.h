// A run in this process, the twin of launcher/launch.h's distributed one: it takes the
// same RunRequest (run_request/run_request.h), builds the radio map from the request's
// channel model and runs every (algorithm, seed) over worker threads (runExperiment).
// Neither the thread count nor their timing changes a bit of the result.
#pragma once

#include <iosfwd>

#include "results/run_contents.h"
#include "run_request/run_request.h"

namespace skyroute {

struct InProcessSettings {
  int jobs = 1;           // worker threads
  bool progress = false;  // a live progress line (for a terminal)
};

class InProcessRun {
 public:
  InProcessRun(RunRequest request, InProcessSettings settings);

  // The placement notes (with `progress`) and the memory the run will hold (with
  // `progress`, or when it is large), before anything runs.
  void announce(std::ostream& out, bool progress) const;
  Experiment run(std::ostream& progress_out) const;

  const RunRequest& request() const { return request_; }

 private:
  RunRequest request_;
  InProcessSettings settings_;
};

}  // namespace skyroute
