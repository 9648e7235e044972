// Tabular temporal-difference control: Q-learning (the paper's eq. 1), SARSA (eq. 2) and
// Expected SARSA share one Q-table and one epsilon-greedy policy (eq. 3); only the TD
// target differs:
//   Q-learning      r + gamma * max_a Q(s', a)
//   SARSA           r + gamma * Q(s', a'), a' the action actually taken next
//   Expected SARSA  r + gamma * E_pi[Q(s', .)] under the epsilon-greedy policy
// The target is r alone when s' is terminal. A truncated episode still bootstraps:
// hitting the step limit is not a property of the state.
//
// With eligibility traces (Sutton & Barto 2018, ch. 12; replacing traces, Singh & Sutton
// 1996) the TD error delta of a step updates every pair on the episode's trace:
//   e(s, a) = 1;  Q(x, b) += alpha delta e(x, b) for every traced (x, b);  e *= gamma lambda
//   SARSA(lambda)      delta = r + gamma Q(s', a') - Q(s, a)
//   Watkins Q(lambda)  delta = r + gamma max_b Q(s', b) - Q(s, a), and the trace is cut
//                      (e = 0) when a' is exploratory (not greedy in Q(s', .))
// a' is chosen before the update, as SARSA does. Traces below kTraceFloor are dropped,
// so a step costs at most about log(kTraceFloor) / log(gamma lambda) updates.
#pragma once

#include "learner/exploration.h"
#include "learner/learner.h"
#include "learner/shaping.h"
#include "learner/tabular_learner.h"

namespace skyroute {

enum class TdTarget { kQLearning, kSarsa, kExpectedSarsa, kWatkinsQLambda, kSarsaLambda };

inline constexpr double kTraceFloor = 1e-8;

class TdLearner final : public TabularLearner {
 public:
  TdLearner(TdTarget target, const LearningSpec& spec, StateEncoder encoder, int actions,
            std::uint64_t seed, int envs = 1, ShapingPotential shaping = {});

  int envs() const override { return static_cast<int>(context_.size()); }
  int beginEpisode(int env, int episode, const Observation& first) override;
  int observe(int env, double reward, const Observation& next, bool terminated,
              bool truncated) override;
  double explorationRate(int env) const override {
    return context_[static_cast<std::size_t>(env)].epsilon;
  }
  std::uint64_t memoryBytes() const override;

 private:
  TdTarget target_;
  struct Trace {
    int state = 0;
    int action = 0;
    double eligibility = 0.0;
  };
  struct EnvContext {
    int state = 0;
    int action = 0;
    double epsilon = 0.0;
    double potential = 0.0;     // Phi of `state`
    std::vector<Trace> traces;  // the traced pairs of this environment's episode
  };
  std::vector<EnvContext> context_;

  bool tracesEligibility() const {
    return target_ == TdTarget::kWatkinsQLambda || target_ == TdTarget::kSarsaLambda;
  }
  int observeWithTraces(EnvContext& c, double reward, int next_state, bool terminated,
                        bool truncated);
};

}  // namespace skyroute
