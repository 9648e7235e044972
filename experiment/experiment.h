// An experiment: every requested algorithm trained with every seed on one scenario, in
// this process, spread over worker threads. Each run is independent and seeded, so
// the results do not depend on the number of threads or their timing.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "results/run_contents.h"

namespace skyroute {

struct ExperimentOptions {
  std::vector<std::string> algorithms;  // learner names and/or "optimal"
  std::vector<std::uint64_t> seeds;
  int jobs = 1;           // worker threads
  bool progress = false;  // live progress line (for a terminal)
};

// The engine of InProcessRun (experiment/in_process_run.h), whose RunRequest has checked
// the algorithms, seeds and memory; throws what a learner throws.
Experiment runExperiment(const Scenario& scenario, const RadioMap& radio,
                         const std::string& channel_model, const ExperimentOptions& options,
                         std::ostream& progress_out);

}  // namespace skyroute
