#include "learner/td_learner.h"

#include <algorithm>

namespace skyroute {

TdLearner::TdLearner(TdTarget target, const LearningSpec& spec, StateEncoder encoder, int actions,
                     std::uint64_t seed, int envs, ShapingPotential shaping)
    : TabularLearner(spec, encoder, actions, seed, shaping),
      target_(target),
      context_(static_cast<std::size_t>(envs)) {}

std::uint64_t TdLearner::memoryBytes() const {
  std::uint64_t bytes = q_.bytes();
  for (const EnvContext& c : context_) bytes += sizeof c + c.traces.capacity() * sizeof(Trace);
  return bytes;
}

int TdLearner::beginEpisode(int env, int episode, const Observation& first) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  c.epsilon = epsilonAt(spec_.epsilon, episode);
  c.state = encoder_.encode(first);
  c.potential = shaping_.at(first);
  c.traces.clear();
  policy_.setEpsilon(c.epsilon);
  c.action = policy_.choose(q_.row(c.state), actions_);
  return c.action;
}

int TdLearner::observe(int env, double reward, const Observation& next, bool terminated,
                       bool truncated) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  policy_.setEpsilon(c.epsilon);
  const int next_state = encoder_.encode(next);
  reward = shaping_.shape(reward, c.potential, next, terminated, spec_.gamma);
  c.potential = shaping_.at(next);
  if (tracesEligibility()) return observeWithTraces(c, reward, next_state, terminated, truncated);
  int next_action = -1;
  double target = reward;
  if (!terminated) {
    const double* q_next = q_.row(next_state);
    switch (target_) {
      case TdTarget::kQLearning:
        target += spec_.gamma * q_.maxValue(next_state);
        break;
      case TdTarget::kSarsa:
        next_action = policy_.choose(q_next, actions_);
        target += spec_.gamma * q_next[next_action];
        break;
      case TdTarget::kWatkinsQLambda:
      case TdTarget::kSarsaLambda:
        break;  // observeWithTraces
      case TdTarget::kExpectedSarsa: {
        double mean = 0.0;
        for (int a = 0; a < actions_; ++a) mean += q_next[a];
        mean /= actions_;
        const double eps = policy_.epsilon();
        target += spec_.gamma * ((1.0 - eps) * q_.maxValue(next_state) + eps * mean);
        break;
      }
    }
  }
  double& q = q_.at(c.state, c.action);
  q += spec_.alpha * (target - q);

  if (terminated || truncated) return -1;
  // Q-learning and Expected SARSA choose after the update, from the updated table.
  if (next_action < 0) next_action = policy_.choose(q_.row(next_state), actions_);
  c.state = next_state;
  c.action = next_action;
  return next_action;
}

int TdLearner::observeWithTraces(EnvContext& c, double reward, int next_state, bool terminated,
                                 bool truncated) {
  int next_action = -1;
  bool greedy = true;
  double target = reward;
  if (!terminated) {
    const double* q_next = q_.row(next_state);
    next_action = policy_.choose(q_next, actions_);
    const double best = q_.maxValue(next_state);
    greedy = q_next[next_action] == best;
    target += spec_.gamma * (target_ == TdTarget::kWatkinsQLambda ? best : q_next[next_action]);
  }
  const double delta = target - q_.at(c.state, c.action);
  const auto it = std::find_if(c.traces.begin(), c.traces.end(), [&](const Trace& t) {
    return t.state == c.state && t.action == c.action;
  });
  if (it != c.traces.end()) {
    it->eligibility = 1.0;  // replacing
  } else {
    c.traces.push_back({c.state, c.action, 1.0});
  }
  for (const Trace& t : c.traces) q_.at(t.state, t.action) += spec_.alpha * delta * t.eligibility;
  if (terminated || truncated) {
    c.traces.clear();
    return -1;
  }
  const bool cut = target_ == TdTarget::kWatkinsQLambda && !greedy;
  const double decay = cut ? 0.0 : spec_.gamma * spec_.lambda;
  for (Trace& t : c.traces) t.eligibility *= decay;
  c.traces.erase(std::remove_if(c.traces.begin(), c.traces.end(),
                                [](const Trace& t) { return t.eligibility < kTraceFloor; }),
                 c.traces.end());
  c.state = next_state;
  c.action = next_action;
  return next_action;
}

}  // namespace skyroute
