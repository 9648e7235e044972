#include "learner/tabular_learner.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

void TabularLearner::adoptValues(const std::vector<double>& values) {
  if (values.size() != q_.values().size()) {
    throw std::invalid_argument("a table of " + std::to_string(values.size()) +
                                " values taken up by a learner of " +
                                std::to_string(q_.values().size()));
  }
  q_.assign(values);
}

}  // namespace skyroute
