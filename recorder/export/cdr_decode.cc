// decodeCdr (recorder/export/idl_types.h): plain CDR read by the IDL's field list.
#include <cstring>
#include <stdexcept>

#include "common/number_text.h"
#include "recorder/export/idl_types.h"

namespace skyroute {
namespace {

class CdrReader {
 public:
  explicit CdrReader(const std::vector<std::uint8_t>& payload) : bytes_(payload) {
    if (bytes_.size() < 4 || bytes_[0] != 0 || bytes_[1] > 1)
      throw std::invalid_argument("not a plain CDR payload (encapsulation header)");
    little_ = bytes_[1] == 1;
  }
  bool atEnd() const { return at_ == bytes_.size(); }

  std::uint64_t unsignedOf(std::size_t size) {
    // Aligned to its size from the end of the 4-byte header.
    at_ = 4 + (at_ - 4 + size - 1) / size * size;
    need(size);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const std::uint64_t byte = bytes_[at_ + (little_ ? i : size - 1 - i)];
      v |= byte << (8 * i);
    }
    at_ += size;
    return v;
  }
  std::string text() {
    const std::uint64_t length = unsignedOf(4);
    need(length);
    // The length counts the terminating NUL.
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), length > 0 ? length - 1 : 0);
    at_ += length;
    return s;
  }
  std::string value(IdlPrimitive type) {
    switch (type) {
      case IdlPrimitive::kBoolean:
        return unsignedOf(1) ? "true" : "false";
      case IdlPrimitive::kOctet:
        return std::to_string(unsignedOf(1));
      case IdlPrimitive::kChar:
        return std::string(1, static_cast<char>(unsignedOf(1)));
      case IdlPrimitive::kShort:
        return std::to_string(static_cast<std::int16_t>(unsignedOf(2)));
      case IdlPrimitive::kUShort:
        return std::to_string(unsignedOf(2));
      case IdlPrimitive::kLong:
        return std::to_string(static_cast<std::int32_t>(unsignedOf(4)));
      case IdlPrimitive::kULong:
        return std::to_string(unsignedOf(4));
      case IdlPrimitive::kLongLong:
        return std::to_string(static_cast<std::int64_t>(unsignedOf(8)));
      case IdlPrimitive::kULongLong:
        return std::to_string(unsignedOf(8));
      case IdlPrimitive::kFloat: {
        const auto bits = static_cast<std::uint32_t>(unsignedOf(4));
        float f;
        std::memcpy(&f, &bits, sizeof f);
        char out[32];
        return std::string(out, std::to_chars(out, out + sizeof out, f).ptr);
      }
      case IdlPrimitive::kDouble: {
        const std::uint64_t bits = unsignedOf(8);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return exactNumber(d);
      }
      case IdlPrimitive::kString:
        return text();
    }
    throw std::logic_error("unknown IDL primitive");
  }

 private:
  void need(std::uint64_t n) const {
    if (at_ > bytes_.size() || n > bytes_.size() - at_)
      throw std::invalid_argument("the payload ends inside a field");
  }
  const std::vector<std::uint8_t>& bytes_;
  std::size_t at_ = 4;
  bool little_ = true;
};

}  // namespace

std::vector<DecodedField> decodeCdr(const IdlStruct& type,
                                    const std::vector<std::uint8_t>& payload) {
  CdrReader in(payload);
  std::vector<DecodedField> fields(type.fields.size());
  for (std::size_t f = 0; f < type.fields.size(); ++f) {
    if (in.atEnd()) break;  // an older payload, without the fields appended since
    const IdlField& field = type.fields[f];
    if (!field.sequence) {
      fields[f].values.push_back(in.value(field.type));
      continue;
    }
    const std::uint64_t count = in.unsignedOf(4);
    if (count > payload.size()) throw std::invalid_argument("a sequence longer than the payload");
    fields[f].values.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) fields[f].values.push_back(in.value(field.type));
  }
  return fields;
}

}  // namespace skyroute
