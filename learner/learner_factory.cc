// The registry of learners by the name given in --algo.
#include "common/error.h"
#include "learner/td_learner.h"

namespace skyroute {

std::vector<std::string> learnerNames() {
  return {"qlearning", "sarsa", "expected_sarsa"};
}

std::unique_ptr<Learner> makeLearner(const std::string& name, const LearningSpec& spec,
                                     const GridWorld& world, std::uint64_t seed, int envs) {
  const StateEncoder encoder(spec.state, world.cellCount(), world.actionCount());
  TdTarget target;
  if (name == "qlearning") {
    target = TdTarget::kQLearning;
  } else if (name == "sarsa") {
    target = TdTarget::kSarsa;
  } else if (name == "expected_sarsa") {
    target = TdTarget::kExpectedSarsa;
  } else {
    throw UsageError("unknown learner '" + name + "'");
  }
  return std::make_unique<TdLearner>(target, spec, encoder, world.actionCount(), seed, envs);
}

}  // namespace skyroute
