#include "learner/tabular_learner.h"

#include <algorithm>

namespace skyroute {

std::vector<double> TabularLearner::stateValues() const {
  std::vector<double> values(static_cast<std::size_t>(encoder_.worldStates()));
  const int per_state = encoder_.statesPerWorldState();
  for (int s = 0; s < encoder_.worldStates(); ++s) {
    double best = q_.maxValue(s * per_state);
    for (int h = 1; h < per_state; ++h) best = std::max(best, q_.maxValue(s * per_state + h));
    values[static_cast<std::size_t>(s)] = best + shaping_.atState(s);
  }
  return values;
}

void TabularLearner::adoptValues(const std::vector<std::uint32_t>& entries,
                                 const std::vector<double>& values) {
  for (std::size_t k = 0; k < entries.size(); ++k)
    q_.at(static_cast<int>(entries[k] / static_cast<std::uint32_t>(actions_)),
          static_cast<int>(entries[k] % static_cast<std::uint32_t>(actions_))) = values[k];
}

}  // namespace skyroute
