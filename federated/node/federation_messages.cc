#include "federated/node/federation_messages.h"

#include "federated/model_update.h"
#include "transport/messages.h"

namespace skyroute {

msg::FederatedUpdate toMsg(const std::string& run_id, const FederationMessage& m) {
  msg::FederatedUpdate out;
  out.run_id(run_id);
  out.federation(m.federation);
  out.learner(m.learner);
  out.round(m.round);
  out.done(m.done);
  out.update().assign(m.update.begin(), m.update.end());
  return out;
}

FederationMessage fromMsg(const msg::FederatedUpdate& m, std::uint32_t learners,
                          std::uint32_t federations, bool from_fleet) {
  if (from_fleet ? m.learner() != kFleet : m.learner() >= learners) {
    throw BadMessage(from_fleet ? "a fleet model not from the aggregator"
                                : "an update from learner " + std::to_string(m.learner()) +
                                      " of a federation of " + std::to_string(learners));
  }
  if (m.federation() >= federations) {
    throw BadMessage("federation " + std::to_string(m.federation()) + " of a run of " +
                     std::to_string(federations));
  }
  return {m.federation(), m.learner(), m.round(), m.done(),
          std::string(m.update().begin(), m.update().end())};
}

}  // namespace skyroute
