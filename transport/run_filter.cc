#include "transport/run_filter.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace skyroute {

namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

bool payloadHasRunId(const unsigned char* data, std::uint32_t length, const std::string& run_id) {
  // Encapsulation (2 bytes kind, 2 bytes options): CDR_BE 0x0000, CDR_LE 0x0001.
  if (data == nullptr || length < 8 || data[0] != 0 || data[1] > 1) return false;
  const bool little_endian = data[1] == 1;
  std::uint32_t size = 0;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t byte = data[4 + (little_endian ? i : 3 - i)];
    size |= byte << (8 * i);
  }
  return size == run_id.size() + 1 && length - 8 >= size &&
         std::memcmp(data + 8, run_id.data(), run_id.size()) == 0 && data[8 + run_id.size()] == 0;
}

class RunIdFilterFactory::Filter final : public dds::IContentFilter {
 public:
  Filter(std::string run_id, std::string topic) : run_id_(std::move(run_id)) {
    foreign_.topic = std::move(topic);
  }

  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& info,
                const GUID_t&) const override {
    if (payloadHasRunId(payload.data, payload.length, run_id_)) return true;
    if (count_.fetch_add(1, std::memory_order_relaxed) == 0) {
      std::ostringstream writer;
      // Fast DDS 2.9 tells a filter at the reader nothing of the writer.
      if (info.sample_identity.writer_guid() == GUID_t::unknown()) {
        writer << "a writer of another run";
      } else {
        writer << info.sample_identity.writer_guid();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      foreign_.first_writer = writer.str();
    }
    return false;
  }

  ForeignSamples foreign() const {
    std::lock_guard<std::mutex> lock(mutex_);
    ForeignSamples copy = foreign_;
    copy.count = count_.load(std::memory_order_relaxed);
    return copy;
  }

 private:
  const std::string run_id_;
  mutable std::atomic<std::uint64_t> count_{0};
  mutable std::mutex mutex_;
  mutable ForeignSamples foreign_;
};

ReturnCode RunIdFilterFactory::create_content_filter(const char*, const char*,
                                                     const dds::TopicDataType*,
                                                     const char* filter_expression,
                                                     const ParameterSeq& filter_parameters,
                                                     dds::IContentFilter*& filter) {
  // Updating a filter's parameters is not supported: the run of a reader never changes.
  if (filter != nullptr || filter_expression == nullptr || filter_parameters.length() != 1)
    return ReturnCode::RETCODE_BAD_PARAMETER;
  auto* made = new Filter(filter_expression, filter_parameters[0]);
  std::lock_guard<std::mutex> lock(mutex_);
  filters_.push_back(made);
  filter = made;
  return ReturnCode::RETCODE_OK;
}

ReturnCode RunIdFilterFactory::delete_content_filter(const char*, dds::IContentFilter* filter) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find(filters_.begin(), filters_.end(), filter);
  if (it == filters_.end()) return ReturnCode::RETCODE_BAD_PARAMETER;
  filters_.erase(it);
  delete static_cast<Filter*>(filter);
  return ReturnCode::RETCODE_OK;
}

std::vector<ForeignSamples> RunIdFilterFactory::foreignSamples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ForeignSamples> all;
  for (const Filter* f : filters_) all.push_back(f->foreign());
  return all;
}

}  // namespace skyroute
