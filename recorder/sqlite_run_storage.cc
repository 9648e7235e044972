// The run-file writer (schema 2): samples gathered per topic into chunks, each chunk
// compressed with zstd on a thread of its own and stored as one row, in the order sealed
// (recorder/sample_chunk.h); the reader is in sqlite_run_reader.cc.
#include <sqlite3.h>

#include <filesystem>

#include "recorder/sample_chunk.h"
#include "recorder/sqlite_run_file.h"
#include "recorder/sqlite_run_storage.h"

namespace skyroute {
namespace {

using run_file::fail;

const char* const kSchema = R"(
CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,
                     count INTEGER);
CREATE TABLE writers (id INTEGER PRIMARY KEY, guid TEXT NOT NULL UNIQUE);
CREATE TABLE chunks (id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                     first_sample INTEGER NOT NULL, last_sample INTEGER NOT NULL,
                     first_receive_ns INTEGER NOT NULL, last_receive_ns INTEGER NOT NULL,
                     count INTEGER NOT NULL, compression TEXT NOT NULL, size INTEGER NOT NULL,
                     data BLOB NOT NULL);
-- Reading one topic (the policies of a 1 GB run) touches only its own chunks.
CREATE INDEX chunks_by_topic ON chunks(topic_id, first_sample);
)";

// A chunk is sealed once it holds this many bytes before compression, or at a commit:
// large enough for zstd to find what repeats between samples, small enough that reading
// one sample inflates little else.
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;
// zstd level 1: 6.2 x on the demo's observations at about 450 MB/s on one core here
// (docs/benchmarks.md); higher levels gain little for several times the time.
constexpr int kChunkLevel = 1;

}  // namespace

SqliteRunWriter::SqliteRunWriter(const std::string& path, int batch_samples,
                                 std::chrono::milliseconds batch_interval)
    : path_(path), batch_samples_(batch_samples), batch_interval_(batch_interval) {
  if (std::filesystem::exists(path))
    throw RunStorageError(path + ": already exists; not overwritten");
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = path + ": cannot create the run file: " + sqlite3_errmsg(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw RunStorageError(message);
  }
  // Readers may hold the file for a moment (a checkpoint, a schema read): wait for them
  // instead of failing the run.
  sqlite3_busy_timeout(db_, run_file::kBusyTimeoutMs);
  try {
    exec("PRAGMA journal_mode=WAL");
    // A committed batch survives the recorder being killed (not a power cut); a killed
    // recorder loses at most the batch still open.
    exec("PRAGMA synchronous=NORMAL");
    exec(("PRAGMA application_id=" + std::to_string(kRunFileApplicationId)).c_str());
    exec(("PRAGMA user_version=" + std::to_string(kRunFileSchemaVersion)).c_str());
    exec(kSchema);
    insert_chunk_ = SqliteStatement(db_, path_,
                                    "INSERT INTO chunks(topic_id, first_sample, last_sample, "
                                    "first_receive_ns, last_receive_ns, count, compression, "
                                    "size, data) VALUES (?, ?, ?, ?, ?, ?, 'zstd', ?, ?)");
    insert_topic_ = SqliteStatement(db_, path_, "INSERT INTO topics(name, type) VALUES (?, ?)");
    insert_writer_ = SqliteStatement(db_, path_, "INSERT INTO writers(guid) VALUES (?)");
    set_metadata_ =
        SqliteStatement(db_, path_, "INSERT OR REPLACE INTO run(key, value) VALUES (?, ?)");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
  last_commit_ = std::chrono::steady_clock::now();
}

SqliteRunWriter::~SqliteRunWriter() {
  try {
    if (in_transaction_) commit();  // what was written, sealed: a clean close keeps it
  } catch (const RunStorageError&) {
    // a destructor does not throw; what was committed before stays
  }
  insert_chunk_ = {};
  insert_topic_ = {};
  insert_writer_ = {};
  set_metadata_ = {};
  sqlite3_close(db_);
}

void SqliteRunWriter::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw RunStorageError(path_ + ": " + message);
  }
}

void SqliteRunWriter::begin() {
  if (in_transaction_) return;
  exec("BEGIN");
  in_transaction_ = true;
}

void SqliteRunWriter::commit() {
  sealAll();
  if (in_transaction_) exec("COMMIT");
  in_transaction_ = false;
  pending_ = 0;
  last_commit_ = std::chrono::steady_clock::now();
}

void SqliteRunWriter::setMetadata(const std::string& key, const std::string& value) {
  begin();
  sqlite3_bind_text(set_metadata_, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(set_metadata_, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(set_metadata_) != SQLITE_DONE) fail(db_, path_, "cannot store " + key);
  sqlite3_reset(set_metadata_);
  commit();
}

std::int64_t SqliteRunWriter::insertName(SqliteStatement& insert, const std::string& name,
                                         const std::string* type) {
  sqlite3_bind_text(insert, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  if (type) sqlite3_bind_text(insert, 2, type->c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(insert) != SQLITE_DONE) fail(db_, path_, "cannot store " + name);
  sqlite3_reset(insert);
  return sqlite3_last_insert_rowid(db_);
}

std::int64_t SqliteRunWriter::topicId(const std::string& name, const std::string& type) {
  if (auto it = topic_ids_.find(name); it != topic_ids_.end()) return it->second;
  return topic_ids_[name] = insertName(insert_topic_, name, &type);
}

std::uint32_t SqliteRunWriter::writerId(const std::string& guid) {
  if (auto it = writer_ids_.find(guid); it != writer_ids_.end()) return it->second;
  return writer_ids_[guid] = static_cast<std::uint32_t>(insertName(insert_writer_, guid, nullptr));
}

void SqliteRunWriter::write(const StoredSample& sample) {
  begin();
  const std::int64_t topic = topicId(sample.topic, sample.type);
  ChunkBuilder& chunk = open_chunks_[topic];
  chunk.add(next_sample_++, writerId(sample.writer_guid), sample);
  if (chunk.rawBytes() >= kChunkBytes) seal(topic, chunk);
  if (++pending_ >= batch_samples_ ||
      std::chrono::steady_clock::now() - last_commit_ >= batch_interval_) {
    commit();
  }
}

void SqliteRunWriter::seal(std::int64_t topic_id, ChunkBuilder& chunk) {
  if (chunk.empty()) return;
  std::vector<std::uint8_t> raw = chunk.encode();
  const auto raw_size = static_cast<std::int64_t>(raw.size());
  compressing_.push_back(
      {topic_id, chunk.first().index, chunk.last().index, chunk.first().receive_ns,
       chunk.last().receive_ns, static_cast<std::int64_t>(chunk.count()), raw_size,
       std::async(std::launch::async,
                  [raw = std::move(raw)] { return compressChunk(raw, kChunkLevel); })});
  chunk.clear();
  if (compressing_.size() > kCompressingAtMost) storeOldest();
}

void SqliteRunWriter::sealAll() {
  for (auto& [topic_id, chunk] : open_chunks_) seal(topic_id, chunk);
  while (!compressing_.empty()) storeOldest();
}

void SqliteRunWriter::storeOldest() {
  SealedChunk sealed = std::move(compressing_.front());
  compressing_.pop_front();
  const std::vector<std::uint8_t> stored = sealed.stored.get();  // a zstd failure throws here
  sqlite3_bind_int64(insert_chunk_, 1, sealed.topic_id);
  sqlite3_bind_int64(insert_chunk_, 2, sealed.first_sample);
  sqlite3_bind_int64(insert_chunk_, 3, sealed.last_sample);
  sqlite3_bind_int64(insert_chunk_, 4, sealed.first_receive_ns);
  sqlite3_bind_int64(insert_chunk_, 5, sealed.last_receive_ns);
  sqlite3_bind_int64(insert_chunk_, 6, sealed.count);
  sqlite3_bind_int64(insert_chunk_, 7, sealed.raw_size);
  sqlite3_bind_blob(insert_chunk_, 8, stored.data(), static_cast<int>(stored.size()),
                    SQLITE_STATIC);
  const int rc = sqlite3_step(insert_chunk_);
  sqlite3_reset(insert_chunk_);
  if (rc != SQLITE_DONE) fail(db_, path_, "cannot store a chunk");
}

void SqliteRunWriter::finish() {
  begin();
  sealAll();
  exec(
      "UPDATE topics SET count = (SELECT COALESCE(SUM(count), 0) FROM chunks WHERE topic_id = "
      "topics.id)");
  sqlite3_bind_text(set_metadata_, 1, "complete", -1, SQLITE_STATIC);
  sqlite3_bind_text(set_metadata_, 2, "1", -1, SQLITE_STATIC);
  if (sqlite3_step(set_metadata_) != SQLITE_DONE) fail(db_, path_, "cannot mark the run complete");
  sqlite3_reset(set_metadata_);
  commit();
  // A finished run file is one self-contained file: no -wal or -shm beside it. That
  // needs the file to itself; while a reader holds a transaction (`skyroute info` in a
  // loop, pandas) the file stays in WAL mode, complete and readable, rather than the
  // reader costing the run. The next writer or reader that closes it last folds the WAL
  // in.
  if (sqlite3_exec(db_, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr) != SQLITE_OK)
    stayed_in_wal_ = true;
}

}  // namespace skyroute
