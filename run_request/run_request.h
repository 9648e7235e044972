// What a run is asked for, loaded and checked once before anything starts, so that the
// in-process run (experiment/in_process_run.h), the distributed one (launcher/launch.h)
// and every point of a sweep take the same thing: the scenario (with --parallel-envs and
// --learners applied), its channel model, the algorithms and the seeds, and the memory
// the run will hold. Each check throws before any work: ConfigError for the scenario or
// a model's or learner's block, UsageError for names, the deep learners' module or memory.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "common/lockstep.h"
#include "common/scenario.h"

namespace skyroute {

// A run as a command line gives it.
struct RunAsked {
  std::string scenario;    // path of the scenario YAML
  std::string algorithms;  // comma-separated names
  std::string seeds;       // empty: the scenario's
  int parallel_envs = 0;   // 0: the scenario's
  // launch --learner-exe: names beyond the algorithm table are learners that process
  // serves (it refuses those it does not).
  bool learner_exe = false;
  int learners = 0;  // --learners: a federation's learners; 0: the scenario's
};

struct RunRequest {
  Scenario scenario;
  std::shared_ptr<const ChannelModel> model;  // made from the scenario (parameters checked)
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;  // as asked
  std::uint64_t training_bytes = 0;  // learner/training.h's trainingBytes, checked to fit

  // Every learner's seed: the seeds as asked, or with learning.federation each seed's K
  // learners' in a row (common/seeds.h); what the results list.
  std::vector<std::uint64_t> runSeeds() const;
  // The learner runs, algorithm-major, seeds as runSeeds (the optimum is none).
  std::vector<LearnerSlot> learners() const { return learnerSlots(algorithms, runSeeds()); }
  // "about 1.9 MB for 4 learner runs of 200 episodes (...)".
  std::string memoryNote() const;
  // Whether the memory is worth saying even without a progress display.
  bool memoryWorthStating() const;
};

RunRequest requestRun(const RunAsked& asked);
// The same for a scenario already loaded (a sweep's point).
RunRequest requestRun(Scenario scenario, std::vector<std::string> algorithms,
                      std::vector<std::uint64_t> seeds);

}  // namespace skyroute
