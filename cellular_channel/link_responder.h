// The channel side of the lockstep protocol: answers a batch of link queries from the
// radio map the channel model produced.
#pragma once

#include "common/lockstep.h"
#include "common/radio_map.h"

namespace skyroute {

// Throws std::invalid_argument for a cell outside the grid.
LinkReport answerLinkQuery(const LinkQuery& query, const RadioMap& radio);

}  // namespace skyroute
