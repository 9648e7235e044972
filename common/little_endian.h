// Little-endian integers in byte buffers: the byte order of MCAP records and of run-file
// chunks, written the same on any host.
#pragma once

#include <cstddef>
#include <cstdint>

namespace skyroute {

// Appends the low `bytes` bytes of `value`, least significant first.
template <class Bytes>
void appendLittleEndian(Bytes& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i)
    out.push_back(static_cast<typename Bytes::value_type>((value >> (8 * i)) & 0xff));
}

inline std::uint64_t readLittleEndian(const std::uint8_t* in, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  return value;
}

}  // namespace skyroute
