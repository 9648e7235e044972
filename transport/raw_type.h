// A topic type that carries the serialized CDR payload as it is, under any type name:
// what lets the recorder subscribe to a topic it has no code for, and the player
// republish what was recorded byte for byte.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace skyroute {

struct RawSample {
  std::vector<std::uint8_t> bytes;  // the whole payload, CDR encapsulation header included
};

class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawType(const std::string& type_name) {
    setName(type_name.c_str());
    m_typeSize = 4u << 20;  // a bound for pools; the history policy allocates what is used
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawSample*>(data)->bytes;
    if (payload->max_size < bytes.size()) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    // The encapsulation is the first two bytes of the payload (RTPS 9.4.2.12).
    payload->encapsulation = bytes.size() > 1 && bytes[1] == 0 ? CDR_BE : CDR_LE;
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<RawSample*>(data)->bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size());
    return [size] { return size; };
  }

  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// A RawType of a keyed topic (one DDS instance per key, as the fleet's per-UAV topics):
// the key of a sample is what the type's generated code makes of it, so the recorder's
// and the player's endpoints match the keyed writers and readers of the run and keep its
// instances apart.
class KeyedRawType : public RawType {
 public:
  KeyedRawType(const std::string& type_name, eprosima::fastdds::dds::TopicDataType* typed);
  ~KeyedRawType() override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;

 private:
  eprosima::fastdds::dds::TopicDataType* typed_;  // owned
};

// The raw type for topics of `type_name`: keyed for the keyed types of this build
// (idl/skyroute_fleet.idl's state and link), else plain.
eprosima::fastdds::dds::TypeSupport rawTypeFor(const std::string& type_name);

}  // namespace skyroute
