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
            std::uint64_t seed, int envs = 1);

  std::string name() const override;
  int envs() const override { return static_cast<int>(context_.size()); }
  int beginEpisode(int env, int episode, const Observation& first) override;
  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override;
  int greedyAction(const Observation& observation) const override {
    return q_.greedyAction(encoder_.encode(observation));
  }
  double epsilon(int env) const override { return context_[static_cast<std::size_t>(env)].epsilon; }
  const QTable& qTable() const override { return q_; }

 private:
  TdTarget target_;
  LearningSpec spec_;
  StateEncoder encoder_;
  int actions_;
  QTable q_;
  // One exploration stream for the learner: with several environments their draws
  // interleave in the fixed order the environments are stepped.
  EpsilonGreedy policy_;
  struct EnvContext {
    int state = 0;
    int action = 0;
    double epsilon = 0.0;
  };
  std::vector<EnvContext> context_;
};

}  // namespace skyroute
