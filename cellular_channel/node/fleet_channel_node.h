// The channel process of a fleet flown by processes (skyroute-channel --fleet,
// docs/fleet.md "Distributed"): takes the fleet's plan, then at every sample gathers
// each UAV's state from the world processes (one DDS instance per UAV), solves the
// network they share there (cellular_channel/shared_network.h, the UAVs in the plan's
// order, as the in-process flight does) and publishes each airborne UAV's link and the
// sites' load and rise over thermal; after the last sample it ends the run.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/shared_network.h"
#include "idl/skyroute_fleetPubSubTypes.h"
#include "transport/fleet_messages.h"
#include "transport/process_node.h"

namespace skyroute {

class FleetChannelNode : public ProcessNode {
 public:
  explicit FleetChannelNode(const ProcessOptions& options);

 private:
  int serve() override;
  void onPlan(const msg::FleetPlan& m);
  void onState(const msg::FleetState& m);
  // Solves and publishes every sample whose states are all in; false when a send failed.
  bool publishReadySamples();

  const Scenario scenario_;
  const std::unique_ptr<ChannelModel> model_;
  const NetworkMap network_;
  std::optional<FleetFlight> plan_;
  std::vector<msg::FleetState> early_;  // states that came before the plan
  // Per sample not yet solved: each UAV's state (-2: not yet heard).
  std::map<std::uint32_t, std::vector<int>> pending_;
  std::map<std::uint32_t, std::size_t> heard_;
  std::uint32_t next_sample_ = 0;
  bool solving_ = false;  // once every reader has matched: no sample is published before
  bool send_failed_ = false;
  eprosima::fastdds::dds::DataReader* state_reader_;
  eprosima::fastdds::dds::DataWriter* link_writer_;
  eprosima::fastdds::dds::DataWriter* sites_writer_;
};

}  // namespace skyroute
