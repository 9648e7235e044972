// Model-based tabular control: the learner records what its moves did (LearnedModel) and
// replays that model between real steps, so every flown step is used many times.
//   Dyna-Q (Sutton 1990; Sutton & Barto 2018, fig. 8.3): a Q-learning update from the
//     real step, then learning.planning_steps Q-learning backups of pairs drawn
//     uniformly from those tried.
//   Prioritised sweeping (Moore & Atkeson 1993; Sutton & Barto, fig. 8.4): the real step
//     only enters the model and queues its pair by the size of its TD error
//     |r + gamma max_b Q(s', b) - Q(s, a)|; then up to planning_steps pairs are backed
//     up, largest error first, each queueing the pairs that lead into its state when
//     their error exceeds learning.priority_threshold. A change of value thus flows
//     backwards along the flown paths, as far as it matters.
// A backup is Q(s, a) += alpha (r + gamma max_b Q(s', b) - Q(s, a)), r alone when s' is
// terminal. Exploration is the shared epsilon-greedy policy (eq. 3); with shaping
// (learner/shaping.h) the model holds shaped rewards.
// With learning.model: predicted (learner/predicted_model.h) a pair not yet tried is
// backed up from its predicted outcome: Dyna-Q draws from every pair, and prioritised
// sweeping also queues the predicted moves into a backed-up state, and those into every
// state whose predicted reliability a new measurement changed.
#pragma once

#include <optional>

#include "common/rng.h"
#include "learner/exploration.h"
#include "learner/learned_model.h"
#include "learner/learner.h"
#include "learner/pair_queue.h"
#include "learner/predicted_model.h"
#include "learner/shaping.h"
#include "learner/tabular_learner.h"

namespace skyroute {

enum class Planning { kDynaQ, kPrioritizedSweeping };

class ModelBasedLearner final : public TabularLearner {
 public:
  ModelBasedLearner(Planning planning, const LearningSpec& spec, StateEncoder encoder, int actions,
                    std::uint64_t seed, int envs = 1, ShapingPotential shaping = {},
                    std::optional<PredictedModel> predicted = std::nullopt);

  int envs() const override { return static_cast<int>(context_.size()); }
  int beginEpisode(int env, int episode, const Observation& first) override;
  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override;
  double explorationRate(int env) const override {
    return context_[static_cast<std::size_t>(env)].epsilon;
  }
  std::uint64_t memoryBytes() const override;
  // Prioritised sweeping then queues the pairs of its own model whose TD error the new
  // values changed (a changed pair itself, and the pairs into a state whose best value
  // changed), so its flights' outcomes flow on from the fleet's values; values equal to
  // its own change nothing (a federation of one trains as the learner alone).
  void adoptValues(const std::vector<std::uint32_t>& entries,
                   const std::vector<double>& values) override;
  // What the model (and the queue) of `states` x `actions` hold at least.
  template <Planning planning>
  static std::uint64_t bytesFor(std::uint64_t states, int actions) {
    return LearnedModel::bytesFor(states, actions) +
           (planning == Planning::kPrioritizedSweeping
                ? PairQueue::bytesFor(states * static_cast<std::uint64_t>(actions))
                : 0);
  }
  const LearnedModel& model() const { return model_; }
  long long backups() const { return backups_; }

 private:
  // A pair's outcome: what it did, or (learning.model: predicted) what it is predicted
  // to do, with shaping.
  LearnedModel::Outcome outcomeOf(int pair) const;
  // The TD error of a pair under the model.
  double tdError(int pair) const;
  void queuePredecessors(int state);
  void measure(int state, const Observation& o);
  void backup(int pair);
  void planDyna();
  void queue(int pair);
  void sweep();

  Planning planning_;
  Rng planning_rng_;  // Dyna-Q's draws of pairs to replay
  LearnedModel model_;
  PairQueue queue_;  // prioritised sweeping's; empty for Dyna-Q
  std::optional<PredictedModel> predicted_;
  std::vector<int> flipped_, predicted_pairs_;  // scratch
  long long backups_ = 0;
  struct EnvContext {
    int state = 0;
    int action = 0;
    double epsilon = 0.0;
    double potential = 0.0;  // Phi of `state`
  };
  std::vector<EnvContext> context_;
};

}  // namespace skyroute
