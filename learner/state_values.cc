#include "learner/state_values.h"

#include <algorithm>

namespace skyroute {

std::vector<double> greedyStateValues(const QTable& q, const StateEncoder& encoder,
                                      const ShapingPotential& shaping) {
  std::vector<double> values(static_cast<std::size_t>(encoder.worldStates()));
  const int per_state = encoder.statesPerWorldState();
  for (int s = 0; s < encoder.worldStates(); ++s) {
    double best = q.maxValue(s * per_state);
    for (int h = 1; h < per_state; ++h) best = std::max(best, q.maxValue(s * per_state + h));
    values[static_cast<std::size_t>(s)] = best + shaping.atState(s);
  }
  return values;
}

}  // namespace skyroute
