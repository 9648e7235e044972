// The lockstep protocol run in one process: the learners' batch of actions, the world's
// link queries, the channel's reports and the world's observations passed by hand, the
// same batches the distributed processes exchange over DDS.
#pragma once

#include <atomic>
#include <vector>

#include "common/radio_map.h"
#include "common/scenario.h"
#include "learner/learner_batch.h"

namespace skyroute {

std::vector<RunResult> runLockstepInProcess(const Scenario& scenario, const RadioMap& radio,
                                            const std::vector<LearnerSlot>& learners,
                                            int parallel_envs,
                                            std::atomic<long long>* episodes_done = nullptr);

}  // namespace skyroute
