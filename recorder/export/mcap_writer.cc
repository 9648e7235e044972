#include "recorder/export/mcap_writer.h"

#include <algorithm>
#include <stdexcept>

#include <zlib.h>
#include <zstd.h>

#include "common/little_endian.h"

namespace skyroute {
namespace {

// The spec's opcodes.
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

const char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;

// Little-endian fields of a record's content.
class Fields {
 public:
  Fields& le(std::uint64_t value, int bytes) {
    appendLittleEndian(text_, value, bytes);
    return *this;
  }
  Fields& u8(std::uint8_t v) { return le(v, 1); }
  Fields& u16(std::uint16_t v) { return le(v, 2); }
  Fields& u32(std::uint32_t v) { return le(v, 4); }
  Fields& u64(std::uint64_t v) { return le(v, 8); }
  Fields& raw(const std::string& bytes) {
    text_ += bytes;
    return *this;
  }
  Fields& str(const std::string& s) { return u32(static_cast<std::uint32_t>(s.size())).raw(s); }
  Fields& stringMap(const std::map<std::string, std::string>& m) {
    Fields entries;
    for (const auto& [key, value] : m) entries.str(key).str(value);
    return u32(static_cast<std::uint32_t>(entries.text_.size())).raw(entries.text_);
  }
  const std::string& text() const { return text_; }

  // <opcode><content length u64><content>
  static std::string record(std::uint8_t opcode, const Fields& content) {
    Fields r;
    r.u8(opcode).u64(content.text_.size()).raw(content.text_);
    return r.text_;
  }

 private:
  std::string text_;
};

unsigned long crcOf(unsigned long crc, const std::string& bytes) {
  return crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size()));
}

}  // namespace

McapWriter::McapWriter(std::ostream& out, McapOptions options)
    : out_(out), options_(std::move(options)), data_crc_(crc32(0L, Z_NULL, 0)) {
  emit(std::string(kMagic, kMagicSize));
  emit(Fields::record(kHeader, Fields().str(options_.profile).str(options_.library)));
}

void McapWriter::emit(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("MCAP: write failed");
  offset_ += bytes.size();
  data_crc_ = crcOf(data_crc_, bytes);
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  schema_records_.push_back(
      Fields::record(kSchema, Fields().u16(id).str(name).str(encoding).str(data)));
  emit(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
  channel_records_.push_back(Fields::record(
      kChannel,
      Fields().u16(id).u16(schema_id).str(topic).str(message_encoding).stringMap(metadata)));
  emit(channel_records_.back());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::addMetadata(const std::string& name,
                             const std::map<std::string, std::string>& values) {
  const std::string record = Fields::record(kMetadata, Fields().str(name).stringMap(values));
  metadata_offsets_.emplace_back(name, offset_);
  metadata_lengths_.push_back(record.size());
  emit(record);
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (finished_) throw std::logic_error("McapWriter::write after finish");
  if (chunk_.empty()) chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  Fields message;
  message.u16(channel_id).u32(sequence).u64(log_time_ns).u64(publish_time_ns);
  message.raw(std::string(reinterpret_cast<const char*>(data), size));
  chunk_ += Fields::record(kMessage, message);
  start_ns_ = message_count_ == 0 ? log_time_ns : std::min(start_ns_, log_time_ns);
  end_ns_ = message_count_ == 0 ? log_time_ns : std::max(end_ns_, log_time_ns);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
  const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(),
                                      chunk_.size(), options_.zstd_level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  compressed.resize(n);
  ChunkIndex index{};
  index.start_ns = chunk_start_ns_;
  index.end_ns = chunk_end_ns_;
  index.offset = offset_;
  index.compressed = compressed.size();
  index.uncompressed = chunk_.size();
  Fields chunk;
  chunk.u64(chunk_start_ns_).u64(chunk_end_ns_).u64(chunk_.size());
  chunk.u32(static_cast<std::uint32_t>(crcOf(crc32(0L, Z_NULL, 0), chunk_))).str("zstd");
  chunk.u64(compressed.size()).raw(compressed);
  const std::string chunk_record = Fields::record(kChunk, chunk);
  emit(chunk_record);
  index.length = chunk_record.size();
  const std::uint64_t indexes_start = offset_;
  for (auto& [channel, entries] : chunk_index_) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Fields records;
    for (const auto& [time, at] : entries) records.u64(time).u64(at);
    index.index_offsets[channel] = offset_;
    emit(Fields::record(kMessageIndex, Fields()
                                           .u16(channel)
                                           .u32(static_cast<std::uint32_t>(records.text().size()))
                                           .raw(records.text())));
  }
  index.index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::finish() {
  if (finished_) return;
  flushChunk();
  finished_ = true;
  emit(Fields::record(kDataEnd, Fields().u32(static_cast<std::uint32_t>(data_crc_))));

  // The summary, one group per record kind, and where each group starts.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
  const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const std::string& r : records) summary += r;
    groups.emplace_back(opcode, start, summary_start + summary.size() - start);
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  Fields counts;
  for (const auto& [channel, count] : channel_counts_) counts.u16(channel).u64(count);
  Fields stats;
  stats.u64(message_count_).u16(static_cast<std::uint16_t>(schema_records_.size()));
  stats.u32(static_cast<std::uint32_t>(channel_records_.size())).u32(0);
  stats.u32(static_cast<std::uint32_t>(metadata_offsets_.size())).u32(chunkCount());
  stats.u64(start_ns_).u64(end_ns_).u32(static_cast<std::uint32_t>(counts.text().size()));
  stats.raw(counts.text());
  group(kStatistics, {Fields::record(kStatistics, stats)});
  std::vector<std::string> chunk_records;
  for (const ChunkIndex& c : chunk_indexes_) {
    Fields f;
    f.u64(c.start_ns).u64(c.end_ns).u64(c.offset).u64(c.length);
    f.u32(static_cast<std::uint32_t>(c.index_offsets.size() * 10));
    for (const auto& [channel, at] : c.index_offsets) f.u16(channel).u64(at);
    f.u64(c.index_length).str("zstd").u64(c.compressed).u64(c.uncompressed);
    chunk_records.push_back(Fields::record(kChunkIndex, f));
  }
  group(kChunkIndex, chunk_records);
  std::vector<std::string> metadata_records;
  for (std::size_t i = 0; i < metadata_offsets_.size(); ++i) {
    metadata_records.push_back(
        Fields::record(kMetadataIndex, Fields()
                                           .u64(metadata_offsets_[i].second)
                                           .u64(metadata_lengths_[i])
                                           .str(metadata_offsets_[i].first)));
  }
  group(kMetadataIndex, metadata_records);

  const std::uint64_t offsets_start = summary_start + summary.size();
  std::string offsets;
  for (const auto& [opcode, start, length] : groups) {
    offsets += Fields::record(kSummaryOffset, Fields().u8(opcode).u64(start).u64(length));
  }
  Fields footer_prefix;
  footer_prefix.u8(kFooter).u64(20).u64(summary_start).u64(offsets_start);
  unsigned long crc = crcOf(crcOf(crc32(0L, Z_NULL, 0), summary), offsets);
  crc = crcOf(crc, footer_prefix.text());
  emit(summary + offsets + footer_prefix.text());
  emit(Fields().u32(static_cast<std::uint32_t>(crc)).text() + std::string(kMagic, kMagicSize));
  out_.flush();
}

}  // namespace skyroute
