// The aggregator of federated training as a process (skyroute-aggregator, as `launch
// --learners K` starts it, swappable as the channel is: --aggregator-exe): for every
// federation of the run in the run's order, takes each round's K updates from
// skyroute_model_update, hands them to the Aggregator in learner order (so the fleet's
// values are those of trainFederated, bit for bit, whatever order the topic delivered
// them in), and publishes the fleet model on skyroute_fleet_model; an update the
// Aggregator refuses (wrong shape, round or a value not finite) is counted, logged and
// dropped. Once every learner has said "finished" it ends the run (shutdown). A learner
// that sends nothing for --timeout is named, and the run aborted.
#pragma once

#include <map>
#include <optional>

#include "common/lockstep.h"
#include "federated/node/federation_messages.h"
#include "sim_world/grid_world.h"
#include "transport/process_node.h"

namespace skyroute {

class AggregatorNode : public ProcessNode {
 public:
  explicit AggregatorNode(const ProcessOptions& options);

 private:
  int serve() override;
  int aggregate(std::uint32_t federation, const LearnerSlot& job, const GridWorld& world);
  void onUpdate(const msg::FederatedUpdate& m);
  // The learners of `federation` whose update of `round` has not come.
  std::string missing(std::uint32_t federation, std::uint32_t round) const;

  const RunSpec run_;
  const std::uint32_t learners_;
  const std::vector<LearnerSlot> federations_;
  // Updates not yet aggregated, by (federation, round), then by learner.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::map<std::uint32_t, FederationMessage>>
      pending_;
  std::uint32_t federation_ = 0, round_ = 0;  // the round being gathered
  eprosima::fastdds::dds::DataWriter* fleet_writer_;
  long long rounds_ = 0, update_bytes_ = 0, fleet_bytes_ = 0, dropped_ = 0;
};

}  // namespace skyroute
