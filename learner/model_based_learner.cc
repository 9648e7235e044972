#include "learner/model_based_learner.h"

#include <cmath>

namespace skyroute {

ModelBasedLearner::ModelBasedLearner(Planning planning, const LearningSpec& spec,
                                     StateEncoder encoder, int actions, std::uint64_t seed,
                                     int envs, ShapingPotential shaping,
                                     std::optional<PredictedModel> predicted)
    : TabularLearner(spec, encoder, actions, seed, shaping),
      planning_(planning),
      planning_rng_(seed, "learner.planning"),
      model_(encoder.stateCount(), actions),
      queue_(planning == Planning::kPrioritizedSweeping
                 ? static_cast<std::size_t>(encoder.stateCount()) *
                       static_cast<std::size_t>(actions)
                 : 0),
      predicted_(std::move(predicted)),
      context_(static_cast<std::size_t>(envs)) {
  // The predicted moves into the destination start the sweep: they know its reward
  // before any flight has reached it.
  if (predicted_ && planning_ == Planning::kPrioritizedSweeping) {
    for (int goal : predicted_->goalStates()) queuePredecessors(goal);
  }
}

std::uint64_t ModelBasedLearner::memoryBytes() const {
  return q_.bytes() + model_.memoryBytes() + queue_.memoryBytes() +
         (predicted_ ? predicted_->radio().memoryBytes() : 0) +
         context_.size() * sizeof(EnvContext);
}

void ModelBasedLearner::adoptValues(const std::vector<std::uint32_t>& entries,
                                    const std::vector<double>& values) {
  std::vector<int> changed, states;  // the pairs whose value, the states whose best changed
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto pair = static_cast<int>(entries[k]);
    double& q = q_.at(model_.stateOf(pair), model_.actionOf(pair));
    if (q == values[k]) continue;
    const double best = q_.maxValue(model_.stateOf(pair));
    q = values[k];
    changed.push_back(pair);
    if (q_.maxValue(model_.stateOf(pair)) != best &&
        (states.empty() || states.back() != model_.stateOf(pair)))
      states.push_back(model_.stateOf(pair));
  }
  if (planning_ != Planning::kPrioritizedSweeping) return;
  for (int pair : changed)
    if (model_.known(pair) || predicted_) queue(pair);
  for (int state : states) queuePredecessors(state);
}

int ModelBasedLearner::beginEpisode(int env, int episode, const Observation& first) {
  EnvContext& c = context_[static_cast<std::size_t>(env)];
  c.epsilon = epsilonAt(spec_.epsilon, episode);
  c.state = encoder_.encode(first);
  c.potential = shaping_.at(first);
  measure(c.state, first);
  policy_.setEpsilon(c.epsilon);
  c.action = policy_.choose(q_.row(c.state), actions_);
  return c.action;
}

LearnedModel::Outcome ModelBasedLearner::outcomeOf(int pair) const {
  if (!predicted_ || model_.known(pair)) return model_.outcome(pair);
  const int state = model_.stateOf(pair);
  LearnedModel::Outcome o = predicted_->predict(state, model_.actionOf(pair));
  if (shaping_.enabled()) {
    o.reward +=
        (o.terminal ? 0.0 : spec_.gamma * shaping_.atState(o.next)) - shaping_.atState(state);
  }
  return o;
}

void ModelBasedLearner::measure(int state, const Observation& o) {
  if (!predicted_) return;
  flipped_.clear();
  predicted_->radio().measure(state, o.reliable, flipped_);
  if (planning_ != Planning::kPrioritizedSweeping) return;
  for (int s : flipped_) queuePredecessors(s);
}

void ModelBasedLearner::queuePredecessors(int state) {
  for (int before : model_.predecessors(state)) queue(before);
  if (!predicted_) return;
  predicted_pairs_.clear();
  predicted_->predecessors(state, predicted_pairs_);
  for (int before : predicted_pairs_)
    if (!model_.known(before)) queue(before);
}

double ModelBasedLearner::tdError(int pair) const {
  const LearnedModel::Outcome o = outcomeOf(pair);
  const double target = o.terminal ? o.reward : o.reward + spec_.gamma * q_.maxValue(o.next);
  return target - q_.at(model_.stateOf(pair), model_.actionOf(pair));
}

void ModelBasedLearner::backup(int pair) {
  q_.at(model_.stateOf(pair), model_.actionOf(pair)) += spec_.alpha * tdError(pair);
  ++backups_;
}

void ModelBasedLearner::planDyna() {
  const std::vector<int>& tried = model_.tried();
  // With predictions every pair has an outcome to replay.
  const auto pairs = static_cast<std::uint32_t>(predicted_ ? q_.states() * actions_ : tried.size());
  for (int i = 0; i < spec_.planning_steps; ++i) {
    const auto draw = static_cast<int>(planning_rng_.below(pairs));
    backup(predicted_ ? draw : tried[static_cast<std::size_t>(draw)]);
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
    queuePredecessors(model_.stateOf(pair));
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
  measure(next_state, next);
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
