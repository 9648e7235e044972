// Run files as one SQLite database: WAL journal, samples committed in batches, so a
// recorder killed at any moment leaves a file that opens and holds every batch committed
// before. The schema (docs/run_file.md) is plain enough for `sqlite3` or pandas.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "recorder/run_storage.h"
#include "recorder/sqlite_statement.h"

struct sqlite3;
struct z_stream_s;

namespace skyroute {

// The schema version this build writes and reads (PRAGMA user_version).
inline constexpr int kRunFileSchemaVersion = 1;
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
  std::int64_t topicId(const std::string& name, const std::string& type);

  std::string path_;
  sqlite3* db_ = nullptr;
  SqliteStatement insert_sample_;
  SqliteStatement insert_topic_;
  SqliteStatement set_metadata_;
  std::map<std::string, std::int64_t> topic_ids_;
  std::vector<std::uint8_t> compressed_;  // reused buffer
  // One deflate state for the whole file: setting one up per sample (what compress2()
  // does) costs more than deflating a small payload.
  std::unique_ptr<z_stream_s> deflater_;
  bool deflate(const std::vector<std::uint8_t>& payload);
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

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace skyroute
