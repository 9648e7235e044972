// A world process of a fleet flown by processes (skyroute-world --fleet, docs/fleet.md
// "Distributed"): takes the fleet's plan and flies its share of the UAVs (UAV u flies
// in world process u mod --worlds), sample by sample at fleet.network.sample_s: it
// publishes the state each of its UAVs is over (planner/fleet_network.h's stateAt, as
// the in-process flight samples it) where it changed, then how many changed, and goes on to the
// next sample once the channel has solved the network of this one, until the channel ends the run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/scenario.h"
#include "idl/skyroute_fleetPubSubTypes.h"
#include "transport/fleet_messages.h"
#include "transport/process_node.h"

namespace skyroute {

class FleetWorldNode : public ProcessNode {
 public:
  explicit FleetWorldNode(const ProcessOptions& options);

 private:
  int serve() override;
  void onPlan(const msg::FleetPlan& m);
  void onSites(const msg::FleetSites& m);
  // This process's UAVs' states at `sample`; false when a send failed.
  bool publishStates(std::uint32_t sample);

  const Scenario scenario_;
  std::optional<FleetFlight> plan_;
  std::uint32_t sample_ = 0;  // the sample whose states are out
  bool flying_ = false;
  bool send_failed_ = false;
  std::size_t flown_ = 0;        // UAV samples in the air
  std::size_t changes_ = 0;      // states sent
  std::vector<int> sent_state_;  // per UAV, the state last sent (-1 before any)
  eprosima::fastdds::dds::DataWriter* state_writer_;
  eprosima::fastdds::dds::DataWriter* sent_writer_;
};

}  // namespace skyroute
