// How each learner of the algorithm table (common/algorithm_table.h) is built: the
// tabular learners from this library, the deep ones from the deep learners' module
// (learner/deep_module.h), opened only when one of them is asked for.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/algorithm_table.h"
#include "learner/learner.h"

namespace skyroute {

// Throws UsageError for a name that is not a learner, or a deep learner whose module
// cannot be opened; ConfigError for a bad learning.deep block.
std::unique_ptr<Learner> makeLearner(const std::string& name, const Scenario& scenario,
                                     const GridWorld& world, std::uint64_t seed, int envs = 1);

// What a run of learner `name` holds beyond its Q-table: a learned model of `states`
// encoded states, or a deep learner's networks and replay memory over `world_states`
// (asked of the deep module, which this opens); 0 for none.
std::uint64_t learnerModelBytes(const std::string& name, const Scenario& scenario,
                                std::uint64_t states, int world_states, int actions);

// checkAlgorithmNames, then what every named learner needs before a run starts: the deep
// learners' module opened and the scenario's learning.deep block read by it. Throws
// UsageError naming the module, or ConfigError naming the key.
void checkLearners(const std::vector<std::string>& names, const Scenario& scenario);

}  // namespace skyroute
