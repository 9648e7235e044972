#include "learner/learner_batch.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "learner/algorithms.h"
#include "sim_world/rollout.h"
#include "sim_world/world_batch.h"

namespace skyroute {

LearnerBatch::LearnerBatch(const Scenario& scenario, const GridWorld& world_model,
                           std::vector<LearnerSlot> learners, int parallel_envs)
    : scenario_(scenario), grid_(world_model.grid()), envs_(parallel_envs) {
  if (envs_ < 1) throw std::invalid_argument("parallel_envs must be at least 1");
  for (LearnerSlot& spec : learners) {
    Run run;
    run.learner = makeLearner(spec.algorithm, scenario, world_model, spec.seed, envs_);
    run.spec = std::move(spec);
    run.curve.reserve(static_cast<std::size_t>(scenario.learning.episodes));
    runs_.push_back(std::move(run));
  }
  slot_state_.resize(runs_.size() * static_cast<std::size_t>(envs_));
}

std::vector<std::uint64_t> LearnerBatch::slotSeeds() const {
  std::vector<LearnerSlot> specs;
  for (const Run& run : runs_) specs.push_back(run.spec);
  return skyroute::slotSeeds(specs, envs_);
}

std::int32_t LearnerBatch::nextEpisodeOrIdle(std::size_t slot) {
  Run& run = runs_[slot / static_cast<std::size_t>(envs_)];
  SlotState& state = slot_state_[slot];
  if (run.next_episode < scenario_.learning.episodes) {
    state.episode = run.next_episode++;
    state.awaiting_reset = true;
    return kActionReset;
  }
  state.episode = -1;
  return kActionIdle;
}

ActionBatch LearnerBatch::start() {
  ActionBatch batch;
  batch.tick = tick_ = 0;
  batch.actions.resize(slots());
  active_ = 0;
  for (std::size_t slot = 0; slot < slots(); ++slot) {
    batch.actions[slot] = nextEpisodeOrIdle(slot);
    if (batch.actions[slot] != kActionIdle) ++active_;
  }
  return batch;
}

Observation LearnerBatch::observationOf(const ObservationBatch& batch, std::size_t slot) const {
  return skyroute::observationOf(batch, slot, grid_, scenario_.goal);
}

std::optional<EnvTick> LearnerBatch::tickOf(const ObservationBatch& batch, std::size_t slot) {
  SlotState& state = slot_state_[slot];
  if (state.episode < 0) return std::nullopt;
  EnvTick tick;
  tick.episode = state.episode;
  tick.observation = observationOf(batch, slot);
  const std::uint8_t flags = batch.flags[slot];
  if (state.awaiting_reset) {
    if (!(flags & kAfterReset)) throw std::invalid_argument("expected a reset observation");
    state.awaiting_reset = false;
    state.stats = EpisodeStats{};
    tick.begins = true;
    return tick;
  }
  tick.reward = batch.reward[slot];
  tick.terminated = (flags & kTerminated) != 0;
  tick.truncated = (flags & kTruncated) != 0;
  // The same sums in the same order as GridWorld's own statistics.
  ++state.stats.steps;
  state.stats.episode_return += batch.reward[slot];
  state.stats.length_m += batch.length_m[slot];
  state.stats.reliable_length_m += batch.reliable_length_m[slot];
  state.stats.reached_goal = tick.terminated;
  return tick;
}

std::int32_t LearnerBatch::answered(std::size_t slot, const EnvTick& tick, int answer) {
  if (tick.begins || answer >= 0) return answer;
  SlotState& state = slot_state_[slot];
  Run& run = runs_[slot / static_cast<std::size_t>(envs_)];
  const int env = static_cast<int>(slot % static_cast<std::size_t>(envs_));
  run.curve.push_back({state.episode, state.stats.episode_return, state.stats.steps,
                       state.stats.coverageReliability(), run.learner->explorationRate(env),
                       state.stats.reached_goal});
  finished_.push_back({run.spec, run.curve.back()});
  ++episodes_done_;
  const std::int32_t next = nextEpisodeOrIdle(slot);
  if (next == kActionIdle) --active_;
  return next;
}

void LearnerBatch::stepRun(std::size_t r, const ObservationBatch& batch, ActionBatch& next) {
  Learner& learner = *runs_[r].learner;
  const std::size_t first = r * static_cast<std::size_t>(envs_);
  if (!learner.answersTogether()) {
    for (int env = 0; env < envs_; ++env) {
      const std::size_t slot = first + static_cast<std::size_t>(env);
      const std::optional<EnvTick> tick = tickOf(batch, slot);
      if (!tick) {
        next.actions[slot] = kActionIdle;
        continue;
      }
      const int answer = tick->begins ? learner.beginEpisode(env, tick->episode, tick->observation)
                                      : learner.observe(env, tick->reward, tick->observation,
                                                        tick->terminated, tick->truncated);
      next.actions[slot] = answered(slot, *tick, answer);
    }
    return;
  }
  std::vector<std::optional<EnvTick>> ticks(static_cast<std::size_t>(envs_));
  std::vector<const EnvTick*> asked(ticks.size(), nullptr);
  for (std::size_t env = 0; env < ticks.size(); ++env)
    if ((ticks[env] = tickOf(batch, first + env))) asked[env] = &*ticks[env];
  const std::vector<int> answers = learner.answerTogether(asked);
  if (answers.size() != ticks.size())
    throw std::logic_error("a learner answered " + std::to_string(answers.size()) +
                           " environments of " + std::to_string(ticks.size()));
  for (std::size_t env = 0; env < ticks.size(); ++env)
    next.actions[first + env] =
        ticks[env] ? answered(first + env, *ticks[env], answers[env]) : kActionIdle;
}

ActionBatch LearnerBatch::step(const ObservationBatch& batch) {
  if (batch.tick != tick_ || batch.size() != slots()) {
    throw std::invalid_argument("observation batch for tick " + std::to_string(batch.tick) +
                                " with " + std::to_string(batch.size()) + " slots, expected tick " +
                                std::to_string(tick_) + " with " + std::to_string(slots()));
  }
  ActionBatch next;
  next.tick = ++tick_;
  next.actions.resize(slots());
  for (std::size_t r = 0; r < runs_.size(); ++r) stepRun(r, batch, next);
  return next;
}

std::vector<FinishedEpisode> LearnerBatch::takeFinished() {
  std::vector<FinishedEpisode> out;
  out.swap(finished_);
  return out;
}

std::vector<RunResult> LearnerBatch::results(GridWorld world) const {
  std::vector<RunResult> results;
  for (const Run& run : runs_) {
    RunResult result;
    result.algorithm = run.spec.algorithm;
    result.seed = run.spec.seed;
    result.curve = run.curve;
    std::sort(result.curve.begin(), result.curve.end(),
              [](const EpisodeRecord& a, const EpisodeRecord& b) { return a.episode < b.episode; });
    const Learner& learner = *run.learner;
    result.greedy = rollout(
        world, [&](const Observation& o) { return learner.greedyAction(o); }, run.spec.seed);
    result.state_values = learner.stateValues();
    result.weights = learner.weights();
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace skyroute
