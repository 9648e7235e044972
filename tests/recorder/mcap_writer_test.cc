// The MCAP writer against its specification (https://mcap.dev/spec), byte by byte where
// the bytes follow by hand: the magic, the Header record, the Footer pointing at the
// summary, and the two CRCs recomputed here with zlib. Foxglove's own reader checks the
// whole file in tests/apps/run_export_test.cc (tests/node/read_mcap.js).
#include "recorder/export/mcap_writer.h"

#include <sstream>

#include <gtest/gtest.h>
#include <zlib.h>

namespace skyroute {
namespace {

std::uint64_t le(const std::string& bytes, std::size_t at, int width) {
  std::uint64_t v = 0;
  for (int i = width - 1; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

std::uint32_t crcOf(const std::string& bytes, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0),
                                          reinterpret_cast<const Bytef*>(bytes.data() + from),
                                          static_cast<uInt>(to - from)));
}

const std::string kMagic("\x89MCAP0\r\n", 8);

TEST(McapWriter, AnEmptyFileHasTheSpecsFrame) {
  std::ostringstream out;
  McapWriter writer(out, McapOptions{});
  writer.finish();
  const std::string f = out.str();
  ASSERT_GE(f.size(), 2 * kMagic.size());
  EXPECT_EQ(f.substr(0, 8), kMagic);
  EXPECT_EQ(f.substr(f.size() - 8), kMagic);
  // Header: opcode 1, length 4 + 0 (profile "") + 4 + 8 ("skyroute").
  EXPECT_EQ(f.substr(8, 25), std::string("\x01\x10\0\0\0\0\0\0\0\0\0\0\0\x08\0\0\0skyroute", 25));
  // DataEnd right after: opcode 0x0F, length 4, the CRC of every byte before it.
  EXPECT_EQ(f[33], '\x0f');
  EXPECT_EQ(le(f, 34, 8), 4u);
  EXPECT_EQ(le(f, 42, 4), crcOf(f, 0, 33));
  // Footer: opcode 2, length 20, summary start, summary offset start, summary CRC.
  const std::size_t footer = f.size() - 8 - 29;
  EXPECT_EQ(f[footer], '\x02');
  EXPECT_EQ(le(f, footer + 1, 8), 20u);
  const std::uint64_t summary = le(f, footer + 9, 8), offsets = le(f, footer + 17, 8);
  EXPECT_EQ(summary, 46u);  // after DataEnd: the Statistics record opens the summary
  EXPECT_EQ(f[summary], '\x0b');
  EXPECT_EQ(f[offsets], '\x0e');  // a Summary Offset record
  EXPECT_EQ(le(f, footer + 25, 4), crcOf(f, summary, footer + 25));
}

// One message in one chunk: the chunk's uncompressed size is the Message record's
// (1 + 8 + 2 + 4 + 8 + 8 + 5 bytes of data), and the Message Index after it points at
// offset 0 of the chunk at the message's log time.
TEST(McapWriter, AChunkAndItsMessageIndex) {
  std::ostringstream out;
  McapWriter writer(out, McapOptions{});
  const std::uint16_t schema = writer.addSchema("pkg::T", "omgidl", "struct T { long x; };");
  const std::uint16_t channel = writer.addChannel(schema, "/t", "cdr");
  EXPECT_EQ(schema, 1);
  EXPECT_EQ(channel, 1);
  const std::uint8_t data[5] = {0, 1, 0, 0, 42};
  writer.write(channel, 7, 1000, 900, data, sizeof data);
  writer.finish();
  EXPECT_EQ(writer.messageCount(), 1u);
  EXPECT_EQ(writer.chunkCount(), 1u);
  const std::string f = out.str();
  // Schema (1 + 8 + 2 + 4 + 6 + 4 + 6 + 4 + 21 bytes) and Channel (1 + 8 + 2 + 2 + 4 +
  // 2 + 4 + 3 + 4) records come first, then the chunk.
  EXPECT_EQ(f[33], '\x03');
  EXPECT_EQ(le(f, 34, 8), 2u + 10 + 10 + 25);
  EXPECT_EQ(f[33 + 56], '\x04');
  const std::size_t chunk = 33 + 56 + 30;
  ASSERT_EQ(f[chunk], '\x06');
  EXPECT_EQ(le(f, chunk + 9, 8), 1000u);      // message start time
  EXPECT_EQ(le(f, chunk + 17, 8), 1000u);     // message end time
  EXPECT_EQ(le(f, chunk + 25, 8), 31u + 5u);  // uncompressed size
  EXPECT_EQ(f.substr(chunk + 37, 8), std::string("\x04\0\0\0zstd", 8));
  const std::uint64_t compressed = le(f, chunk + 45, 8);
  const std::size_t index = chunk + 53 + compressed;
  EXPECT_EQ(f[index], '\x07');
  EXPECT_EQ(le(f, index + 9, 2), 1u);    // channel
  EXPECT_EQ(le(f, index + 11, 4), 16u);  // one (time, offset) pair
  EXPECT_EQ(le(f, index + 15, 8), 1000u);
  EXPECT_EQ(le(f, index + 23, 8), 0u);
}

}  // namespace
}  // namespace skyroute
