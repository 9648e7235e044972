// What `skyroute security init` makes, read by the reader it is for: Fast DDS 2.9's
// builtin security plugins. A world and a channel participant with their roles' files
// authenticate each other and pass a link query (encrypted); the world may not write the
// learner's action topic (Access-Permissions refuses the writer); a participant without
// security on the same domain receives nothing.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "idl/skyroute_stepPubSubTypes.h"
#include "security/deployment.h"
#include "tests/security/test_deployment.h"
#include "tests/test_domain.h"
#include "transport/dds_node.h"

namespace skyroute {
namespace {

namespace dds = eprosima::fastdds::dds;

// One participant with a topic of LinkQuery and, optionally, a role's security files.
class Participant {
 public:
  Participant(int domain, const std::string* deployment, const std::string& role) {
    dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
    qos.name(role);
    if (deployment) {
      for (const auto& [name, value] : securityProperties(roleFiles(*deployment, role)))
        qos.properties().properties().emplace_back(name, value);
    }
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
    if (!participant_) return;
    type_.register_type(participant_);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~Participant() {
    if (!participant_) return;
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool created() const { return participant_ != nullptr; }
  dds::Topic* topic(const std::string& name) {
    return participant_->create_topic(name, type_.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  }
  dds::DataWriter* writer(const std::string& name) {
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return publisher_->create_datawriter(topic(name), qos);
  }
  dds::DataReader* reader(const std::string& name) {
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return subscriber_->create_datareader(topic(name), qos);
  }

 private:
  dds::TypeSupport type_{new msg::LinkQueryPubSubType()};
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

// Whether `reader` takes a link query of `run_id` within `seconds` (other tests' runs
// may share the domain: their samples are skipped).
bool receives(dds::DataReader* reader, const std::string& run_id, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  msg::LinkQuery query;
  dds::SampleInfo info;
  while (std::chrono::steady_clock::now() < deadline) {
    while (reader->take_next_sample(&query, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && query.run_id() == run_id) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

class SecuredParticipant : public test::MadeDeploymentTest {
 protected:
  const test::HeldDomain held_{180, 40};
  const int domain_ = held_.id();
};

TEST_F(SecuredParticipant, TheRolesAuthenticateAndTalkAndAStrangerHearsNothing) {
  Participant world(domain_, &deployment_, "world");
  Participant channel(domain_, &deployment_, "channel");
  Participant stranger(domain_, nullptr, "stranger");
  ASSERT_TRUE(world.created() && channel.created() && stranger.created());
  dds::DataWriter* queries = world.writer(topic::kLinkQuery);
  ASSERT_NE(queries, nullptr) << "the world may write skyroute_link_query";
  dds::DataReader* answered = channel.reader(topic::kLinkQuery);
  ASSERT_NE(answered, nullptr) << "the channel may read skyroute_link_query";
  dds::DataReader* overheard = stranger.reader(topic::kLinkQuery);
  ASSERT_NE(overheard, nullptr);
  msg::LinkQuery query;
  const std::string run_id = "secured-run-" + std::to_string(::getpid());
  query.run_id(run_id);
  query.tick(1);
  ASSERT_TRUE(queries->write(&query));
  EXPECT_TRUE(receives(answered, run_id, 15.0));
  EXPECT_FALSE(receives(overheard, run_id, 2.0));
}

// Access-Permissions at the source: the world's permissions do not grant
// skyroute_action, so Fast DDS refuses the writer (and the reader of a topic it does
// not read), while the learner gets its writer.
TEST_F(SecuredParticipant, AWriterTheRoleIsNotPermittedIsRefused) {
  Participant world(domain_, &deployment_, "world");
  ASSERT_TRUE(world.created());
  EXPECT_EQ(world.writer(topic::kAction), nullptr);
  EXPECT_EQ(world.reader(topic::kPolicy), nullptr);
  Participant learner(domain_, &deployment_, "learner");
  ASSERT_TRUE(learner.created());
  EXPECT_NE(learner.writer(topic::kAction), nullptr);
}

}  // namespace
}  // namespace skyroute
