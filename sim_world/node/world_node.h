// The world process (skyroute-world): takes the radio map from the channel, then for
// every action batch asks the channel about the cells the moves lead to (or, when the
// channel says its answers are the map's, answers that itself) and answers with the
// batch of observations, until the run's shutdown.
#pragma once

#include <optional>

#include "sim_world/world_batch.h"
#include "transport/process_node.h"

namespace skyroute {

class WorldNode : public ProcessNode {
 public:
  explicit WorldNode(const ProcessOptions& options);

 private:
  int serve() override;
  void onAction(const msg::ActionBatch& m);
  void onLinkReport(const msg::LinkReport& m);
  // The tick's observations from the links `report` gives (the channel's, or the map's).
  void sendObservations(const LinkReport& report);

  const RunSpec run_;
  std::optional<WorldBatch> worlds_;  // once the radio map is here
  eprosima::fastdds::dds::DataWriter* query_writer_;
  eprosima::fastdds::dds::DataWriter* observation_writer_;
  std::uint32_t next_action_tick_ = 0;
  bool query_pending_ = false;  // a link query is out, its report not yet in
  std::uint32_t pending_tick_ = 0;
  long long steps_ = 0;
};

}  // namespace skyroute
