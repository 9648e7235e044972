// The channel process of a fleet flown by processes (skyroute-channel --fleet,
// docs/fleet.md "Distributed"): takes the fleet's plan, then at every sample gathers
// the UAVs' states that changed from the world processes (one DDS instance per UAV) and
// each world's count of them (fleet_states_sent), solves the network they share there
// (cellular_channel/shared_network.h, the UAVs in the plan's order, as the in-process flight does)
// and publishes each airborne UAV's link and the sites' load and rise over thermal; after the last
// sample it ends the run.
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
  void onStatesSent(const msg::FleetStatesSent& m);
  // Per sample not yet solved: each UAV's new state (-2: unchanged, or not yet heard), and
  // per world the states heard and the count it sent (-1: not yet).
  struct Changes {
    std::vector<int> state;
    std::vector<std::uint32_t> heard;
    std::vector<long long> sent;
  };
  // The changes of `tick` (checked to be the next sample or the one after), made on first use.
  Changes& changesOf(std::uint32_t tick);
  // Whether every world's changes of `sample` are in (its count and as many states).
  bool allIn(std::uint32_t sample) const;
  // Solves and publishes every sample whose states are all in; false when a send failed.
  bool publishReadySamples();

  const Scenario scenario_;
  const std::unique_ptr<ChannelModel> model_;
  const NetworkMap network_;
  std::optional<FleetFlight> plan_;
  std::vector<msg::FleetState> early_;  // states that came before the plan
  std::vector<msg::FleetStatesSent> early_sent_;
  std::vector<int> states_;  // each UAV's state at the last sample solved (-1: not in the air)
  std::map<std::uint32_t, Changes> pending_;
  std::uint32_t next_sample_ = 0;
  std::size_t links_unacknowledged_ = 0;  // sent since every reader last acknowledged all
  bool solving_ = false;  // once every reader has matched: no sample is published before
  bool send_failed_ = false;
  eprosima::fastdds::dds::DataReader* state_reader_;
  eprosima::fastdds::dds::DataReader* sent_reader_;
  eprosima::fastdds::dds::DataWriter* link_writer_;
  eprosima::fastdds::dds::DataWriter* sites_writer_;
};

}  // namespace skyroute
