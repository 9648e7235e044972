#include "learner/td_learner.h"

#include "learner/algorithms.h"

namespace skyroute {

TdLearner::TdLearner(TdTarget target, const LearningSpec& spec, StateEncoder encoder, int actions,
                     std::uint64_t seed, int envs)
    : target_(target),
      spec_(spec),
      encoder_(encoder),
      actions_(actions),
      q_(encoder.stateCount(), actions, spec.q_init),
      policy_(seed, "learner.exploration"),
      context_(static_cast<std::size_t>(envs)) {}

std::string TdLearner::name() const {
  return algorithmOf(target_).name;
}

int TdLearner::beginEpisode(int env, int episode, const Observation& first) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  c.epsilon = epsilonAt(spec_.epsilon, episode);
  c.state = encoder_.encode(first);
  policy_.setEpsilon(c.epsilon);
  c.action = policy_.choose(q_.row(c.state), actions_);
  return c.action;
}

int TdLearner::observe(int env, double reward, const Observation& next, bool terminated,
                       bool truncated) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  policy_.setEpsilon(c.epsilon);
  const int next_state = encoder_.encode(next);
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

}  // namespace skyroute
