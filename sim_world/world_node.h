// The world process (skyroute-world): takes the radio map from the channel, then for
// every action batch asks the channel about the cells the moves lead to and answers
// with the batch of observations, until the run's shutdown.
#pragma once

#include "transport/process_options.h"

namespace skyroute {

int runWorldNode(const ProcessOptions& options);

}  // namespace skyroute
