// The deep learners' module, as the learner registry sees it. DQN and PPO run on
// libtorch, whose 290 shared libraries cost every process that links them about 0.6 s and
// 150 MB at start; so they are built as a module of their own (deep_learner/, installed
// as lib/libskyroute_deep.so) and opened only when --algo names one of them, as rosbag2
// opens a storage or compression plugin only when a bag names it. The module has one
// entry point, `skyroute_deep_module_v1` (C linkage), giving the table below; a module
// whose version differs from this build's is refused by name.
#pragma once

#include <memory>
#include <string>

#include "learner/learner.h"

namespace skyroute {

inline constexpr int kDeepModuleVersion = 2;  // 2: planned_bytes
inline constexpr const char* kDeepModuleEntry = "skyroute_deep_module_v1";
inline constexpr const char* kDeepModuleFile = "libskyroute_deep.so";

struct DeepModule {
  int version;  // kDeepModuleVersion of the build that made the module
  // Builds learner `name` ("dqn", "ppo"); nullptr for a name the module does not have.
  // Throws ConfigError for a bad learning.deep block.
  std::unique_ptr<Learner> (*make)(const std::string& name, const LearnerSetup& setup);
  // Checks the scenario's learning.deep block as `make` reads it; throws ConfigError.
  void (*check)(const Scenario& scenario);
  // The threads OpenBLAS runs products on once the module has pinned it to one (the
  // same-bits promise, docs/architecture.md "Randomness"); -1 without OpenBLAS.
  int (*blas_threads)();
  // What learner `name` will hold for the scenario (learner.h's memoryBytes), before it
  // is built: the run's memory estimate counts it, so a replay memory that does not fit
  // the machine is refused before anything is allocated.
  std::uint64_t (*planned_bytes)(const std::string& name, const Scenario& scenario,
                                 int world_states, int actions);
};

// The module, opened on first use (once per process; safe from any thread) from
// $SKYROUTE_DEEP_MODULE when set, else from lib/ beside the running program's bin/.
// Throws UsageError naming the module, where it was looked for and why it failed (not
// built without libtorch, not found, another version); `needed_by` says for what.
const DeepModule& deepModule(const std::string& needed_by);

}  // namespace skyroute
