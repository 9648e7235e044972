#include "learner/model_based_learner.h"

#include <cmath>

namespace skyroute {

ModelBasedLearner::ModelBasedLearner(Planning planning, const LearningSpec& spec,
                                     StateEncoder encoder, int actions, std::uint64_t seed,
                                     int envs, ShapingPotential shaping)
    : planning_(planning),
      spec_(spec),
      encoder_(encoder),
      actions_(actions),
      shaping_(shaping),
      q_(encoder.stateCount(), actions, spec.q_init),
      policy_(seed, "learner.exploration"),
      planning_rng_(seed, "learner.planning"),
      model_(encoder.stateCount(), actions),
      queue_(planning == Planning::kPrioritizedSweeping
                 ? static_cast<std::size_t>(encoder.stateCount()) *
                       static_cast<std::size_t>(actions)
                 : 0),
      context_(static_cast<std::size_t>(envs)) {}

std::uint64_t ModelBasedLearner::memoryBytes() const {
  return q_.bytes() + model_.memoryBytes() + queue_.memoryBytes() +
         context_.size() * sizeof(EnvContext);
}

int ModelBasedLearner::beginEpisode(int env, int episode, const Observation& first) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  c.epsilon = epsilonAt(spec_.epsilon, episode);
  c.state = encoder_.encode(first);
  c.potential = shaping_.at(first);
  policy_.setEpsilon(c.epsilon);
  c.action = policy_.choose(q_.row(c.state), actions_);
  return c.action;
}

double ModelBasedLearner::tdError(int pair) const {
  const LearnedModel::Outcome& o = model_.outcome(pair);
  const double target = o.terminal ? o.reward : o.reward + spec_.gamma * q_.maxValue(o.next);
  return target - q_.at(model_.stateOf(pair), model_.actionOf(pair));
}

void ModelBasedLearner::backup(int pair) {
  q_.at(model_.stateOf(pair), model_.actionOf(pair)) += spec_.alpha * tdError(pair);
  ++backups_;
}

void ModelBasedLearner::planDyna() {
  const std::vector<int>& tried = model_.tried();
  for (int i = 0; i < spec_.planning_steps; ++i) {
    backup(tried[planning_rng_.below(static_cast<std::uint32_t>(tried.size()))]);
  }
}

void ModelBasedLearner::queue(int pair) {
  const double priority = std::fabs(tdError(pair));
  if (priority > spec_.priority_threshold) queue_.raise(pair, priority);
}

void ModelBasedLearner::sweep() {
  for (int i = 0; i < spec_.planning_steps && !queue_.empty(); ++i) {
    const int pair = queue_.pop();
    backup(pair);
    for (int before : model_.predecessors(model_.stateOf(pair))) queue(before);
  }
}

int ModelBasedLearner::observe(int env, double reward, const Observation& next, bool terminated,
                               bool truncated) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  policy_.setEpsilon(c.epsilon);
  const int next_state = encoder_.encode(next);
  const double shaped = shaping_.shape(reward, c.potential, next, terminated, spec_.gamma);
  model_.record(c.state, c.action, shaped, next_state, terminated);
  const int pair = model_.pair(c.state, c.action);
  if (planning_ == Planning::kDynaQ) {
    backup(pair);
    planDyna();
  } else {
    queue(pair);
    sweep();
  }
  if (terminated || truncated) return -1;
  c.state = next_state;
  c.potential = shaping_.at(next);
  c.action = policy_.choose(q_.row(next_state), actions_);
  return c.action;
}

}  // namespace skyroute
