#include "experiment/experiment.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <ostream>
#include <thread>

#include "common/error.h"
#include "common/lockstep.h"
#include "common/progress_line.h"
#include "common/seeds.h"
#include "experiment/lockstep_runner.h"
#include "federated/federation.h"
#include "learner/training.h"
#include "planner/exact_optimum.h"

namespace skyroute {

namespace {

// Runs `work(i)` for i in [0, count) on `threads` threads (this one included); the
// first exception is rethrown once every thread is done.
void forEachOnThreads(std::size_t count, int threads,
                      const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(worker);
  worker();
  for (auto& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

Experiment runExperiment(const Scenario& scenario, const RadioMap& radio,
                         const std::string& channel_model, const ExperimentOptions& options,
                         std::ostream& progress_out) {
  const auto started = std::chrono::steady_clock::now();
  const GridWorld world(scenario, radio);

  Experiment experiment;
  experiment.channel_model = channel_model;
  experiment.optimum = planOptimal(scenario, world, 0);
  // The runs in the order of the result: algorithm-major, seeds as given; a
  // federation's K learners of a seed in a row.
  std::vector<LearnerSlot> jobs;
  for (const auto& algorithm : options.algorithms)
    for (std::uint64_t seed : options.seeds) jobs.push_back({algorithm, seed});
  const FederationSpec& federation = scenario.learning.federation;
  const int per_job = federation.learners;
  std::vector<std::vector<RunResult>> runs(jobs.size());
  experiment.episodes =
      static_cast<long long>(learnerSlots(options.algorithms, options.seeds).size()) *
      scenario.learning.episodes * per_job;

  std::atomic<long long> episodes_done{0};
  std::optional<ProgressLine> progress;
  if (options.progress && experiment.episodes > 0)
    progress.emplace(progress_out, "training", experiment.episodes, episodes_done);
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
  forEachOnThreads(jobs.size(), threads, [&](std::size_t i) {
    const LearnerSlot& job = jobs[i];
    if (job.algorithm == kOptimalName) {
      for (std::uint64_t seed : federationSeeds({job.seed}, per_job)) {
        runs[i].push_back(experiment.optimum);
        runs[i].back().seed = seed;
      }
    } else if (per_job > 1) {
      int flown = 0;
      const auto count = [&](const FederatedRound& round) {
        episodes_done += static_cast<long long>(round.episodes - flown) * per_job;
        flown = round.episodes;
        return false;
      };
      FederationHooks hooks;
      hooks.on_round = count;
      runs[i] =
          trainFederated(job.algorithm, scenario, world, job.seed, federation, hooks).learners;
    } else if (scenario.parallel_envs == 1) {
      runs[i].push_back(trainLearner(job.algorithm, scenario, world, job.seed, &episodes_done));
    } else {
      runs[i] =
          runLockstepInProcess(scenario, radio, {job}, scenario.parallel_envs, &episodes_done);
    }
  });
  progress.reset();
  for (std::vector<RunResult>& job_runs : runs)
    for (RunResult& run : job_runs) experiment.runs.push_back(std::move(run));

  for (const RunResult& run : experiment.runs)
    for (const EpisodeRecord& e : run.curve) experiment.learner_steps += e.steps;
  experiment.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return experiment;
}

}  // namespace skyroute
