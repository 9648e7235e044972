// What the tabular learners (TdLearner, ModelBasedLearner) share: one Q-table over the
// encoded states, the epsilon-greedy exploration stream, the scenario's learning
// parameters and shaping potential; their greedy action, and their state values
// V(s) = max_a Q(s, a) on the world's states (the best over the headings when states
// carry one, and with the shaping potential added back, so the values are on the
// scenario's own rewards).
#pragma once

#include <cstdint>
#include <vector>

#include "learner/exploration.h"
#include "learner/learner.h"
#include "learner/q_table.h"
#include "learner/shaping.h"

namespace skyroute {

class TabularLearner : public Learner {
 public:
  int greedyAction(const Observation& observation) const override {
    return q_.greedyAction(encoder_.encode(observation));
  }
  std::vector<double> stateValues() const override;
  const QTable& qTable() const { return q_; }
  const std::vector<double>* sharedValues() const override { return &q_.values(); }
  void adoptValues(const std::vector<std::uint32_t>& entries,
                   const std::vector<double>& values) override;

 protected:
  TabularLearner(const LearningSpec& spec, StateEncoder encoder, int actions, std::uint64_t seed,
                 ShapingPotential shaping)
      : spec_(spec),
        encoder_(encoder),
        actions_(actions),
        shaping_(shaping),
        q_(encoder.stateCount(), actions, spec.q_init),
        policy_(seed, "learner.exploration") {}

  LearningSpec spec_;
  StateEncoder encoder_;
  int actions_;
  ShapingPotential shaping_;
  QTable q_;
  // One exploration stream for the learner: with several environments their draws
  // interleave in the fixed order the environments are stepped.
  EpsilonGreedy policy_;
};

}  // namespace skyroute
