#include "transport/process_options.h"

#include "common/seeds.h"
#include "transport/topic_selection.h"

namespace skyroute {

RunSpec resolveRun(const ProcessOptions& options) {
  RunSpec spec;
  spec.scenario = loadScenario(options.scenario_file);
  spec.algorithms = parseNameList(options.algorithms);
  spec.seeds = options.seeds.empty() ? spec.scenario.seeds : parseSeedList(options.seeds);
  if (options.parallel_envs > 0) spec.scenario.parallel_envs = options.parallel_envs;
  if (options.learners > 0) spec.scenario.learning.federation.learners = options.learners;
  return spec;
}

std::string worldProcessName(int worlds, int index) {
  return worlds == 1 ? std::string("skyroute-world")
                     : "skyroute-world-" + std::to_string(index + 1);
}

std::string learnerProcessName(int index) {
  return "skyroute-learner-" + std::to_string(index + 1);
}

int ProcessOptions::lockstepReaders(const char* topic) const {
  return expect_recorder && recordsTopic(record_topics, record_exclude, topic) ? 2 : 1;
}

}  // namespace skyroute
