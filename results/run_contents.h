// What a run produced, wherever it is read from (a run file, a live run on DDS, or an
// experiment just run in this process): the scenario, the algorithms and seeds asked
// for, every learner's policy and the exact optimum. Also the experiment's results as
// the tables read them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/run_result.h"
#include "common/scenario.h"

namespace skyroute {

struct Experiment {
  std::string channel_model;
  std::vector<RunResult> runs;  // algorithm-major, seeds in the order given
  RunResult optimum;            // the exact optimum, always computed
  double seconds = 0.0;
  long long episodes = 0;
  long long learner_steps = 0;
};

// The learners' runs, keyed by (algorithm, seed).
using PolicyMap = std::map<std::pair<std::string, std::uint64_t>, RunResult>;

// An experiment from the policies a distributed run published: runs in the order of
// `algorithms` and `seeds`, the optimum repeated for every seed where asked for.
// Throws std::out_of_range if a learner's policy is missing.
Experiment experimentFromPolicies(const std::vector<std::string>& algorithms,
                                  const std::vector<std::uint64_t>& seeds,
                                  const PolicyMap& policies, const RunResult& optimum,
                                  const std::string& channel_model);

struct RunContents {
  std::string path;       // where it came from, for messages
  bool complete = false;  // a recording that finished cleanly, or a run that ended
  std::optional<Scenario> scenario;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
  int parallel_envs = 0;  // as run
  std::string channel_model;
  // Which way the run's link queries went, once its radio map is read: answered by the
  // world from the map (true) or by the channel each step (false).
  std::optional<bool> links_from_map;
  PolicyMap policies;
  std::optional<RunResult> optimum;

  // Sorts a published policy into the optimum or the learners'.
  void addPolicy(RunResult policy);
  // The experiment's results, when every policy of the run is here.
  std::optional<Experiment> experiment() const;
  // The experiment of the policies that are here (needs the optimum): `present` gets
  // the algorithms with at least one policy.
  Experiment availableExperiment(std::vector<std::string>& present) const;
  // The learner policies a complete run has: one per (learner, seed).
  std::size_t expectedLearnerPolicies() const;
  bool wantsOptimum() const;
};

// The run whose greedy path most of `runs` share (the earliest on a tie); `sharing`
// receives how many share it. `runs` must not be empty.
const RunResult* mostSharedPath(const std::vector<const RunResult*>& runs, int& sharing);

// What a finished experiment would have left in a run file.
RunContents runContentsOf(const Scenario& scenario, const Experiment& experiment,
                          const std::vector<std::string>& algorithms,
                          const std::vector<std::uint64_t>& seeds);

}  // namespace skyroute
