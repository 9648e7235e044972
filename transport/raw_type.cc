#include "transport/raw_type.h"

#include "idl/skyroute_fleetPubSubTypes.h"

namespace skyroute {

KeyedRawType::KeyedRawType(const std::string& type_name,
                           eprosima::fastdds::dds::TopicDataType* typed)
    : RawType(type_name), typed_(typed) {
  m_isGetKeyDefined = true;
}

KeyedRawType::~KeyedRawType() {
  delete typed_;
}

bool KeyedRawType::getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
                          bool force_md5) {
  const auto& bytes = static_cast<RawSample*>(data)->bytes;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  void* sample = typed_->createData();
  bool ok = false;
  try {
    ok = typed_->deserialize(&payload, sample) && typed_->getKey(sample, handle, force_md5);
  } catch (...) {
    ok = false;  // a malformed payload (fastcdr throws on a short buffer)
  }
  typed_->deleteData(sample);
  return ok;
}

eprosima::fastdds::dds::TypeSupport rawTypeFor(const std::string& type_name) {
  using eprosima::fastdds::dds::TypeSupport;
  if (type_name == msg::FleetStatePubSubType().getName())
    return TypeSupport(new KeyedRawType(type_name, new msg::FleetStatePubSubType()));
  if (type_name == msg::FleetStatesSentPubSubType().getName())
    return TypeSupport(new KeyedRawType(type_name, new msg::FleetStatesSentPubSubType()));
  if (type_name == msg::FleetLinkPubSubType().getName())
    return TypeSupport(new KeyedRawType(type_name, new msg::FleetLinkPubSubType()));
  return TypeSupport(new RawType(type_name));
}

}  // namespace skyroute
