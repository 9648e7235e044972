#include "learner/algorithms.h"

#include <algorithm>

#include "common/error.h"
#include "common/run_result.h"

namespace skyroute {

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> registry = {
      {"qlearning", "Q-learning", 0, TdTarget::kQLearning},
      {"sarsa", "SARSA", 1, TdTarget::kSarsa},
      {"expected_sarsa", "Expected SARSA", 2, TdTarget::kExpectedSarsa},
      {"qlambda", "Watkins Q(lambda)", 3, TdTarget::kWatkinsQLambda},
      {"sarsa_lambda", "SARSA(lambda)", 4, TdTarget::kSarsaLambda},
      {kOptimalName, "exact optimum", -1, std::nullopt},
  };
  return registry;
}

const Algorithm* findAlgorithm(const std::string& name) {
  for (const Algorithm& a : algorithms())
    if (name == a.name) return &a;
  return nullptr;
}

const Algorithm& algorithmOf(TdTarget target) {
  for (const Algorithm& a : algorithms())
    if (a.td_target == target) return a;
  throw std::logic_error("a TD target without a registry entry");
}

std::vector<std::string> algorithmNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms()) names.push_back(a.name);
  return names;
}

std::vector<std::string> learnerNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : algorithms())
    if (a.td_target) names.push_back(a.name);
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

std::unique_ptr<Learner> makeLearner(const std::string& name, const LearningSpec& spec,
                                     const GridWorld& world, std::uint64_t seed, int envs) {
  const Algorithm* a = findAlgorithm(name);
  if (!a || !a->td_target) throw UsageError("unknown learner '" + name + "'");
  const StateEncoder encoder(spec.state, world.stateCount(), world.actionCount());
  return std::make_unique<TdLearner>(*a->td_target, spec, encoder, world.actionCount(), seed, envs);
}

}  // namespace skyroute
