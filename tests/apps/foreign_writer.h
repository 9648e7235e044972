// A writer as a tool someone else wrote would make one: a bare Fast DDS participant with
// default QoS and no skyroute run id filter, so it cannot filter at the writer and every
// sample it writes reaches the run's readers, which must drop it themselves.
#pragma once

#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace skyroute::test {

template <class PubSubType>
class ForeignWriter {
 public:
  ForeignWriter(int domain, const std::string& topic_name) {
    namespace dds = eprosima::fastdds::dds;
    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos qos;
    qos.name("foreign-tool");
    participant_ = factory->create_participant(domain, qos);
    if (!participant_) throw std::runtime_error("no foreign participant");
    dds::TypeSupport type(new PubSubType());
    type.register_type(participant_);
    auto* topic =
        participant_->create_topic(topic_name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    auto* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos writer_qos = dds::DATAWRITER_QOS_DEFAULT;
    writer_qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    writer_ = publisher->create_datawriter(topic, writer_qos);
    if (!writer_) throw std::runtime_error("no foreign writer on " + topic_name);
  }
  ~ForeignWriter() {
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }
  ForeignWriter(const ForeignWriter&) = delete;
  ForeignWriter& operator=(const ForeignWriter&) = delete;

  eprosima::fastdds::dds::DataWriter* writer() { return writer_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace skyroute::test
