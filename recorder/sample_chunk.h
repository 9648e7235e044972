// A chunk: many samples of one topic stored together as one zstd frame, the unit of run
// files of schema 2 (docs/run_file.md, "chunks"), as rosbag2 and MCAP compress chunks of
// messages rather than each message. Compressing a few hundred kB of similar samples at
// once finds what repeats between them (cells, links, headers), which one payload alone
// does not show.
//
// The frame holds, little-endian, with no padding:
//   u32 n
//   n x i64 file-wide reception index   (each the difference to the previous one; the
//   n x u32 writer id                    first is the difference to 0, so absolute)
//   n x i64 writer sequence number       (differences)
//   n x i64 source time, ns              (differences)
//   n x i64 reception time, ns           (differences)
//   n x u32 payload size
//   the n payloads, one after the other
// Columns of differences rather than rows of absolute values: consecutive indexes and
// times differ by small numbers, which zstd stores in a few bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "recorder/run_storage.h"

namespace skyroute {

// What a chunk says of one sample besides its payload.
struct ChunkEntry {
  std::int64_t index = 0;  // order of reception in the whole file
  std::uint32_t writer = 0;
  std::int64_t sequence = 0;
  std::int64_t source_ns = 0;
  std::int64_t receive_ns = 0;
  std::size_t payload_offset = 0;  // into DecodedChunk::bytes
  std::size_t payload_size = 0;
};

// Gathers one topic's samples until the chunk is sealed.
class ChunkBuilder {
 public:
  void add(std::int64_t index, std::uint32_t writer, const StoredSample& sample);
  std::size_t count() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  // The frame's length before compression.
  std::size_t rawBytes() const;
  const ChunkEntry& first() const { return entries_.front(); }
  const ChunkEntry& last() const { return entries_.back(); }
  // The frame's bytes before compression (the layout above).
  std::vector<std::uint8_t> encode() const;
  void clear();

 private:
  std::vector<ChunkEntry> entries_;
  std::vector<std::uint8_t> payloads_;
};

// zstd at `level` (1: the recorder's, about 450 MB/s on one core here), with zstd's
// content checksum (XXH64 of the frame's bytes) so that a damaged chunk is found.
std::vector<std::uint8_t> compressChunk(const std::vector<std::uint8_t>& raw, int level);

struct DecodedChunk {
  std::vector<ChunkEntry> entries;
  std::vector<std::uint8_t> bytes;  // the frame decompressed; the payloads are in it
};

// Decompresses and parses a stored chunk that claims `raw_size` bytes and `count`
// samples. Damage of any kind (a frame that does not decompress, a length or count that
// does not match, sizes that run past the end) is a RunStorageError naming `what`;
// nothing is allocated beyond what the frame really decompresses to. A frame's checksum
// is checked when it has one; `checksummed` (schema 3 on) requires it.
DecodedChunk decodeChunk(const std::uint8_t* stored, std::size_t stored_size, std::int64_t raw_size,
                         std::int64_t count, const std::string& what, bool checksummed);

}  // namespace skyroute
