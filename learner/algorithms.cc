#include "learner/algorithms.h"

#include <algorithm>

#include "common/error.h"
#include "common/run_result.h"
#include "learner/model_based_learner.h"
#include "learner/td_learner.h"
#ifdef SKYROUTE_HAVE_TORCH
#include "learner/dqn_learner.h"
#include "learner/ppo_learner.h"
#endif

namespace skyroute {
namespace {

StateEncoder encoderFor(const LearnerSetup& s) {
  return StateEncoder(s.scenario.learning.state, s.world.stateCount(), s.world.actionCount());
}

template <TdTarget target>
std::unique_ptr<Learner> makeTd(const LearnerSetup& s) {
  return std::make_unique<TdLearner>(target, s.scenario.learning, encoderFor(s),
                                     s.world.actionCount(), s.seed, s.envs,
                                     ShapingPotential(s.scenario));
}

template <Planning planning>
std::unique_ptr<Learner> makeModelBased(const LearnerSetup& s) {
  std::optional<PredictedModel> predicted;
  if (s.scenario.learning.model == ModelKind::kPredicted) predicted.emplace(s.scenario);
  return std::make_unique<ModelBasedLearner>(planning, s.scenario.learning, encoderFor(s),
                                             s.world.actionCount(), s.seed, s.envs,
                                             ShapingPotential(s.scenario), std::move(predicted));
}

template <typename DeepLearner>
std::unique_ptr<Learner> makeDeep(const LearnerSetup& s) {
  return std::make_unique<DeepLearner>(s.scenario, s.world.stateCount(), s.world.actionCount(),
                                       s.seed, s.envs);
}

}  // namespace

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> registry = {
      {"qlearning", "Q-learning", 0, makeTd<TdTarget::kQLearning>},
      {"sarsa", "SARSA", 1, makeTd<TdTarget::kSarsa>},
      {"expected_sarsa", "Expected SARSA", 2, makeTd<TdTarget::kExpectedSarsa>},
      {"qlambda", "Watkins Q(lambda)", 3, makeTd<TdTarget::kWatkinsQLambda>},
      {"sarsa_lambda", "SARSA(lambda)", 4, makeTd<TdTarget::kSarsaLambda>},
      {"dyna_q", "Dyna-Q", 5, makeModelBased<Planning::kDynaQ>,
       ModelBasedLearner::bytesFor<Planning::kDynaQ>},
      {"prioritized_sweeping", "prioritised sweeping", 6,
       makeModelBased<Planning::kPrioritizedSweeping>,
       ModelBasedLearner::bytesFor<Planning::kPrioritizedSweeping>},
#ifdef SKYROUTE_HAVE_TORCH
      {"dqn", "DQN", 8, makeDeep<DqnLearner>},
      {"ppo", "PPO", 9, makeDeep<PpoLearner>},
#endif
      {kOptimalName, "exact optimum", -1, nullptr},
  };
  return registry;
}

const Algorithm* findAlgorithm(const std::string& name) {
  for (const Algorithm& a : algorithms())
    if (name == a.name) return &a;
  return nullptr;
}

std::vector<std::string> algorithmNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.push_back(a.name);
  return names;
}

std::vector<std::string> learnerNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms())
    if (a.make) names.push_back(a.name);
  return names;
}

void checkAlgorithmNames(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    // Two runs under one name would share their results' keys.
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
        names.begin() + static_cast<long>(i)) {
      throw UsageError("algorithm '" + names[i] + "' is given twice");
    }
  }
  for (const auto& name : names) {
    if (findAlgorithm(name)) continue;
    std::string list;
    for (const auto& known : algorithmNames()) list += (list.empty() ? "" : ", ") + known;
    throw UsageError("unknown algorithm '" + name + "' (known: " + list + ")");
  }
}

std::string displayName(const std::string& name) {
  const Algorithm* a = findAlgorithm(name);
  return a ? a->display_name : name;
}

int colourOf(const std::string& name) {
  const Algorithm* a = findAlgorithm(name);
  return a ? a->colour : -1;
}

std::unique_ptr<Learner> makeLearner(const std::string& name, const Scenario& scenario,
                                     const GridWorld& world, std::uint64_t seed, int envs) {
  const Algorithm* a = findAlgorithm(name);
  if (!a || !a->make) throw UsageError("unknown learner '" + name + "'");
  return a->make(LearnerSetup{scenario, world, seed, envs});
}

}  // namespace skyroute
