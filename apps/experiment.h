// An experiment: every requested algorithm trained with every seed on one scenario, in
// this process, spread over worker threads. Each run is independent and seeded, so
// the results do not depend on the number of threads or their timing.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "learner/training.h"

namespace skyroute {

struct ExperimentOptions {
  std::vector<std::string> algorithms;  // learner names and/or "optimal"
  std::vector<std::uint64_t> seeds;
  int jobs = 1;           // worker threads
  bool progress = false;  // live progress line (for a terminal)
};

struct Experiment {
  std::string channel_model;
  std::vector<RunResult> runs;  // algorithm-major, seeds in the order given
  RunResult optimum;            // the exact optimum, always computed
  double seconds = 0.0;
  long long episodes = 0;
  long long learner_steps = 0;
};

// Throws UsageError for an unknown algorithm.
Experiment runExperiment(const Scenario& scenario, const RadioMap& radio,
                         const std::string& channel_model, const ExperimentOptions& options,
                         std::ostream& progress_out);

// The learners' runs, keyed by (algorithm, seed), and the optimum of a distributed run.
using PolicyMap = std::map<std::pair<std::string, std::uint64_t>, RunResult>;

// An experiment from the policies a distributed run published: runs in the order of
// `algorithms` and `seeds`, the optimum repeated for every seed where asked for.
// Throws std::out_of_range if a learner's policy is missing.
Experiment experimentFromPolicies(const std::vector<std::string>& algorithms,
                                  const std::vector<std::uint64_t>& seeds,
                                  const PolicyMap& policies, const RunResult& optimum,
                                  const std::string& channel_model);

// The --algo names accepted.
std::vector<std::string> algorithmNames();
// Throws UsageError naming the first unknown one and listing the known.
void checkAlgorithmNames(const std::vector<std::string>& names);

}  // namespace skyroute
