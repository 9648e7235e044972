#include "results/run_accumulator.h"

#include "common/seeds.h"

namespace skyroute {

RunAccumulator::RunAccumulator(Options options) : options_(std::move(options)) {}

bool RunAccumulator::ours(const std::string& run_id) const {
  return options_.any_run || run_id == options_.run_id;
}

void RunAccumulator::announce(const RunAnnouncement& a) {
  if (announced_ || (!options_.any_run && !options_.run_id.empty() && a.run_id != options_.run_id))
    return;
  if (!options_.any_run) options_.run_id = a.run_id;
  if (options_.scenario_from_announcement) run_.scenario = parseScenario(a.yaml, a.source_file);
  run_.algorithms = parseNameList(a.algorithms);
  run_.seeds = a.seeds;
  run_.parallel_envs = a.parallel_envs;
  announced_ = true;
  for (auto& [run_id, early] : early_)
    if (ours(run_id)) run_.addPolicy(std::move(early));
  early_.clear();
}

void RunAccumulator::radioMap(const std::string& run_id, const std::string& model,
                              bool answers_from_map) {
  if (!ours(run_id)) return;
  run_.channel_model = model;
  run_.links_from_map = answers_from_map;
}

void RunAccumulator::policy(const std::string& run_id, RunResult policy) {
  if (!options_.any_run && options_.run_id.empty()) {
    early_.emplace_back(run_id, std::move(policy));  // the run is not named yet
  } else if (ours(run_id)) {
    run_.addPolicy(std::move(policy));
  }
}

RunContents RunAccumulator::finish() {
  if (run_.scenario && run_.parallel_envs > 0) run_.scenario->parallel_envs = run_.parallel_envs;
  return std::move(run_);
}

}  // namespace skyroute
