#include "common/algorithm_table.h"

#include <algorithm>

#include "common/error.h"
#include "common/run_result.h"

namespace skyroute {

const std::vector<AlgorithmRow>& algorithmTable() {
  static const std::vector<AlgorithmRow> table = {
      {"qlearning", "Q-learning", 0, AlgorithmKind::kTabular},
      {"sarsa", "SARSA", 1, AlgorithmKind::kTabular},
      {"expected_sarsa", "Expected SARSA", 2, AlgorithmKind::kTabular},
      {"qlambda", "Watkins Q(lambda)", 3, AlgorithmKind::kTabular},
      {"sarsa_lambda", "SARSA(lambda)", 4, AlgorithmKind::kTabular},
      {"dyna_q", "Dyna-Q", 5, AlgorithmKind::kTabular},
      {"prioritized_sweeping", "prioritised sweeping", 6, AlgorithmKind::kTabular},
      {"dqn", "DQN", 8, AlgorithmKind::kDeep},
      {"ppo", "PPO", 9, AlgorithmKind::kDeep},
      {kOptimalName, "exact optimum", -1, AlgorithmKind::kPlanner},
  };
  return table;
}

const AlgorithmRow* findAlgorithm(const std::string& name) {
  for (const AlgorithmRow& a : algorithmTable())
    if (name == a.name) return &a;
  return nullptr;
}

std::vector<std::string> algorithmNames() {
  std::vector<std::string> names;
  for (const AlgorithmRow& a : algorithmTable()) names.push_back(a.name);
  return names;
}

std::vector<std::string> learnerNames() {
  std::vector<std::string> names;
  for (const AlgorithmRow& a : algorithmTable())
    if (a.kind != AlgorithmKind::kPlanner) names.push_back(a.name);
  return names;
}

bool isResultKey(const std::string& name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

void checkAlgorithmNames(const std::vector<std::string>& names,
                         const std::function<bool(const std::string&)>& known_elsewhere) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    // Two runs under one name would share their results' keys.
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
        names.begin() + static_cast<long>(i)) {
      throw UsageError("algorithm '" + names[i] + "' is given twice");
    }
  }
  for (const auto& name : names) {
    if (findAlgorithm(name) || (known_elsewhere && known_elsewhere(name))) continue;
    std::string list;
    for (const auto& known : algorithmNames()) list += (list.empty() ? "" : ", ") + known;
    throw UsageError("unknown algorithm '" + name + "' (known: " + list + ")");
  }
}

std::string displayName(const std::string& name) {
  const AlgorithmRow* a = findAlgorithm(name);
  return a ? a->display_name : name;
}

int colourOf(const std::string& name) {
  const AlgorithmRow* a = findAlgorithm(name);
  return a ? a->colour : kOtherLearnerColour;
}

}  // namespace skyroute
