// Federated training's topics (idl/skyroute_federation.idl) as plain data: a learner's
// update of one round of one federation on skyroute_model_update, the aggregator's fleet
// model of it on skyroute_fleet_model. The update's bytes are checked where they are
// taken up (federated/model_update.h's decodeUpdate); here only what says whose and which
// round, so a sample from no learner of the run is counted and dropped (BadMessage).
#pragma once

#include <cstdint>
#include <string>

#include "idl/skyroute_federation.h"

namespace skyroute {

struct FederationMessage {
  std::uint32_t federation = 0;  // the run's federations: learnerSlots(algorithms, seeds)
  std::uint32_t learner = 0;     // a learner's index, or kFleet for the fleet model
  std::uint32_t round = 0;
  bool done = false;  // a learner's: its episodes are flown; the fleet's: every learner's are
  std::string update;
};

msg::FederatedUpdate toMsg(const std::string& run_id, const FederationMessage& m);
// Throws BadMessage unless the sender is a learner below `learners` (or, with
// `from_fleet`, the aggregator) and the federation one of the run's `federations`.
FederationMessage fromMsg(const msg::FederatedUpdate& m, std::uint32_t learners,
                          std::uint32_t federations, bool from_fleet);

}  // namespace skyroute
