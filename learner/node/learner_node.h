// The learner process (skyroute-learner): publishes the scenario, waits for the radio
// map and for the world and the channel to be ready, then drives the lockstep (one
// action batch per observation batch) until every learner has used its episodes. It
// ends the run: every learner's policy and the exact optimum on the policy topic, then
// `shutdown` on the control topic.
#pragma once

#include <chrono>
#include <optional>

#include "learner/learner_batch.h"
#include "transport/process_node.h"

namespace skyroute {

class LearnerNode : public ProcessNode {
 public:
  explicit LearnerNode(const ProcessOptions& options);

 private:
  int serve() override;
  int waitForPeers();
  int learn();
  // The policies once the launcher (and a recorder of them) subscribe; a status.
  int publishResults(const GridWorld& world_model);
  void onObservation(msg::ObservationBatch& m);
  void publishEpisodeStats(bool now);

  const RunSpec run_;
  std::optional<LearnerBatch> batch_;  // once the radio map is here
  ActionBatch actions_;                // the batch in flight
  eprosima::fastdds::dds::DataWriter* scenario_writer_;
  eprosima::fastdds::dds::DataWriter* action_writer_;
  eprosima::fastdds::dds::DataReader* observation_reader_;
  eprosima::fastdds::dds::DataWriter* stats_writer_;
  eprosima::fastdds::dds::DataWriter* policy_writer_;
  long long actions_sent_ = 0, stats_sent_ = 0, policies_sent_ = 0;
  std::chrono::steady_clock::time_point last_stats_;
};

}  // namespace skyroute
