// The channel process (skyroute-channel): builds the scenario's channel model, publishes
// its radio map (transient-local, so late joiners get it), saying that its answers are
// the map's (the world then answers the link queries itself: one round trip a tick
// instead of two), or with --answer-every-query answers every link query of the
// lockstep cycle, until the run's shutdown.
#pragma once

#include <memory>

#include "cellular_channel/channel_model.h"
#include "transport/process_node.h"

namespace skyroute {

class ChannelNode : public ProcessNode {
 public:
  explicit ChannelNode(const ProcessOptions& options);

 private:
  int serve() override;
  void onLinkQuery(const msg::LinkQuery& m);

  const Scenario scenario_;
  const std::unique_ptr<ChannelModel> model_;
  const RadioMap radio_map_;
  eprosima::fastdds::dds::DataWriter* radio_writer_;
  eprosima::fastdds::dds::DataWriter* report_writer_;
  long long answered_ = 0;
};

}  // namespace skyroute
