// A content filter on the run id, so a reader keeps only the samples of its own run:
// every skyroute message starts with `string run_id`, so the filter reads the CDR
// encapsulation header and that one string (OMG DDS-XTypes 1.3, 7.4.3.5: a string is a
// 4-byte length that counts the terminating NUL, then its bytes) and compares it, a
// bounded amount of work whatever the sample's size. Fast DDS evaluates it before a
// sample enters the reader's history (and at a skyroute writer, which then does not
// send it), so a foreign writer flooding the run's topics never takes the place of the
// run's own samples in a keep-last history nor wakes its reader. Registered with every
// participant of DdsNode under kRunIdFilterClass; the filter expression is the run id.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace skyroute {

inline constexpr const char* kRunIdFilterClass = "SKYROUTE_RUN_ID";

// Whether a serialized sample starts with the string `run_id` (false for anything too
// short or not CDR).
bool payloadHasRunId(const unsigned char* data, std::uint32_t length, const std::string& run_id);

// Samples of other runs one filtered reader dropped, and the first writer that sent one.
struct ForeignSamples {
  std::string topic;
  std::uint64_t count = 0;
  std::string first_writer;
};

class RunIdFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  // The filter's one parameter is the name of the topic, for ForeignSamples.
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter) override;

  // Every filtered reader's count so far (the DDS threads go on counting).
  std::vector<ForeignSamples> foreignSamples() const;

 private:
  class Filter;
  mutable std::mutex mutex_;
  std::vector<Filter*> filters_;
};

}  // namespace skyroute
