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

// decodePayload for a payload recorded before `added_sequences` sequences were appended
// to its type's IDL (RadioMap's outage_probability): it reads as one with them empty.
// An empty sequence is its 4-byte zero length, and the older payloads end 4-aligned
// (their last member is a sequence of 4- or 8-byte numbers), so nothing pads before it.
template <class PubSubType, class Message>
bool decodeGrownPayload(std::vector<std::uint8_t> bytes, Message& message, int added_sequences) {
  if (decodePayload<PubSubType>(bytes, message)) return true;
  bytes.insert(bytes.end(), static_cast<std::size_t>(4 * added_sequences), std::uint8_t{0});
  return decodePayload<PubSubType>(bytes, message);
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
