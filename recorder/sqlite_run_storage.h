// Run files as one SQLite database: WAL journal, samples committed in batches, so a
// recorder killed at any moment leaves a file that opens and holds every batch committed
// before. Schema 2 stores each topic's samples in zstd chunks of about 1 MiB
// (recorder/sample_chunk.h), one row per chunk; schema 1 files (a row per sample,
// deflated one by one) are still read. The schema is in docs/run_file.md.
#pragma once

#include <chrono>
#include <deque>
#include <future>
#include <memory>
#include <string>

#include "recorder/run_storage.h"
#include "recorder/sqlite_statement.h"

#include "recorder/sample_chunk.h"

struct sqlite3;

namespace skyroute {

// The schema version this build writes (PRAGMA user_version); it reads 1 to this one.
// 3: every chunk's zstd frame has its content checksum (2 had none).
inline constexpr int kRunFileSchemaVersion = 3;
inline constexpr int kFirstChecksummedSchemaVersion = 3;
inline constexpr int kOldestRunFileSchemaVersion = 1;
// PRAGMA application_id of skyroute run files: "SKYR".
inline constexpr int kRunFileApplicationId = 0x534B5952;

class SqliteRunWriter final : public RunWriter {
 public:
  // Creates `path` (it must not exist). Commits after `batch_samples` samples or when
  // `batch_interval` has passed since the last commit, whichever comes first.
  SqliteRunWriter(const std::string& path, int batch_samples = 2000,
                  std::chrono::milliseconds batch_interval = std::chrono::milliseconds(200));
  ~SqliteRunWriter() override;

  void setMetadata(const std::string& key, const std::string& value) override;
  using RunWriter::write;  // the moving overload forwards here
  void write(const StoredSample& sample) override;
  void commit() override;
  void finish() override;
  // After finish(): a reader held the file, so it is still in WAL mode (complete, with
  // its -wal beside it) instead of one file.
  bool stayedInWal() const { return stayed_in_wal_; }

 private:
  void exec(const char* sql);
  void begin();
  std::int64_t insertName(SqliteStatement& insert, const std::string& name,
                          const std::string* type);
  std::int64_t topicId(const std::string& name, const std::string& type);
  std::uint32_t writerId(const std::string& guid);
  // Hands a topic's open chunk to a compressing thread and empties it; stores the
  // oldest compressed chunk when more than kCompressingAtMost are on their way.
  void seal(std::int64_t topic_id, ChunkBuilder& chunk);
  void sealAll();
  // Waits for the oldest chunk's compression and stores it.
  void storeOldest();

  // A sealed chunk: what its row says, and its zstd frame on its way.
  struct SealedChunk {
    std::int64_t topic_id, first_sample, last_sample, first_receive_ns, last_receive_ns;
    std::int64_t count, raw_size;
    std::future<std::vector<std::uint8_t>> stored;
  };
  // Two chunks compress while this thread gathers and stores: three threads (receiving,
  // compressing, writing) on the recorder's side, at most 2 MiB more held.
  static constexpr std::size_t kCompressingAtMost = 2;
  std::deque<SealedChunk> compressing_;

  std::string path_;
  sqlite3* db_ = nullptr;
  SqliteStatement insert_chunk_;
  SqliteStatement insert_topic_;
  SqliteStatement insert_writer_;
  SqliteStatement set_metadata_;
  std::map<std::string, std::int64_t> topic_ids_;
  std::map<std::string, std::uint32_t> writer_ids_;
  std::map<std::int64_t, ChunkBuilder> open_chunks_;  // by topic id
  std::int64_t next_sample_ = 1;                      // the file-wide reception index
  int batch_samples_;
  std::chrono::milliseconds batch_interval_;
  int pending_ = 0;
  std::chrono::steady_clock::time_point last_commit_;
  bool in_transaction_ = false;
  bool stayed_in_wal_ = false;
};

class SqliteRunReader final : public RunReader {
 public:
  // Throws RunStorageError with a clear message for a missing file, a file that is not
  // a run file, or a run file of another schema version.
  explicit SqliteRunReader(const std::string& path);
  ~SqliteRunReader() override;

  RunMetadata metadata() const override;
  std::vector<TopicSummary> topics() const override;
  void forEach(const std::vector<std::string>& topics, std::int64_t from_ns, std::int64_t to_ns,
               const std::function<bool(const StoredSample&)>& visit) const override;
  int schemaVersion() const { return version_; }

 private:
  // Schema 1: a row per sample.
  void forEachRow(const std::vector<std::string>& topics, std::int64_t from_ns, std::int64_t to_ns,
                  const std::function<bool(const StoredSample&)>& visit) const;
  // Schema 2: the chunks of the topics asked for, merged back into reception order.
  void forEachInChunks(const std::vector<std::string>& topics, std::int64_t from_ns,
                       std::int64_t to_ns,
                       const std::function<bool(const StoredSample&)>& visit) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  int version_ = 0;
};

}  // namespace skyroute
