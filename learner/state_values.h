// The state values V(s) = max_a Q(s, a) of a tabular learner on the world's states, as
// Learner::stateValues gives them: the best over the headings when states carry one, and
// with the shaping potential added back (learner/shaping.h), so the values are on the
// scenario's own rewards.
#pragma once

#include <vector>

#include "common/q_table.h"
#include "learner/learner.h"
#include "learner/shaping.h"

namespace skyroute {

std::vector<double> greedyStateValues(const QTable& q, const StateEncoder& encoder,
                                      const ShapingPotential& shaping);

}  // namespace skyroute
