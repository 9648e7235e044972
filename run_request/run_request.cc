#include "run_request/run_request.h"

#include <functional>

#include "common/error.h"
#include "common/seeds.h"
#include "learner/algorithms.h"
#include "learner/training.h"

namespace skyroute {
namespace {

using NamesOf = std::function<std::vector<std::string>()>;
using SeedsOf = std::function<std::vector<std::uint64_t>(const Scenario&)>;

// The checks in the order a user meets them: the scenario's channel model, the
// algorithms and what they need, the seeds, then the memory of them all.
RunRequest checked(Scenario scenario, const NamesOf& names_of, const SeedsOf& seeds_of,
                   OtherLearners others = OtherLearners::kRefused) {
  RunRequest request;
  request.model = makeChannelModel(scenario);  // checks the model's parameters
  request.scenario = std::move(scenario);
  request.algorithms = names_of();
  checkLearners(request.algorithms, request.scenario, others);
  request.seeds = seeds_of(request.scenario);
  if (request.scenario.learning.federation.learners > 1 && request.scenario.parallel_envs > 1) {
    throw UsageError(
        "learning.federation.learners > 1 and parallel_envs > 1 together: a federation's "
        "learners fly one environment each (give one or the other)");
  }
  request.training_bytes = checkTrainingFits(request.scenario, request.learners());
  return request;
}

}  // namespace

std::vector<std::uint64_t> RunRequest::runSeeds() const {
  return federationSeeds(seeds, scenario.learning.federation.learners);
}

std::string RunRequest::memoryNote() const {
  return trainingMemoryNote(training_bytes, learners().size(), scenario.learning.episodes);
}

bool RunRequest::memoryWorthStating() const {
  return training_bytes >= kStatedTrainingBytes;
}

RunRequest requestRun(const RunAsked& asked) {
  Scenario scenario = loadScenario(asked.scenario);
  if (asked.parallel_envs > 0) scenario.parallel_envs = asked.parallel_envs;
  if (asked.learners > 0) scenario.learning.federation.learners = asked.learners;
  return checked(
      std::move(scenario), [&] { return parseNameList(asked.algorithms); },
      [&](const Scenario& s) { return asked.seeds.empty() ? s.seeds : parseSeedList(asked.seeds); },
      asked.learner_exe ? OtherLearners::kServedByLearnerExe : OtherLearners::kRefused);
}

RunRequest requestRun(Scenario scenario, std::vector<std::string> algorithms,
                      std::vector<std::uint64_t> seeds) {
  return checked(
      std::move(scenario), [&] { return std::move(algorithms); },
      [&](const Scenario&) { return std::move(seeds); });
}

}  // namespace skyroute
