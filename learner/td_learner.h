// Tabular temporal-difference control: Q-learning (the paper's eq. 1), SARSA (eq. 2) and
// Expected SARSA share one Q-table and one epsilon-greedy policy (eq. 3); only the TD
// target differs:
//   Q-learning      r + gamma * max_a Q(s', a)
//   SARSA           r + gamma * Q(s', a'), a' the action actually taken next
//   Expected SARSA  r + gamma * E_pi[Q(s', .)] under the epsilon-greedy policy
// The target is r alone when s' is terminal. A truncated episode still bootstraps:
// hitting the step limit is not a property of the state.
#pragma once

#include "learner/exploration.h"
#include "learner/learner.h"

namespace skyroute {

enum class TdTarget { kQLearning, kSarsa, kExpectedSarsa };

class TdLearner final : public Learner {
 public:
  TdLearner(TdTarget target, const LearningSpec& spec, StateEncoder encoder, int actions,
            std::uint64_t seed);

  std::string name() const override;
  int beginEpisode(int episode, const Observation& first) override;
  int observe(double reward, const Observation& next, bool terminated, bool truncated) override;
  int greedyAction(const Observation& observation) const override {
    return q_.greedyAction(encoder_.encode(observation));
  }
  double epsilon() const override { return policy_.epsilon(); }
  const QTable& qTable() const override { return q_; }

 private:
  TdTarget target_;
  LearningSpec spec_;
  StateEncoder encoder_;
  int actions_;
  QTable q_;
  EpsilonGreedy policy_;
  int state_ = 0;
  int action_ = 0;
};

}  // namespace skyroute
