// One training run: a learner and a seed against the world, episode after episode,
// giving the learning curve and the greedy path in the result shape the exact optimum
// has too (planner/exact_optimum.h), so reports treat every algorithm alike.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/lockstep.h"
#include "common/run_result.h"
#include "sim_world/grid_world.h"

namespace skyroute {

class Learner;
// Called after every episode with its record and the learner (for benchmarks).
using EpisodeObserver = std::function<void(const EpisodeRecord&, const Learner&)>;

// The learning curve's point of an episode that ended with `stats`, explored at `epsilon`.
EpisodeRecord episodeRecord(int episode, const EpisodeStats& stats, double epsilon);

// Flies episode `episode` of `learner`'s environment 0 in `world` (reset with `seed`),
// calling on_step(observation, action) before each move when given; its record.
using StepObserver = std::function<void(const Observation&, int action)>;
EpisodeRecord flyEpisode(Learner& learner, GridWorld& world, std::uint64_t seed, int episode,
                         const StepObserver& on_step = {});
// The end of a run: the learner's greedy route flown in `world`, its state values and
// weights, into `result`.
void finishRun(RunResult& result, const Learner& learner, GridWorld& world);

// Trains learner `algorithm` for scenario.learning.episodes episodes. Adds one to
// `episodes_done` after every episode when given (for progress displays).
RunResult trainLearner(const std::string& algorithm, const Scenario& scenario, GridWorld world,
                       std::uint64_t seed, std::atomic<long long>* episodes_done = nullptr,
                       const EpisodeObserver& on_episode = {});

// The memory the training runs `runs` of `scenario` hold at their end: the radio map
// and the world's transition table once; for each run its learning curve (one
// EpisodeRecord per episode) twice (the run's and its result's), its Q-table, its result's
// state values and its learned model if it has one. A lower bound, for refusing a run
// that cannot fit before it starts.
std::uint64_t trainingBytes(const Scenario& scenario, const std::vector<LearnerSlot>& runs);
// Throws UsageError when trainingBytes exceeds this machine's memory; returns the bytes.
std::uint64_t checkTrainingFits(const Scenario& scenario, const std::vector<LearnerSlot>& runs);
// What a run will hold, stated before it starts: "about 1.9 MB for 4 learner runs of 200
// episodes (learning curves, Q-tables, radio map and transitions)".
std::string trainingMemoryNote(std::uint64_t bytes, std::size_t learner_runs, int episodes);
// Runs that need this much say so even without a progress display.
inline constexpr std::uint64_t kStatedTrainingBytes = 100'000'000;

}  // namespace skyroute
