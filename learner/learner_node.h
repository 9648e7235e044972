// The learner process (skyroute-learner): drives the run. It trains every learner of
// the run (algorithm x seed, with parallel_envs environments each) as one lockstep
// batch against the world process, publishes the learning curve as it grows
// (episode_stats), every final policy and the exact optimum (policy), then shuts the
// run down.
#pragma once

#include "transport/process_options.h"

namespace skyroute {

int runLearnerNode(const ProcessOptions& options);

}  // namespace skyroute
