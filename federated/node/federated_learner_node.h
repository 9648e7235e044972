// A federation's learner as a process (skyroute-learner --learners K --learner-index k,
// as `launch --learners K` starts it; README "Learning as a federation"): learner k of
// every federation of the run (each algorithm and seed, in the run's order), flying its
// own environments in this process on the channel's radio map. Every round it publishes
// its update on skyroute_model_update and takes up the aggregator's fleet model from
// skyroute_fleet_model, the same calls trainFederated makes, so a run gives the in-process
// bits whatever the hosts. Its runs go out on the policy topic (learner 1 adds the exact
// optimum); then it says "finished" and waits for the aggregator's shutdown. With
// --poison (a test helper) it lies in every update (federated/poisoning.h).
#pragma once

#include <optional>

#include "common/lockstep.h"
#include "common/rng.h"
#include "federated/node/federation_messages.h"
#include "federated/poisoning.h"
#include "sim_world/grid_world.h"
#include "transport/process_node.h"

namespace skyroute {

class FederatedLearner;

class FederatedLearnerNode : public ProcessNode {
 public:
  explicit FederatedLearnerNode(const ProcessOptions& options);

 private:
  int serve() override;
  int waitForPeers();
  // Learner index_ of federation `federation`, trained to its end into `out`.
  int train(std::uint32_t federation, const LearnerSlot& job, const GridWorld& world,
            RunResult& out);
  int exchange(std::uint32_t federation, std::uint32_t round, FederatedLearner& learner,
               bool& federation_done);
  void publishCurve(const LearnerSlot& slot, const FederatedLearner& learner, int& published);
  int publishResults(const std::vector<RunResult>& results);
  void onFleetModel(const msg::FederatedUpdate& m);

  const RunSpec run_;
  const std::uint32_t index_;
  const std::vector<LearnerSlot> federations_;
  std::optional<Poison> poison_;  // --poison: a liar, for the robustness tests
  Rng poison_rng_;
  std::optional<FederationMessage> fleet_;  // the fleet model of the round awaited
  std::uint32_t awaited_federation_ = 0, awaited_round_ = 0;
  eprosima::fastdds::dds::DataWriter* scenario_writer_ = nullptr;  // learner 1's
  eprosima::fastdds::dds::DataWriter* update_writer_;
  eprosima::fastdds::dds::DataReader* fleet_reader_;
  eprosima::fastdds::dds::DataWriter* stats_writer_;
  eprosima::fastdds::dds::DataWriter* policy_writer_;
  long long updates_sent_ = 0, update_bytes_ = 0, policies_sent_ = 0;
};

}  // namespace skyroute
