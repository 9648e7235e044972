// A participant that tries to get into a secured run, for tests/netns/netns_secure_test.sh:
//
//   netns_probe stranger DOMAIN SECONDS
//     no certificate: listens on the lockstep, scenario and policy topics and counts
//     the endpoints it discovers and the samples it receives; exits 0 when both are 0.
//   netns_probe intruder DIR ROLE DOMAIN RUN_ID SECONDS
//     a valid certificate of ROLE, whose permissions do not grant skyroute_action: asks
//     for an action writer; exits 0 when it is refused (naming the topic), else writes
//     actions of RUN_ID for SECONDS and exits 1.
// The QoS profile comes from $SKYROUTE_QOS, as for the processes it probes.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "common/error.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace dds = eprosima::fastdds::dds;

// Counts the endpoints of other participants (Fast DDS also reports the own ones).
class DiscoveryCount : public dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    count(participant, info.info.guid(), info.info.topicName().to_string());
  }
  void on_subscriber_discovery(dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    count(participant, info.info.guid(), info.info.topicName().to_string());
  }
  std::atomic<int> endpoints{0};

 private:
  void count(dds::DomainParticipant* participant, const eprosima::fastrtps::rtps::GUID_t& guid,
             const std::string& topic_name) {
    if (guid.guidPrefix == participant->guid().guidPrefix) return;
    ++endpoints;
    std::cout << "stranger: discovered an endpoint on " << topic_name << "\n";
  }
};

int stranger(int domain, double seconds) {
  DiscoveryCount discovered;
  DdsNode node("netns-stranger", domain, qosFilePath(), &discovered);
  auto* actions = node.makeReader<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  auto* observations =
      node.makeReader<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
  auto* scenarios =
      node.makeReader<msg::ScenarioTextPubSubType>(topic::kScenario, profile::kLatched);
  auto* policies = node.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
  long samples = 0;
  const auto count = [&samples](const auto&, const auto&) { ++samples; };
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    takeAll<msg::ActionBatch>(actions, count);
    takeAll<msg::ObservationBatch>(observations, count);
    takeAll<msg::ScenarioText>(scenarios, count);
    takeAll<msg::Policy>(policies, count);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::cout << "stranger: discovered " << discovered.endpoints.load() << " endpoints, received "
            << samples << " samples\n";
  return discovered.endpoints.load() == 0 && samples == 0 ? 0 : 1;
}

int intruder(const std::string& dir, const std::string& role, int domain, const std::string& run_id,
             double seconds) {
  DdsNode node("netns-intruder", domain, qosFilePath(), nullptr, run_id, {dir, role});
  dds::DataWriter* writer = nullptr;
  try {
    writer = node.makeWriter<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  } catch (const UsageError& e) {
    std::cout << "intruder: refused: " << e.what() << "\n";
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));  // and stays on
    return 0;
  }
  std::cout << "intruder: got an action writer; writing into " << run_id << "\n";
  msg::ActionBatch bogus;
  bogus.run_id(run_id);
  bogus.actions({0});
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::uint32_t tick = 0; std::chrono::steady_clock::now() < end; ++tick) {
    bogus.tick(tick);
    writer->write(&bogus);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return 1;
}

}  // namespace
}  // namespace skyroute

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "stranger" && argc == 4)
      return skyroute::stranger(std::stoi(argv[2]), std::stod(argv[3]));
    if (mode == "intruder" && argc == 7)
      return skyroute::intruder(argv[2], argv[3], std::stoi(argv[4]), argv[5], std::stod(argv[6]));
  } catch (const std::exception& e) {
    std::cerr << "netns_probe: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "usage: netns_probe stranger DOMAIN SECONDS\n"
               "       netns_probe intruder DIR ROLE DOMAIN RUN_ID SECONDS\n";
  return mode == "--help" ? 0 : 2;
}
