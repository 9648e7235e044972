// Typed views of recorded payloads: decodes the CDR bytes of a sample (as stored by the
// recorder) with the generated type, for the tools that understand the topics.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace skyroute {

template <class PubSubType, class Message>
bool decodePayload(const std::vector<std::uint8_t>& bytes, Message& message) {
  if (bytes.empty()) return false;  // not even the encapsulation header
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  PubSubType type;
  try {
    return type.deserialize(&payload, &message);
  } catch (...) {
    return false;  // a malformed payload (fastcdr throws on a short buffer)
  }
}

template <class PubSubType, class Message>
std::vector<std::uint8_t> encodePayload(const Message& message);

// decodePayload for a payload recorded before up to `added_fields` 4-byte fields were
// appended to its type's IDL (RadioMap's outage_probability sequence, then its mobility
// legs' long and five sequences, then answers_from_map): it reads as one with them zero
// and empty. An empty
// sequence is its 4-byte zero length, and the older payloads end 4-aligned (their last
// member is a sequence of 4- or 8-byte numbers), so nothing pads before it. A padding
// counts only if the message it decodes to encodes to exactly the padded bytes, so a
// payload cut anywhere else stays refused.
template <class PubSubType, class Message>
bool decodeGrownPayload(std::vector<std::uint8_t> bytes, Message& message, int added_fields) {
  if (decodePayload<PubSubType>(bytes, message)) return true;
  for (int k = 1; k <= added_fields; ++k) {
    bytes.insert(bytes.end(), 4, std::uint8_t{0});
    if (decodePayload<PubSubType>(bytes, message) &&
        encodePayload<PubSubType>(message).size() == bytes.size())
      return true;
  }
  return false;
}

template <class PubSubType, class Message>
std::vector<std::uint8_t> encodePayload(const Message& message) {
  PubSubType type;
  auto* data = const_cast<Message*>(&message);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  type.serialize(data, &payload);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

}  // namespace skyroute
