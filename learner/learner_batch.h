// The learner side of the lockstep protocol: every learner of a run (algorithm x seed)
// with its parallel environments as slots of one batch. Slot = learner * envs + env.
// From each batch of observations it learns and gives the next batch of actions, and
// it keeps each learner's learning curve.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/lockstep.h"
#include "common/run_result.h"
#include "learner/learner.h"

namespace skyroute {

class LearnerBatch {
 public:
  LearnerBatch(const Scenario& scenario, const GridWorld& world_model,
               std::vector<LearnerSlot> learners, int parallel_envs);

  std::size_t slots() const { return slot_state_.size(); }
  int parallelEnvs() const { return envs_; }
  // The seed each slot's world resets with.
  std::vector<std::uint64_t> slotSeeds() const;

  ActionBatch start();
  ActionBatch step(const ObservationBatch& observations);
  bool finished() const { return active_ == 0; }
  long long episodesDone() const { return episodes_done_; }
  // The episodes that ended since the last call (for the episode_stats topic).
  std::vector<FinishedEpisode> takeFinished();

  // Curves (in episode order) and Q-tables; the greedy path is flown in `world`.
  std::vector<RunResult> results(GridWorld world) const;

 private:
  struct Run {
    LearnerSlot spec;
    std::unique_ptr<Learner> learner;
    int next_episode = 0;
    std::vector<EpisodeRecord> curve;
  };
  struct SlotState {
    int episode = -1;  // the episode in progress, -1 idle
    bool awaiting_reset = false;
    EpisodeStats stats;
  };
  std::int32_t nextEpisodeOrIdle(std::size_t slot);
  // What slot's observation asks of its learner (its statistics counted); nullopt when
  // the slot is idle.
  std::optional<EnvTick> tickOf(const ObservationBatch& batch, std::size_t slot);
  // The slot's next action from the learner's answer: it, or at the episode's end (-1)
  // the episode recorded and the next one's reset, or idle.
  std::int32_t answered(std::size_t slot, const EnvTick& tick, int answer);
  // Run r's environments' next actions, one call each or all in one (answersTogether).
  void stepRun(std::size_t r, const ObservationBatch& batch, ActionBatch& next);
  Observation observationOf(const ObservationBatch& batch, std::size_t slot) const;

  const Scenario& scenario_;
  Grid grid_;
  int envs_;
  std::vector<Run> runs_;
  std::vector<SlotState> slot_state_;
  std::uint32_t tick_ = 0;
  std::size_t active_ = 0;
  long long episodes_done_ = 0;
  std::vector<FinishedEpisode> finished_;
};

}  // namespace skyroute
