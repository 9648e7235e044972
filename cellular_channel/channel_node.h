// The channel process (skyroute-channel): builds the scenario's channel model, publishes
// its radio map (transient-local, so late joiners get it) and answers every link query
// of the lockstep cycle until the run's shutdown.
#pragma once

#include "transport/process_options.h"

namespace skyroute {

int runChannelNode(const ProcessOptions& options);

}  // namespace skyroute
