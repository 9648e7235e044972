#include "recorder/sqlite_run_storage.h"

#include <sqlite3.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

namespace skyroute {
namespace {

// samples.encoding: the payload as received, or deflated (zlib) from it.
constexpr const char* kEncodingCdr = "cdr";
constexpr const char* kEncodingCdrZlib = "cdr+zlib";
// Smaller payloads (most actions and control messages) do not gain from deflating.
constexpr std::size_t kCompressFrom = 512;

const char* const kSchema = R"(
CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,
                     count INTEGER);
CREATE TABLE samples (id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
                      writer_guid TEXT NOT NULL, sequence INTEGER NOT NULL,
                      source_ns INTEGER NOT NULL, receive_ns INTEGER NOT NULL,
                      encoding TEXT NOT NULL, size INTEGER NOT NULL, payload BLOB NOT NULL);
CREATE INDEX samples_by_time ON samples(receive_ns);
-- Reading one topic (the policies of a 1 GB run) then touches only its own rows.
CREATE INDEX samples_by_topic ON samples(topic_id, id);
)";

[[noreturn]] void fail(sqlite3* db, const std::string& path, const std::string& what) {
  throw RunStorageError(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

// A text column of a row, where NULL (a damaged or hand-edited file) is refused.
std::string textColumn(sqlite3_stmt* row, int column, const std::string& path,
                       const std::string& what) {
  const unsigned char* text = sqlite3_column_text(row, column);
  if (!text) throw RunStorageError(path + ": damaged run file: " + what + " is NULL");
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(row, column)));
}

// zlib deflates at most about 1032:1, so a payload claiming more than this many bytes
// per stored byte is damaged; it is refused before anything is allocated for it.
constexpr std::int64_t kMaxInflation = 1100;

// What a reader says of a file SQLite cannot read, by its error code.
std::string unreadableBecause(int code, const std::string& sqlite_message) {
  switch (code) {
    case SQLITE_NOTADB:
      return "not a skyroute run file (not an SQLite database)";
    case SQLITE_CORRUPT:
      return "the run file is damaged or truncated (" + sqlite_message + ")";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return "the run file stayed locked by its writer (" + sqlite_message + "); try again";
    default:
      return "not a skyroute run file (" + sqlite_message + ")";
  }
}

// An SQLite file whose header says WAL mode (bytes 18-19 are 2) with no -wal beside it:
// a copy of a live run file, whose recent pages are still in the -wal.
bool inWalWithoutItsWal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[20] = {};
  if (!in.read(header, sizeof header) || std::string(header, 15) != "SQLite format 3") return false;
  return header[18] == 2 && header[19] == 2 && !std::filesystem::exists(path + "-wal");
}

// How long a writer or reader waits for a lock another connection holds.
constexpr int kBusyTimeoutMs = 5000;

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
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  try {
    exec("PRAGMA journal_mode=WAL");
    // A committed batch survives the recorder being killed (not a power cut); a killed
    // recorder loses at most the batch still open.
    exec("PRAGMA synchronous=NORMAL");
    exec(("PRAGMA application_id=" + std::to_string(kRunFileApplicationId)).c_str());
    exec(("PRAGMA user_version=" + std::to_string(kRunFileSchemaVersion)).c_str());
    exec(kSchema);
    insert_sample_ = SqliteStatement(db_, path_,
                                     "INSERT INTO samples(topic_id, writer_guid, sequence, "
                                     "source_ns, receive_ns, encoding, size, payload) VALUES "
                                     "(?, ?, ?, ?, ?, ?, ?, ?)");
    insert_topic_ = SqliteStatement(db_, path_, "INSERT INTO topics(name, type) VALUES (?, ?)");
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
  if (deflater_) deflateEnd(deflater_.get());
  if (in_transaction_) sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
  insert_sample_ = {};
  insert_topic_ = {};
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

std::int64_t SqliteRunWriter::topicId(const std::string& name, const std::string& type) {
  if (auto it = topic_ids_.find(name); it != topic_ids_.end()) return it->second;
  sqlite3_bind_text(insert_topic_, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_topic_, 2, type.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(insert_topic_) != SQLITE_DONE) fail(db_, path_, "cannot store topic " + name);
  sqlite3_reset(insert_topic_);
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  topic_ids_[name] = id;
  return id;
}

void SqliteRunWriter::write(const StoredSample& sample) {
  begin();
  sqlite3_bind_int64(insert_sample_, 1, topicId(sample.topic, sample.type));
  sqlite3_bind_text(insert_sample_, 2, sample.writer_guid.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(insert_sample_, 3, sample.sequence);
  sqlite3_bind_int64(insert_sample_, 4, sample.source_time_ns);
  sqlite3_bind_int64(insert_sample_, 5, sample.receive_time_ns);
  // Batches compress about 5 to 20 times (cells and links repeat), so large payloads are
  // stored deflated; small ones as they are.
  const std::vector<std::uint8_t>* stored = &sample.payload;
  const char* encoding = kEncodingCdr;
  if (sample.payload.size() >= kCompressFrom && deflate(sample.payload)) {
    stored = &compressed_;
    encoding = kEncodingCdrZlib;
  }
  sqlite3_bind_text(insert_sample_, 6, encoding, -1, SQLITE_STATIC);
  sqlite3_bind_int64(insert_sample_, 7, static_cast<std::int64_t>(sample.payload.size()));
  sqlite3_bind_blob(insert_sample_, 8, stored->data(), static_cast<int>(stored->size()),
                    SQLITE_STATIC);
  const int rc = sqlite3_step(insert_sample_);
  sqlite3_reset(insert_sample_);
  if (rc != SQLITE_DONE) fail(db_, path_, "cannot store a sample of " + sample.topic);
  if (++pending_ >= batch_samples_ ||
      std::chrono::steady_clock::now() - last_commit_ >= batch_interval_) {
    commit();
  }
}

bool SqliteRunWriter::deflate(const std::vector<std::uint8_t>& payload) {
  if (!deflater_) {
    deflater_ = std::make_unique<z_stream>();
    if (deflateInit(deflater_.get(), 1) != Z_OK)
      throw RunStorageError(path_ + ": cannot set up zlib");
  } else {
    deflateReset(deflater_.get());
  }
  compressed_.resize(deflateBound(deflater_.get(), static_cast<uLong>(payload.size())));
  deflater_->next_in = const_cast<Bytef*>(payload.data());
  deflater_->avail_in = static_cast<uInt>(payload.size());
  deflater_->next_out = compressed_.data();
  deflater_->avail_out = static_cast<uInt>(compressed_.size());
  if (::deflate(deflater_.get(), Z_FINISH) != Z_STREAM_END) return false;
  compressed_.resize(deflater_->total_out);
  return compressed_.size() < payload.size();
}

void SqliteRunWriter::finish() {
  begin();
  exec("UPDATE topics SET count = (SELECT COUNT(*) FROM samples WHERE topic_id = topics.id)");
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

SqliteRunReader::SqliteRunReader(const std::string& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw RunStorageError(path + ": no such run file");
  // Before opening: SQLite makes an empty -wal beside a WAL-mode file when it opens it.
  const bool wal_missing = inWalWithoutItsWal(path);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string message = path + ": cannot open: " + sqlite3_errmsg(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw RunStorageError(message);
  }
  // A live run file is being written: wait for the writer's moment instead of calling the
  // file unreadable.
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  const auto pragma = [&](const char* sql) -> std::int64_t {
    const SqliteStatement statement = SqliteStatement::tryPrepare(db_, sql);
    const int rc = statement ? sqlite3_step(statement) : sqlite3_errcode(db_);
    if (rc == SQLITE_ROW) return sqlite3_column_int64(statement, 0);
    if (rc == SQLITE_DONE) return -1;
    throw RunStorageError(
        path_ + ": " +
        unreadableBecause(sqlite3_extended_errcode(db_) & 0xff, sqlite3_errmsg(db_)));
  };
  try {
    if (pragma("PRAGMA application_id") != kRunFileApplicationId) {
      throw RunStorageError(path + ": " +
                            (wal_missing ? "not a whole run file: it is in WAL mode and its "
                                           "-wal is not beside it (copy " +
                                               path +
                                               "-wal with it, or copy it once its "
                                               "recording has finished)"
                                         : std::string("not a skyroute run file")));
    }
    const std::int64_t version = pragma("PRAGMA user_version");
    if (version != kRunFileSchemaVersion) {
      throw RunStorageError(path + ": run file schema version " + std::to_string(version) +
                            ", this build reads version " + std::to_string(kRunFileSchemaVersion));
    }
    pragma("SELECT COUNT(*) FROM topics");  // a truncated file fails here
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteRunReader::~SqliteRunReader() {
  sqlite3_close(db_);
}

RunMetadata SqliteRunReader::metadata() const {
  RunMetadata m;
  const SqliteStatement statement(db_, path_, "SELECT key, value FROM run");
  while (sqlite3_step(statement) == SQLITE_ROW) {
    const std::string key = textColumn(statement, 0, path_, "a key of the run table");
    m.values[key] = textColumn(statement, 1, path_, "the run table's " + key);
  }
  m.complete = m.values.count("complete") && m.values["complete"] == "1";
  return m;
}

std::vector<TopicSummary> SqliteRunReader::topics() const {
  std::vector<TopicSummary> result;
  const SqliteStatement statement(
      db_, path_,
      "SELECT t.name, t.type, COUNT(s.id), COALESCE(MIN(s.receive_ns), 0), "
      "COALESCE(MAX(s.receive_ns), 0) FROM topics t LEFT JOIN samples s ON s.topic_id = t.id "
      "GROUP BY t.id ORDER BY t.name");
  while (sqlite3_step(statement) == SQLITE_ROW) {
    TopicSummary t;
    t.name = textColumn(statement, 0, path_, "a topic's name");
    t.type = textColumn(statement, 1, path_, "a topic's type");
    t.count = sqlite3_column_int64(statement, 2);
    t.first_receive_ns = sqlite3_column_int64(statement, 3);
    t.last_receive_ns = sqlite3_column_int64(statement, 4);
    result.push_back(t);
  }
  return result;
}

void SqliteRunReader::forEach(const std::vector<std::string>& topics, std::int64_t from_ns,
                              std::int64_t to_ns,
                              const std::function<bool(const StoredSample&)>& visit) const {
  std::string sql =
      "SELECT t.name, t.type, s.writer_guid, s.sequence, s.source_ns, s.receive_ns, s.payload, "
      "s.encoding, s.size "
      "FROM samples s JOIN topics t ON t.id = s.topic_id WHERE s.receive_ns BETWEEN ? AND ?";
  if (!topics.empty()) {
    sql += " AND t.name IN (";
    for (std::size_t i = 0; i < topics.size(); ++i) sql += i ? ",?" : "?";
    sql += ")";
  }
  sql += " ORDER BY s.id";
  const SqliteStatement statement(db_, path_, sql.c_str());
  sqlite3_bind_int64(statement, 1, from_ns);
  sqlite3_bind_int64(statement, 2, to_ns);
  for (std::size_t i = 0; i < topics.size(); ++i) {
    sqlite3_bind_text(statement, static_cast<int>(i + 3), topics[i].c_str(), -1, SQLITE_TRANSIENT);
  }
  StoredSample sample;
  int rc;
  while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
    sample.topic = textColumn(statement, 0, path_, "a sample's topic");
    sample.type = textColumn(statement, 1, path_, "a sample's type");
    sample.writer_guid = textColumn(statement, 2, path_, "a sample's writer");
    sample.sequence = sqlite3_column_int64(statement, 3);
    sample.source_time_ns = sqlite3_column_int64(statement, 4);
    sample.receive_time_ns = sqlite3_column_int64(statement, 5);
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(statement, 6));
    const auto stored = static_cast<std::size_t>(sqlite3_column_bytes(statement, 6));
    const std::string encoding = textColumn(statement, 7, path_, "a sample's encoding");
    const std::int64_t claimed = sqlite3_column_int64(statement, 8);
    if (sqlite3_column_type(statement, 6) != SQLITE_BLOB && stored > 0) {
      throw RunStorageError(path_ + ": damaged run file: a payload of " + sample.topic +
                            " is not a blob");
    }
    if (encoding == kEncodingCdr) {
      if (claimed != static_cast<std::int64_t>(stored)) {
        throw RunStorageError(path_ + ": damaged run file: a payload of " + sample.topic + " has " +
                              std::to_string(stored) + " bytes, its size says " +
                              std::to_string(claimed));
      }
      sample.payload.assign(bytes, bytes + stored);
    } else if (encoding == kEncodingCdrZlib) {
      if (claimed <= 0 || claimed > kMaxInflation * static_cast<std::int64_t>(stored) + 64) {
        throw RunStorageError(path_ + ": damaged run file: a deflated payload of " + sample.topic +
                              " claims " + std::to_string(claimed) + " bytes from " +
                              std::to_string(stored));
      }
      uLongf size = static_cast<uLongf>(claimed);
      sample.payload.resize(size);
      if (uncompress(sample.payload.data(), &size, bytes, static_cast<uLong>(stored)) != Z_OK ||
          size != sample.payload.size()) {
        throw RunStorageError(path_ + ": a stored payload is damaged (it does not inflate)");
      }
    } else {
      throw RunStorageError(path_ + ": unknown payload encoding '" + encoding + "'");
    }
    if (!visit(sample)) break;
  }
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail(db_, path_, "cannot read the samples");
}

}  // namespace skyroute
