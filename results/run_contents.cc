#include "results/run_contents.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace skyroute {

namespace {

// The runs of `algorithms` x `seeds` in that order, the optimum repeated per seed. A
// missing learner policy throws std::out_of_range when `strict`, else is left out;
// `present` receives the algorithms with at least one run.
Experiment collect(const std::vector<std::string>& algorithms,
                   const std::vector<std::uint64_t>& seeds, const PolicyMap& policies,
                   const RunResult& optimum, bool strict, std::vector<std::string>* present) {
  Experiment experiment;
  experiment.optimum = optimum;
  for (const auto& algorithm : algorithms) {
    bool any = false;
    for (std::uint64_t seed : seeds) {
      if (algorithm == kOptimalName) {
        experiment.runs.push_back(optimum);
        experiment.runs.back().seed = seed;
      } else if (const auto it = policies.find({algorithm, seed}); it != policies.end()) {
        experiment.runs.push_back(it->second);
        experiment.episodes += static_cast<long long>(it->second.curve.size());
      } else if (strict) {
        throw std::out_of_range("no policy of " + algorithm + " seed " + std::to_string(seed));
      } else {
        continue;
      }
      any = true;
    }
    if (any && present) present->push_back(algorithm);
  }
  for (const RunResult& run : experiment.runs)
    for (const EpisodeRecord& e : run.curve) experiment.learner_steps += e.steps;
  return experiment;
}

}  // namespace

Experiment experimentFromPolicies(const std::vector<std::string>& algorithms,
                                  const std::vector<std::uint64_t>& seeds,
                                  const PolicyMap& policies, const RunResult& optimum,
                                  const std::string& channel_model) {
  Experiment experiment = collect(algorithms, seeds, policies, optimum, true, nullptr);
  experiment.channel_model = channel_model;
  return experiment;
}

Experiment RunContents::availableExperiment(std::vector<std::string>& present) const {
  Experiment experiment = collect(algorithms, seeds, policies, *optimum, false, &present);
  experiment.channel_model = channel_model;
  return experiment;
}

void RunContents::addPolicy(RunResult policy) {
  if (policy.algorithm == kOptimalName) {
    optimum = std::move(policy);
  } else {
    const auto key = std::make_pair(policy.algorithm, policy.seed);
    policies[key] = std::move(policy);
  }
}

std::optional<Experiment> RunContents::experiment() const {
  if (!optimum || algorithms.empty()) return std::nullopt;
  try {
    return experimentFromPolicies(algorithms, seeds, policies, *optimum, channel_model);
  } catch (const std::out_of_range&) {
    return std::nullopt;  // a learner's policy is missing
  }
}

std::size_t RunContents::expectedLearnerPolicies() const {
  std::size_t learners = 0;
  for (const std::string& a : algorithms) learners += a != kOptimalName ? 1 : 0;
  return learners * seeds.size();
}

bool RunContents::wantsOptimum() const {
  return std::find(algorithms.begin(), algorithms.end(), kOptimalName) != algorithms.end();
}

RunContents runContentsOf(const Scenario& scenario, const Experiment& experiment,
                          const std::vector<std::string>& algorithms,
                          const std::vector<std::uint64_t>& seeds) {
  RunContents run;
  run.path = "the run";
  run.complete = true;
  run.scenario = scenario;
  run.algorithms = algorithms;
  run.seeds = seeds;
  run.channel_model = experiment.channel_model;
  run.optimum = experiment.optimum;
  for (const RunResult& r : experiment.runs) {
    if (r.algorithm != kOptimalName) run.policies[{r.algorithm, r.seed}] = r;
  }
  return run;
}

const RunResult* mostSharedPath(const std::vector<const RunResult*>& runs, int& sharing) {
  std::map<std::vector<Cell>, int> counts;
  for (const RunResult* r : runs) ++counts[r->greedy.path];
  const RunResult* best = runs.front();
  for (const RunResult* r : runs) {
    if (counts[r->greedy.path] > counts[best->greedy.path]) best = r;
  }
  sharing = counts[best->greedy.path];
  return best;
}

}  // namespace skyroute
