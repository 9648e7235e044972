#include "transport/dds_node.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "common/error.h"
#include "common/rng.h"

namespace skyroute {

namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::string qosFilePath(const std::string& override_path) {
  if (!override_path.empty()) return override_path;
  if (const char* env = std::getenv("SKYROUTE_QOS"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = exe.parent_path() / "skyroute_qos.xml";
    if (std::filesystem::exists(beside)) return beside.string();
  }
  return SKYROUTE_QOS_INSTALLED;
}

DdsNode::DdsNode(const std::string& participant_name, int domain, const std::string& qos_file,
                 dds::DomainParticipantListener* listener, const std::string& run_id,
                 const ParticipantSecurity& security, std::chrono::milliseconds lease)
    : security_(security) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(qos_file) != ReturnCode::RETCODE_OK) {
    throw DdsError("cannot load the QoS profiles from " + qos_file);
  }
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("skyroute_participant", qos) !=
      ReturnCode::RETCODE_OK) {
    throw DdsError("no participant profile 'skyroute_participant' in " + qos_file);
  }
  qos.name(participant_name);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration =
      eprosima::fastrtps::Duration_t(std::chrono::duration<double>(lease).count());
  // Announced at least six times within the lease, so a lost announcement or two costs
  // nothing (the profile's 0.5 s for the default 3 s).
  if (discovery.leaseDuration_announcementperiod.to_ns() * 6 > discovery.leaseDuration.to_ns())
    discovery.leaseDuration_announcementperiod =
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(lease).count() / 6.0);
  // Peers tell the processes of one run from any other participant on the domain by it.
  const std::string tag = announcedRunTag(run_id, security_.enabled());
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(tag.begin(), tag.end()));
  if (security_.enabled()) {
    for (const auto& [name, value] : securityProperties(checkedRoleFiles(security_, domain)))
      qos.properties().properties().emplace_back(name, value);
  }
  // A listener given here hears every discovery, also those during the creation.
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain), qos, listener);
  if (!participant_ && security_.enabled()) {
    throw DdsError("cannot create a secured DDS participant as " + security_.role + " on domain " +
                   std::to_string(domain) + " from " + security_.directory +
                   ": the plugins refused its files (an expired certificate, a domain its "
                   "permissions do not grant, or files of two deployments; Fast DDS's log above "
                   "says which)");
  }
  if (!participant_)
    throw DdsError("cannot create a DDS participant on domain " + std::to_string(domain));
  if (participant_->register_content_filter_factory(kRunIdFilterClass, &run_filter_) !=
      ReturnCode::RETCODE_OK) {
    factory->delete_participant(participant_);
    throw DdsError("cannot register the run id filter");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create a publisher or subscriber");
  }
}

DdsNode::~DdsNode() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* DdsNode::topicFor(const std::string& name, dds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  type.register_type(participant_);
  dds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (!topic) throwEndpointRefused("use", "topic", name);
  topics_[name] = topic;
  return topic;
}

dds::DataWriter* DdsNode::makeWriter(const std::string& topic_name, dds::TypeSupport type,
                                     const char* profile_name) {
  dds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile_name, qos) != ReturnCode::RETCODE_OK)
    throw DdsError(std::string("no writer profile '") + profile_name + "'");
  // The run id filters are evaluated at the readers only. With writer-side filtering
  // (Fast DDS 2.9) a recorded run of 1024-slot batches, fragmented samples with two
  // filtered readers (the peer and the recorder), stalled at tick 132 here, as in
  // eProsima/Fast-DDS#6017; an evaluation at the reader costs a few bytes' comparison.
  qos.writer_resource_limits().reader_filters_allocation =
      eprosima::fastrtps::ResourceLimitedContainerConfig::fixed_size_configuration(0);
  auto* writer = publisher_->create_datawriter(topicFor(topic_name, type), qos);
  if (!writer) throwEndpointRefused("write", "writer", topic_name);
  return writer;
}

void DdsNode::throwEndpointRefused(const char* verb, const char* entity,
                                   const std::string& topic_name) const {
  if (security_.enabled()) {
    throw UsageError("the " + security_.role + " role may not " + verb + " " + topic_name +
                     ": its permissions (" + security_.directory + "/" + security_.role +
                     "/permissions.xml) do not grant it");
  }
  throw DdsError(std::string("cannot ") + verb + " " + topic_name + ": Fast DDS refused the " +
                 entity);
}

dds::DataReader* DdsNode::makeReader(const std::string& topic_name, dds::TypeSupport type,
                                     const char* profile_name) {
  auto* reader =
      subscriber_->create_datareader_with_profile(topicFor(topic_name, type), profile_name);
  if (!reader) throwEndpointRefused("read", "reader", topic_name);
  return reader;
}

dds::DataReader* DdsNode::makeRunReader(const std::string& topic_name, dds::TypeSupport type,
                                        const char* profile_name, const std::string& run_id) {
  // One filtered topic per topic and run; a second reader of it shares the first's.
  const std::string name = topic_name + "/run=" + run_id;
  auto* filtered = participant_->lookup_topicdescription(name);
  if (filtered == nullptr) {
    filtered = participant_->create_contentfilteredtopic(name, topicFor(topic_name, type), run_id,
                                                         {topic_name}, kRunIdFilterClass);
  }
  if (filtered == nullptr) throw DdsError("cannot filter " + topic_name + " on run id " + run_id);
  auto* reader = subscriber_->create_datareader_with_profile(filtered, profile_name);
  if (!reader) throwEndpointRefused("read", "reader", topic_name);
  return reader;
}

void DataWaiter::attach(dds::DataReader* reader) {
  dds::StatusCondition& condition = reader->get_statuscondition();
  condition.set_enabled_statuses(dds::StatusMask::data_available());
  waitset_.attach_condition(condition);
  readers_.push_back(reader);
}

DataWaiter::~DataWaiter() {
  for (auto* reader : readers_) waitset_.detach_condition(reader->get_statuscondition());
}

bool DataWaiter::wait(std::chrono::milliseconds timeout, const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!stop.load()) {
    // Data may already be waiting (taken only in part last time).
    for (auto* reader : readers_) {
      if (reader->get_unread_count() > 0) return true;
    }
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return false;
    const auto slice =
        std::min<std::chrono::steady_clock::duration>(left, std::chrono::milliseconds(100));
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count();
    dds::ConditionSeq active;
    const ReturnCode rc = waitset_.wait(
        active, eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                               static_cast<std::uint32_t>(ns % 1000000000)));
    if (rc == ReturnCode::RETCODE_OK && !active.empty()) return true;
  }
  return false;
}

namespace {

template <class CountFn>
bool waitUntil(CountFn count, int wanted, std::chrono::milliseconds timeout,
               const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!stop.load()) {
    if (count() >= wanted) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace

bool waitForReaders(dds::DataWriter* writer, int count, std::chrono::milliseconds timeout,
                    const std::atomic<bool>& stop) {
  return waitUntil(
      [writer] {
        dds::PublicationMatchedStatus status;
        writer->get_publication_matched_status(status);
        return status.current_count;
      },
      count, timeout, stop);
}

bool waitForWriters(dds::DataReader* reader, int count, std::chrono::milliseconds timeout,
                    const std::atomic<bool>& stop) {
  return waitUntil(
      [reader] {
        dds::SubscriptionMatchedStatus status;
        reader->get_subscription_matched_status(status);
        return status.current_count;
      },
      count, timeout, stop);
}

std::string guidText(const dds::SampleInfo& info) {
  std::ostringstream out;
  out << eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle);
  return out.str();
}

std::string announcedRunTag(const std::string& run_id, bool secured) {
  if (!secured || run_id.empty()) return run_id;
  char digest[24];
  std::snprintf(digest, sizeof digest, "run#%016llx",
                static_cast<unsigned long long>(hashName(run_id)));
  return digest;
}

std::string runIdOf(const dds::UserDataQosPolicy& user_data) {
  const auto& bytes = user_data.data_vec();
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace skyroute
