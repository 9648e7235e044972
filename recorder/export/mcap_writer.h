// An MCAP file writer, from the public specification (https://mcap.dev/spec, major
// version 0): no MCAP library exists for C++ in Debian. The layout it writes:
//
//   <magic> Header
//   data section:    Schema* Channel* Metadata* (Chunk MessageIndex*)* DataEnd
//   summary section: Schema* Channel* Statistics ChunkIndex* MetadataIndex*
//   summary offsets: one SummaryOffset per group of the summary
//   Footer <magic>
//
// Records are <opcode u8><length u64><content>, little-endian; strings are u32-length
// prefixed, maps u32-byte-length prefixed. Messages go into chunks of about
// `chunk_bytes` uncompressed, each compressed with zstd and followed by one Message
// Index per channel it holds (log time -> offset in the uncompressed records, sorted by
// time). The data section's CRC32 covers the magic up to DataEnd; the summary's covers
// the summary and offset sections and the footer up to its summary_crc field; each
// chunk carries the CRC32 of its uncompressed records.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace skyroute {

struct McapOptions {
  std::size_t chunk_bytes = 512 * 1024;  // uncompressed records per chunk, about
  int zstd_level = 3;                    // zstd's default
  std::string profile;                   // the Header's profile ("" = none)
  std::string library = "skyroute";
};

class McapWriter {
 public:
  McapWriter(std::ostream& out, McapOptions options);

  // Ids start at 1 (0 means "no schema" to a channel).
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  void addMetadata(const std::string& name, const std::map<std::string, std::string>& values);
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  // Writes the last chunk, the summary and the footer; the writer is done after it.
  void finish();

  std::uint64_t messageCount() const { return message_count_; }
  std::uint32_t chunkCount() const { return static_cast<std::uint32_t>(chunk_indexes_.size()); }

 private:
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void emit(const std::string& bytes);  // to the file, with the data section's CRC
  void flushChunk();

  std::ostream& out_;
  McapOptions options_;
  std::uint64_t offset_ = 0;
  unsigned long data_crc_ = 0;
  std::vector<std::string> schema_records_, channel_records_;
  std::vector<std::pair<std::string, std::uint64_t>> metadata_offsets_;  // name, offset
  std::vector<std::uint64_t> metadata_lengths_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0, start_ns_ = 0, end_ns_ = 0;
  // The open chunk: its uncompressed records and, per channel, (log time, offset).
  std::string chunk_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  bool finished_ = false;
};

}  // namespace skyroute
