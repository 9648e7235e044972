// The project's topic types read from their IDL text (idl/idl_text.h), so that a
// recorded CDR payload can be decoded field by field without the generated code: the
// subset of OMG IDL 4.2 the project writes (modules, structs of primitives, strings
// and sequences of them; // and /* */ comments), and the plain CDR (XCDR1) encoding
// Fast DDS 2.9 gives such structs (OMG DDS-XTypes 1.3, 7.4.1):
//
//   a 4-byte encapsulation header (0x00 0x01: CDR little-endian, 0x00 0x00: big);
//   each primitive aligned to its size (8 at most) from the end of the header;
//   string: uint32 length with the terminating NUL, the bytes, the NUL;
//   sequence: uint32 count, then the elements.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skyroute {

enum class IdlPrimitive {
  kBoolean,
  kOctet,
  kChar,
  kShort,
  kUShort,
  kLong,
  kULong,
  kLongLong,
  kULongLong,
  kFloat,
  kDouble,
  kString
};

struct IdlField {
  std::string name;
  IdlPrimitive type = IdlPrimitive::kLong;
  bool sequence = false;
};

struct IdlStruct {
  std::string name;  // qualified: "skyroute::msg::EpisodeStats"
  std::vector<IdlField> fields;
  const std::string* idl_text = nullptr;  // idlStructOf: the text of the file defining it
};

// Every struct of the IDL text; throws std::invalid_argument naming the line of anything
// outside the subset.
std::vector<IdlStruct> parseIdl(const std::string& text);

// The struct `type` of this build's IDL files; throws InputError when none defines it.
const IdlStruct& idlStructOf(const std::string& type);

// One field of a decoded sample: its values as text (numbers exactly, booleans true /
// false), one for a scalar, one per element for a sequence.
struct DecodedField {
  std::vector<std::string> values;
};

// Decodes `payload` as `type`; throws std::invalid_argument when it ends inside a field
// or has an unknown encapsulation. A payload that ends exactly before a field was
// written before that field was appended to the IDL: the fields from there on read as
// empty (no value for a scalar, no elements for a sequence).
std::vector<DecodedField> decodeCdr(const IdlStruct& type,
                                    const std::vector<std::uint8_t>& payload);

}  // namespace skyroute
