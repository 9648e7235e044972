// How each learner of the algorithm table (common/algorithm_table.h) is built: the
// tabular learners from this library, the deep ones from the deep learners' module
// (learner/deep_module.h), opened only when one of them is asked for.
#pragma once

#include <cstdint>
#include <functional>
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

// A learner defined by the program at run time (a Python class behind
// skyroute.LearnerNode or skyroute.train, python/): makeLearner builds it by its name
// and checkLearners accepts the name, as for a row of the algorithm table. Throws
// UsageError for a name of the table or one that is not a result key ([a-z][a-z0-9_]*).
using LearnerMaker = std::function<std::unique_ptr<Learner>(const LearnerSetup&)>;
void registerLearner(const std::string& name, LearnerMaker make);
// Forgets every registered learner (what they hold must go before the program's end).
void clearRegisteredLearners();

// Which names, beyond the table's and the registered ones, a run accepts: none, or any
// result key for a learner process of the user's own (launch --learner-exe), which
// itself refuses a name it does not serve.
enum class OtherLearners { kRefused, kServedByLearnerExe };

// What a run of learner `name` holds beyond its Q-table: a learned model of `states`
// encoded states, or a deep learner's networks and replay memory over `world_states`
// (asked of the deep module, which this opens); 0 for none.
std::uint64_t learnerModelBytes(const std::string& name, const Scenario& scenario,
                                std::uint64_t states, int world_states, int actions);

// checkAlgorithmNames, then what every named learner needs before a run starts: the deep
// learners' module opened and the scenario's learning.deep block read by it. Throws
// UsageError naming the module, or ConfigError naming the key.
void checkLearners(const std::vector<std::string>& names, const Scenario& scenario,
                   OtherLearners others = OtherLearners::kRefused);

}  // namespace skyroute
