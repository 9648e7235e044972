#include "gym_env/vector_env.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "cellular_channel/link_responder.h"

namespace skyroute {
namespace {

// Slot i's seed: seed + i.
std::vector<std::uint64_t> slotSeedsFrom(std::uint64_t seed, int slots) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < slots; ++i) seeds.push_back(seed + static_cast<std::uint64_t>(i));
  return seeds;
}

}  // namespace

VectorEnv::VectorEnv(const Scenario& scenario, const RadioMap& radio, int num_envs,
                     std::uint64_t seed, bool autoreset)
    : scenario_(scenario),
      radio_(radio),
      prototype_(scenario, radio),
      inputs_(scenario, prototype_.stateCount(), prototype_.actionCount()),
      num_envs_(num_envs),
      autoreset_(autoreset) {
  if (num_envs < 1) throw std::invalid_argument("num_envs must be at least 1");
  worlds_.emplace(prototype_, slotSeedsFrom(seed, num_envs));
}

void VectorEnv::reset(std::optional<std::uint64_t> seed, float* observations) {
  if (seed) worlds_->reseed(slotSeedsFrom(*seed, num_envs_));  // the worlds reset below
  ActionBatch batch;
  batch.actions.assign(static_cast<std::size_t>(num_envs_), kActionReset);
  exchange(std::move(batch), observations);
  ended_.assign(static_cast<std::size_t>(num_envs_), 0);
}

void VectorEnv::step(const std::int64_t* actions, float* observations, double* rewards,
                     std::uint8_t* terminated, std::uint8_t* truncated) {
  if (ended_.empty()) throw std::invalid_argument("step before reset: call reset() first");
  ActionBatch batch;
  batch.actions.resize(static_cast<std::size_t>(num_envs_));
  for (std::size_t i = 0; i < batch.actions.size(); ++i) {
    const std::int64_t a = actions[i];
    if (ended_[i] && autoreset_) {
      batch.actions[i] = kActionReset;
    } else if (a < 0 || a >= actionCount()) {  // checked here: -1 and -2 mean reset and idle
      throw std::invalid_argument("env " + std::to_string(i) + ": action " + std::to_string(a) +
                                  " is outside the action set (0.." +
                                  std::to_string(actionCount() - 1) + ")");
    } else {
      batch.actions[i] = static_cast<std::int32_t>(a);
    }
  }
  exchange(std::move(batch), observations);
  for (std::size_t i = 0; i < static_cast<std::size_t>(num_envs_); ++i) {
    const std::uint8_t flags = last_.flags[i];
    rewards[i] = last_.reward[i];
    terminated[i] = (flags & kTerminated) ? 1 : 0;
    truncated[i] = (flags & kTruncated) ? 1 : 0;
    ended_[i] = terminated[i] || truncated[i];
  }
}

void VectorEnv::exchange(ActionBatch batch, float* observations) {
  batch.tick = ++tick_;
  try {
    last_ = worlds_->finish(answerLinkQuery(worlds_->begin(batch), radio_));
  } catch (const std::invalid_argument& e) {  // "slot i: ..." in the environments' words
    std::string text = e.what();
    if (text.rfind("slot ", 0) == 0) text = "env " + text.substr(5);
    throw std::invalid_argument(text);
  }
  const std::size_t size = static_cast<std::size_t>(observationSize());
  trails_.resize(last_.size());
  for (std::size_t i = 0; i < last_.size(); ++i) {
    const Observation o = observationOf(last_, i, scenario_.grid, scenario_.goal);
    inputs_.encode(o, observations + i * size);
    Trail& trail = trails_[i];
    if (last_.flags[i] & kAfterReset) trail = Trail{};
    trail.cells.push_back(o.position);
    trail.length_m += last_.length_m[i];
    trail.reliable_length_m += last_.reliable_length_m[i];
    trail.reached_goal = (last_.flags[i] & kTerminated) != 0;
  }
}

}  // namespace skyroute
