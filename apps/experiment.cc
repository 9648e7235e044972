#include "apps/experiment.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include "apps/lockstep_runner.h"
#include "apps/progress_line.h"
#include "common/error.h"
#include "learner/learner.h"

namespace skyroute {

std::vector<std::string> algorithmNames() {
  std::vector<std::string> names = learnerNames();
  names.push_back(kOptimalName);
  return names;
}

Experiment experimentFromPolicies(const std::vector<std::string>& algorithms,
                                  const std::vector<std::uint64_t>& seeds,
                                  const PolicyMap& policies, const RunResult& optimum,
                                  const std::string& channel_model) {
  Experiment experiment;
  experiment.channel_model = channel_model;
  experiment.optimum = optimum;
  for (const auto& algorithm : algorithms) {
    for (std::uint64_t seed : seeds) {
      if (algorithm == kOptimalName) {
        experiment.runs.push_back(optimum);
        experiment.runs.back().seed = seed;
      } else {
        experiment.runs.push_back(policies.at({algorithm, seed}));
        experiment.episodes += static_cast<long long>(experiment.runs.back().curve.size());
      }
    }
  }
  for (const RunResult& run : experiment.runs)
    for (const EpisodeRecord& e : run.curve) experiment.learner_steps += e.steps;
  return experiment;
}

void checkAlgorithmNames(const std::vector<std::string>& names) {
  const auto known = algorithmNames();
  for (const auto& name : names) {
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw UsageError("unknown algorithm '" + name + "' (known: " + list + ")");
  }
}

Experiment runExperiment(const Scenario& scenario, const RadioMap& radio,
                         const std::string& channel_model, const ExperimentOptions& options,
                         std::ostream& progress_out) {
  checkAlgorithmNames(options.algorithms);
  const auto started = Clock::now();
  const GridWorld world(scenario, radio);

  Experiment experiment;
  experiment.channel_model = channel_model;
  experiment.optimum = planOptimal(scenario, world, 0);

  struct Job {
    std::string algorithm;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (const auto& algorithm : options.algorithms)
    for (std::uint64_t seed : options.seeds) jobs.push_back({algorithm, seed});
  experiment.runs.resize(jobs.size());

  long long total_episodes = 0;
  for (const Job& job : jobs)
    if (job.algorithm != kOptimalName) total_episodes += scenario.learning.episodes;

  std::atomic<long long> episodes_done{0};
  std::atomic<std::size_t> next_job{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::size_t i = next_job++; i < jobs.size(); i = next_job++) {
      try {
        const Job& job = jobs[i];
        if (job.algorithm == kOptimalName) {
          experiment.runs[i] = experiment.optimum;
          experiment.runs[i].seed = job.seed;
        } else {
          experiment.runs[i] =
              scenario.parallel_envs == 1
                  ? trainLearner(job.algorithm, scenario, world, job.seed, &episodes_done)
                  : runLockstepInProcess(scenario, radio, {{job.algorithm, job.seed}},
                                         scenario.parallel_envs, &episodes_done)
                        .front();
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  {
    std::optional<ProgressLine> progress;
    if (options.progress && total_episodes > 0)
      progress.emplace(progress_out, "training", total_episodes, episodes_done);
    const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(work);
    work();
    for (auto& w : workers) w.join();
  }
  if (failure) std::rethrow_exception(failure);

  for (const RunResult& run : experiment.runs)
    for (const EpisodeRecord& e : run.curve) experiment.learner_steps += e.steps;
  experiment.episodes = total_episodes;
  experiment.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return experiment;
}

}  // namespace skyroute
