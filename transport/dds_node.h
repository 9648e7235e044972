// A process's DDS participant and the endpoints it creates, all from the named profiles
// of skyroute_qos.xml (QoS lives in that file, not in code), plus small helpers to wait
// for peers and for data. Follows the Fast DDS examples' skeleton: the constructor
// creates the entities and throws on failure, the destructor deletes them.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "transport/participant_security.h"
#include "transport/run_filter.h"
#include "transport/topics.h"

namespace skyroute {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The profile file: `override` if given, else $SKYROUTE_QOS, else the copy next to the
// executable, else the one of the build tree.
std::string qosFilePath(const std::string& override_path = "");

// How long a silent peer is waited for on one host: a stopped or lost process is named
// this soon (the profile's leaseDuration says the same).
inline constexpr std::chrono::milliseconds kDefaultPeerTimeout{3000};
// The default when processes run on other hosts, where a network may pause for longer.
inline constexpr std::chrono::milliseconds kDefaultHostsPeerTimeout{10000};

class DdsNode {
 public:
  // `listener` (optional, not owned, must outlive the node) hears the participant's
  // discovery from its first moment. `run_id` goes into the participant's user data, so
  // the launcher watches the processes of its run and no stranger of the same name.
  // With `security` enabled the participant authenticates as its role, and an endpoint
  // the role's permissions do not grant is refused with a UsageError naming the topic.
  // `lease`: how long the peers keep this participant while they hear nothing of it
  // (the run's --peer-timeout; a partition shorter than it loses no sample).
  DdsNode(const std::string& participant_name, int domain, const std::string& qos_file,
          eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr,
          const std::string& run_id = "", const ParticipantSecurity& security = {},
          std::chrono::milliseconds lease = kDefaultPeerTimeout);
  ~DdsNode();
  DdsNode(const DdsNode&) = delete;
  DdsNode& operator=(const DdsNode&) = delete;

  template <class PubSubType>
  eprosima::fastdds::dds::DataWriter* makeWriter(const std::string& topic_name,
                                                 const char* profile_name) {
    return makeWriter(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubType()),
                      profile_name);
  }

  template <class PubSubType>
  eprosima::fastdds::dds::DataReader* makeReader(const std::string& topic_name,
                                                 const char* profile_name) {
    auto* topic = topicFor(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    auto* reader = subscriber_->create_datareader_with_profile(topic, profile_name);
    if (!reader) throwEndpointRefused("read", "reader", topic_name);
    return reader;
  }

  // A reader that takes only the samples of `run_id` (transport/run_filter.h): samples of
  // other runs are dropped before they reach its history, and counted (foreignSamples).
  template <class PubSubType>
  eprosima::fastdds::dds::DataReader* makeRunReader(const std::string& topic_name,
                                                    const char* profile_name,
                                                    const std::string& run_id) {
    return makeRunReader(topic_name, eprosima::fastdds::dds::TypeSupport(new PubSubType()),
                         profile_name, run_id);
  }
  eprosima::fastdds::dds::DataReader* makeRunReader(const std::string& topic_name,
                                                    eprosima::fastdds::dds::TypeSupport type,
                                                    const char* profile_name,
                                                    const std::string& run_id);
  // What the run readers have dropped so far, per reader.
  std::vector<ForeignSamples> foreignSamples() const { return run_filter_.foreignSamples(); }

  // Endpoints of a type known only at run time (RawType).
  eprosima::fastdds::dds::DataWriter* makeWriter(const std::string& topic_name,
                                                 eprosima::fastdds::dds::TypeSupport type,
                                                 const char* profile_name);
  eprosima::fastdds::dds::DataReader* makeReader(const std::string& topic_name,
                                                 eprosima::fastdds::dds::TypeSupport type,
                                                 const char* profile_name);

  // Deletes a writer this node made: its readers see it leave.
  void deleteWriter(eprosima::fastdds::dds::DataWriter* writer) {
    publisher_->delete_datawriter(writer);
  }

  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  eprosima::fastdds::dds::Topic* topicFor(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);
  // Why an endpoint could not be made: the permissions when secured, else Fast DDS.
  [[noreturn]] void throwEndpointRefused(const char* verb, const char* entity,
                                         const std::string& topic_name) const;

  ParticipantSecurity security_;

  RunIdFilterFactory run_filter_;  // outlives the participant, which uses it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// Blocks until data arrives on any attached reader, `timeout` passes or `stop` is set
// (checked every 100 ms, so a signal ends the wait promptly).
class DataWaiter {
 public:
  void attach(eprosima::fastdds::dds::DataReader* reader);
  ~DataWaiter();
  // True when some reader may have data.
  bool wait(std::chrono::milliseconds timeout, const std::atomic<bool>& stop);

 private:
  eprosima::fastdds::dds::WaitSet waitset_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
};

// Waits until the writer (reader) has matched at least `count` peers. False on timeout
// or stop.
bool waitForReaders(eprosima::fastdds::dds::DataWriter* writer, int count,
                    std::chrono::milliseconds timeout, const std::atomic<bool>& stop);
bool waitForWriters(eprosima::fastdds::dds::DataReader* reader, int count,
                    std::chrono::milliseconds timeout, const std::atomic<bool>& stop);

// What a participant of `run_id` announces in its user data (see DdsNode): the id, or
// when secured a digest of it, as participant announcements (SPDP) are never encrypted
// (DDS Security 1.1, 7.4.1.3) and the run's id is not to cross the network in clear.
std::string announcedRunTag(const std::string& run_id, bool secured);
// What a discovered participant announced in its user data.
std::string runIdOf(const eprosima::fastdds::dds::UserDataQosPolicy& user_data);

// The writer's GUID as text, to say where a bad message came from.
std::string guidText(const eprosima::fastdds::dds::SampleInfo& info);

}  // namespace skyroute

namespace skyroute {

// Takes every waiting valid sample of `reader` and hands it to fn(sample, info); the
// sample is fn's to move from.
template <class Message, class Fn>
void takeAll(eprosima::fastdds::dds::DataReader* reader, Fn&& fn) {
  Message sample;
  eprosima::fastdds::dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) fn(sample, info);
  }
}

}  // namespace skyroute
