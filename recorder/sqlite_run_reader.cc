// The run-file reader: schema 2 (chunks, recorder/sample_chunk.h) and schema 1 (a row
// per sample, deflated one by one), both through RunReader.
#include <sqlite3.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <queue>

#include "recorder/sample_chunk.h"
#include "recorder/sqlite_run_file.h"
#include "recorder/sqlite_run_storage.h"

namespace skyroute {
namespace {

using run_file::fail;
using run_file::nextRow;
using run_file::textColumn;

// Schema 1's samples.encoding: the payload as received, or deflated (zlib) from it.
constexpr const char* kEncodingCdr = "cdr";
constexpr const char* kEncodingCdrZlib = "cdr+zlib";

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

// One topic's chunks in order, a sample at a time.
class ChunkCursor {
 public:
  ChunkCursor(sqlite3* db, const std::string& path, std::int64_t topic_id, std::string topic,
              std::string type, std::int64_t from_ns, std::int64_t to_ns, bool checksummed)
      : checksummed_(checksummed),
        path_(path),
        topic_(std::move(topic)),
        type_(std::move(type)),
        statement_(db, path,
                   "SELECT count, compression, size, data FROM chunks WHERE topic_id = ? AND "
                   "last_receive_ns >= ? AND first_receive_ns <= ? ORDER BY first_sample") {
    sqlite3_bind_int64(statement_, 1, topic_id);
    sqlite3_bind_int64(statement_, 2, from_ns);
    sqlite3_bind_int64(statement_, 3, to_ns);
    advance();
  }
  bool done() const { return at_ >= chunk_.entries.size(); }
  const ChunkEntry& entry() const { return chunk_.entries[at_]; }
  const std::uint8_t* payload() const { return chunk_.bytes.data() + entry().payload_offset; }
  const std::string& topic() const { return topic_; }
  const std::string& type() const { return type_; }
  // The next sample, reading the next chunk when this one is used up.
  void advance() {
    if (++at_ < chunk_.entries.size()) return;
    if (!nextRow(statement_, path_, "the chunks of " + topic_)) return;
    const std::string what = path_ + ": a chunk of " + topic_;
    if (textColumn(statement_, 1, path_, "a chunk's compression") != "zstd")
      throw RunStorageError(what + ": unknown compression");
    if (sqlite3_column_type(statement_, 3) != SQLITE_BLOB)
      throw RunStorageError(what + ": its data is not a blob");
    chunk_ = decodeChunk(static_cast<const std::uint8_t*>(sqlite3_column_blob(statement_, 3)),
                         static_cast<std::size_t>(sqlite3_column_bytes(statement_, 3)),
                         sqlite3_column_int64(statement_, 2), sqlite3_column_int64(statement_, 0),
                         what, checksummed_);
    at_ = 0;
  }

 private:
  bool checksummed_;
  std::string path_, topic_, type_;
  SqliteStatement statement_;
  DecodedChunk chunk_;
  std::size_t at_ = 0;
};

}  // namespace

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
  sqlite3_busy_timeout(db_, run_file::kBusyTimeoutMs);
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
    if (version < kOldestRunFileSchemaVersion || version > kRunFileSchemaVersion) {
      throw RunStorageError(path + ": run file schema version " + std::to_string(version) +
                            ", this build reads versions " +
                            std::to_string(kOldestRunFileSchemaVersion) + " to " +
                            std::to_string(kRunFileSchemaVersion));
    }
    version_ = static_cast<int>(version);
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
  while (nextRow(statement, path_, "the run table")) {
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
      version_ == 1
          ? "SELECT t.name, t.type, COUNT(s.id), COALESCE(MIN(s.receive_ns), 0), "
            "COALESCE(MAX(s.receive_ns), 0) FROM topics t LEFT JOIN samples s ON s.topic_id = "
            "t.id GROUP BY t.id ORDER BY t.name"
          : "SELECT t.name, t.type, COALESCE(SUM(c.count), 0), COALESCE(MIN(c.first_receive_ns), "
            "0), COALESCE(MAX(c.last_receive_ns), 0) FROM topics t LEFT JOIN chunks c ON "
            "c.topic_id = t.id GROUP BY t.id ORDER BY t.name");
  while (nextRow(statement, path_, "the topics")) {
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
  if (version_ == 1) {
    forEachRow(topics, from_ns, to_ns, visit);
  } else {
    forEachInChunks(topics, from_ns, to_ns, visit);
  }
}

void SqliteRunReader::forEachRow(const std::vector<std::string>& topics, std::int64_t from_ns,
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
  while (nextRow(statement, path_, "the samples")) {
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
}

void SqliteRunReader::forEachInChunks(const std::vector<std::string>& topics, std::int64_t from_ns,
                                      std::int64_t to_ns,
                                      const std::function<bool(const StoredSample&)>& visit) const {
  std::vector<std::string> writers(1);  // by id; 0 is no writer
  {
    const SqliteStatement statement(db_, path_, "SELECT id, guid FROM writers ORDER BY id");
    while (nextRow(statement, path_, "the writers")) {
      const std::int64_t id = sqlite3_column_int64(statement, 0);
      if (id <= 0 || id > 1000000) throw RunStorageError(path_ + ": damaged run file: writer id");
      writers.resize(std::max<std::size_t>(writers.size(), static_cast<std::size_t>(id) + 1));
      writers[static_cast<std::size_t>(id)] = textColumn(statement, 1, path_, "a writer's guid");
    }
  }
  std::vector<std::unique_ptr<ChunkCursor>> cursors;
  {
    const SqliteStatement statement(db_, path_, "SELECT id, name, type FROM topics ORDER BY id");
    while (nextRow(statement, path_, "the topics")) {
      std::string name = textColumn(statement, 1, path_, "a topic's name");
      if (!topics.empty() && std::find(topics.begin(), topics.end(), name) == topics.end())
        continue;
      cursors.push_back(std::make_unique<ChunkCursor>(
          db_, path_, sqlite3_column_int64(statement, 0), std::move(name),
          textColumn(statement, 2, path_, "a topic's type"), from_ns, to_ns,
          version_ >= kFirstChecksummedSchemaVersion));
    }
  }
  // The topics' samples merged by their file-wide reception index.
  using Next = std::pair<std::int64_t, std::size_t>;  // index, cursor
  std::priority_queue<Next, std::vector<Next>, std::greater<Next>> next;
  for (std::size_t i = 0; i < cursors.size(); ++i)
    if (!cursors[i]->done()) next.push({cursors[i]->entry().index, i});
  StoredSample sample;
  while (!next.empty()) {
    const std::size_t which = next.top().second;
    ChunkCursor& cursor = *cursors[which];
    next.pop();
    const ChunkEntry& e = cursor.entry();
    if (e.receive_ns >= from_ns && e.receive_ns <= to_ns) {
      if (e.writer >= writers.size() || (e.writer > 0 && writers[e.writer].empty()))
        throw RunStorageError(path_ + ": damaged run file: a sample of " + cursor.topic() +
                              " names writer " + std::to_string(e.writer) + ", not in writers");
      sample.topic = cursor.topic();
      sample.type = cursor.type();
      sample.writer_guid = writers[e.writer];
      sample.sequence = e.sequence;
      sample.source_time_ns = e.source_ns;
      sample.receive_time_ns = e.receive_ns;
      sample.payload.assign(cursor.payload(), cursor.payload() + e.payload_size);
      if (!visit(sample)) return;
    }
    cursor.advance();
    if (!cursor.done()) next.push({cursor.entry().index, which});
  }
}

}  // namespace skyroute
