#include "recorder/sample_chunk.h"

#include <zstd.h>

#include <memory>

#include "common/little_endian.h"

namespace skyroute {
namespace {

// Bytes per sample of the columns before the payloads: index, writer, sequence, source
// and reception times, payload size.
constexpr std::size_t kEntryBytes = 8 + 4 + 8 + 8 + 8 + 4;

template <class Field>
void appendDifferences(std::vector<std::uint8_t>& out, const std::vector<ChunkEntry>& entries,
                       Field field) {
  std::int64_t previous = 0;
  for (const ChunkEntry& e : entries) {
    const std::int64_t value = e.*field;
    appendLittleEndian(out, static_cast<std::uint64_t>(value - previous), 8);
    previous = value;
  }
}

template <class Field>
void readDifferences(const std::uint8_t*& at, std::vector<ChunkEntry>& entries, Field field) {
  std::uint64_t value = 0;  // unsigned: a damaged difference wraps instead of overflowing
  for (ChunkEntry& e : entries) {
    value += readLittleEndian(at, 8);
    e.*field = static_cast<std::int64_t>(value);
    at += 8;
  }
}

[[noreturn]] void damaged(const std::string& what, const std::string& why) {
  throw RunStorageError(what + ": damaged chunk: " + why);
}

// The frame decompressed, growing the output as the frame really yields bytes, and
// refusing it as soon as it yields more than it claims.
std::vector<std::uint8_t> decompress(const std::uint8_t* stored, std::size_t size,
                                     std::size_t claimed, const std::string& what) {
  const std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(),
                                                                     ZSTD_freeDCtx);
  std::vector<std::uint8_t> raw(std::min<std::size_t>(claimed, std::size_t{1} << 20) + 1);
  ZSTD_inBuffer in{stored, size, 0};
  ZSTD_outBuffer out{raw.data(), raw.size(), 0};
  for (;;) {
    const std::size_t rc = ZSTD_decompressStream(context.get(), &out, &in);
    if (ZSTD_isError(rc)) damaged(what, std::string("zstd: ") + ZSTD_getErrorName(rc));
    if (out.pos > claimed)
      damaged(what, "it holds more than the " + std::to_string(claimed) + " bytes it claims");
    if (rc == 0) break;  // the frame is complete
    if (in.pos == in.size && out.pos < out.size) damaged(what, "the frame is cut short");
    if (out.pos == out.size) {
      raw.resize(std::min(raw.size() * 2, claimed + 1));
      out.dst = raw.data();
      out.size = raw.size();
    }
  }
  if (in.pos != in.size) damaged(what, "bytes after the frame");
  if (out.pos != claimed)
    damaged(what, "it holds " + std::to_string(out.pos) + " bytes, not " + std::to_string(claimed));
  raw.resize(out.pos);
  return raw;
}

}  // namespace

void ChunkBuilder::add(std::int64_t index, std::uint32_t writer, const StoredSample& sample) {
  ChunkEntry e;
  e.index = index;
  e.writer = writer;
  e.sequence = sample.sequence;
  e.source_ns = sample.source_time_ns;
  e.receive_ns = sample.receive_time_ns;
  e.payload_offset = payloads_.size();
  e.payload_size = sample.payload.size();
  entries_.push_back(e);
  payloads_.insert(payloads_.end(), sample.payload.begin(), sample.payload.end());
}

std::size_t ChunkBuilder::rawBytes() const {
  return 4 + kEntryBytes * entries_.size() + payloads_.size();
}

std::vector<std::uint8_t> ChunkBuilder::encode() const {
  std::vector<std::uint8_t> out;
  out.reserve(rawBytes());
  appendLittleEndian(out, entries_.size(), 4);
  appendDifferences(out, entries_, &ChunkEntry::index);
  for (const ChunkEntry& e : entries_) appendLittleEndian(out, e.writer, 4);
  appendDifferences(out, entries_, &ChunkEntry::sequence);
  appendDifferences(out, entries_, &ChunkEntry::source_ns);
  appendDifferences(out, entries_, &ChunkEntry::receive_ns);
  for (const ChunkEntry& e : entries_) appendLittleEndian(out, e.payload_size, 4);
  out.insert(out.end(), payloads_.begin(), payloads_.end());
  return out;
}

void ChunkBuilder::clear() {
  entries_.clear();
  payloads_.clear();
}

std::vector<std::uint8_t> compressChunk(const std::vector<std::uint8_t>& raw, int level) {
  const std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> context(ZSTD_createCCtx(),
                                                                     ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_compressionLevel, level);
  ZSTD_CCtx_setParameter(context.get(), ZSTD_c_checksumFlag, 1);
  std::vector<std::uint8_t> stored(ZSTD_compressBound(raw.size()));
  const std::size_t n =
      ZSTD_compress2(context.get(), stored.data(), stored.size(), raw.data(), raw.size());
  if (ZSTD_isError(n)) throw RunStorageError(std::string("zstd: ") + ZSTD_getErrorName(n));
  stored.resize(n);
  return stored;
}

DecodedChunk decodeChunk(const std::uint8_t* stored, std::size_t stored_size, std::int64_t raw_size,
                         std::int64_t count, const std::string& what, bool checksummed) {
  // RFC 8878 3.1.1.1.1: after the 4-byte magic number, bit 2 of the frame header
  // descriptor is the Content_Checksum_flag.
  if (checksummed && (stored_size < 5 || readLittleEndian(stored, 4) != ZSTD_MAGICNUMBER ||
                      (stored[4] & 0x04) == 0))
    damaged(what, "its zstd frame carries no content checksum, which every chunk of it has");
  if (raw_size < 4 || count <= 0 ||
      static_cast<std::uint64_t>(count) > (static_cast<std::uint64_t>(raw_size) - 4) / kEntryBytes)
    damaged(what, std::to_string(count) + " samples in " + std::to_string(raw_size) + " bytes");
  DecodedChunk chunk;
  chunk.bytes = decompress(stored, stored_size, static_cast<std::size_t>(raw_size), what);
  const std::uint8_t* at = chunk.bytes.data();
  if (readLittleEndian(at, 4) != static_cast<std::uint64_t>(count))
    damaged(what, "its sample count differs from its row's");
  at += 4;
  chunk.entries.resize(static_cast<std::size_t>(count));
  readDifferences(at, chunk.entries, &ChunkEntry::index);
  for (ChunkEntry& e : chunk.entries) {
    e.writer = static_cast<std::uint32_t>(readLittleEndian(at, 4));
    at += 4;
  }
  readDifferences(at, chunk.entries, &ChunkEntry::sequence);
  readDifferences(at, chunk.entries, &ChunkEntry::source_ns);
  readDifferences(at, chunk.entries, &ChunkEntry::receive_ns);
  std::size_t offset = 4 + kEntryBytes * chunk.entries.size();
  for (ChunkEntry& e : chunk.entries) {
    e.payload_size = readLittleEndian(at, 4);
    at += 4;
    e.payload_offset = offset;
    if (e.payload_size > chunk.bytes.size() - offset) damaged(what, "a payload runs past its end");
    offset += e.payload_size;
  }
  if (offset != chunk.bytes.size()) damaged(what, "bytes after its last payload");
  return chunk;
}

}  // namespace skyroute
