// Run files: what goes in comes out, in zstd chunks sealed at 1 MiB and at every commit;
// a writer killed mid-run leaves a sound file with every committed batch; files of schema
// 1 still read; and anything that is not a run file, or is damaged, is refused clearly.
#include "recorder/sqlite_run_storage.h"

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class RunStorage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skyroute_storage_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "run.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static StoredSample sample(const std::string& topic, std::int64_t i) {
    StoredSample s;
    s.topic = topic;
    s.type = "skyroute::msg::" + topic;
    s.payload = {0, 1, static_cast<std::uint8_t>(i & 0xff), static_cast<std::uint8_t>(i >> 8)};
    s.writer_guid = "01.0f.aa";
    s.sequence = i + 1;
    s.source_time_ns = 1000 + i;
    s.receive_time_ns = 2000 + i;
    return s;
  }

  // The rows a query of path_ gives, a line each, columns separated by spaces.
  std::string rowsOf(const char* sql, const std::string& path = "") {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open((path.empty() ? path_ : path).c_str(), &db), SQLITE_OK);
    std::string rows;
    sqlite3_exec(
        db, sql,
        [](void* out, int n, char** values, char**) {
          auto& text = *static_cast<std::string*>(out);
          for (int i = 0; i < n; ++i)
            text += std::string(i ? " " : "") + (values[i] ? values[i] : "NULL");
          text += "\n";
          return 0;
        },
        &rows, nullptr);
    sqlite3_close(db);
    return rows;
  }

  // Schema 1 as the recorder wrote it: one sample stored as it is, one deflated.
  static void writeSchemaOneFile(const std::string& path) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const std::string schema =
        "PRAGMA application_id=" + std::to_string(kRunFileApplicationId) +
        "; PRAGMA user_version=1;"
        "CREATE TABLE run (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "CREATE TABLE topics (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT "
        "NULL, count INTEGER);"
        "CREATE TABLE samples (id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES "
        "topics(id), writer_guid TEXT NOT NULL, sequence INTEGER NOT NULL, source_ns INTEGER NOT "
        "NULL, receive_ns INTEGER NOT NULL, encoding TEXT NOT NULL, size INTEGER NOT NULL, "
        "payload BLOB NOT NULL);"
        "INSERT INTO run VALUES ('run_id', 'r'), ('complete', '1');"
        "INSERT INTO topics VALUES (1, 'plain', 'skyroute::msg::plain', 1),"
        " (2, 'deflated', 'skyroute::msg::deflated', 1);"
        "INSERT INTO samples VALUES (1, 1, '01.0f.aa', 2, 1001, 2001, 'cdr', 4, x'00010100');";
    ASSERT_EQ(sqlite3_exec(db, schema.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    std::vector<std::uint8_t> payload(4000, 7), deflated(compressBound(4000));
    uLongf size = deflated.size();
    ASSERT_EQ(compress2(deflated.data(), &size, payload.data(), payload.size(), 1), Z_OK);
    sqlite3_stmt* insert = nullptr;
    sqlite3_prepare_v2(db,
                       "INSERT INTO samples VALUES (2, 2, '01.0f.aa', 3, 1002, 2002, 'cdr+zlib', "
                       "4000, ?)",
                       -1, &insert, nullptr);
    sqlite3_bind_blob(insert, 1, deflated.data(), static_cast<int>(size), SQLITE_STATIC);
    EXPECT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_finalize(insert);
    sqlite3_close(db);
  }

  std::string errorOpening(const std::string& path) {
    try {
      SqliteRunReader reader(path);
    } catch (const RunStorageError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(RunStorage, WhatIsWrittenIsReadBackInOrder) {
  {
    SqliteRunWriter writer(path_, 3);
    writer.setMetadata("run_id", "r1");
    for (int i = 0; i < 10; ++i) writer.write(sample(i % 2 ? "action" : "observation", i));
    writer.finish();
  }
  SqliteRunReader reader(path_);
  const RunMetadata m = reader.metadata();
  EXPECT_TRUE(m.complete);
  EXPECT_EQ(m.values.at("run_id"), "r1");
  const auto topics = reader.topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0].name, "action");
  EXPECT_EQ(topics[0].count, 5);
  EXPECT_EQ(topics[0].first_receive_ns, 2001);
  EXPECT_EQ(topics[0].last_receive_ns, 2009);
  std::vector<std::int64_t> sequences;
  reader.forEach({}, 0, INT64_MAX, [&](const StoredSample& s) {
    EXPECT_EQ(s.payload, sample(s.topic, s.sequence - 1).payload);
    sequences.push_back(s.sequence);
    return true;
  });
  EXPECT_EQ(sequences, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  int actions = 0;
  reader.forEach({"action"}, 2003, 2007, [&](const StoredSample&) { return ++actions, true; });
  EXPECT_EQ(actions, 3);  // actions are the odd i: received at 2003, 2005 and 2007
}

TEST_F(RunStorage, SamplesAreStoredInZstdChunksAndComeBackExactly) {
  StoredSample big = sample("observation", 0);
  big.payload.resize(100000);
  for (std::size_t i = 0; i < big.payload.size(); ++i)
    big.payload[i] = static_cast<std::uint8_t>((i * i) % 7);
  StoredSample noise = sample("observation", 1);
  noise.payload.resize(4096);
  std::uint64_t x = 88172645463325252ULL;
  for (auto& b : noise.payload)
    b = static_cast<std::uint8_t>((x ^= x << 13, x ^= x >> 7, x ^= x << 17));
  {
    SqliteRunWriter writer(path_);
    writer.write(big);
    writer.write(sample("action", 2));
    writer.write(noise);  // incompressible: the chunk still holds it exactly
    writer.finish();
  }
  EXPECT_LT(fs::file_size(path_), 60000u);
  SqliteRunReader reader(path_);
  EXPECT_EQ(reader.schemaVersion(), 3);
  std::vector<std::vector<std::uint8_t>> back;
  reader.forEach({}, 0, INT64_MAX,
                 [&](const StoredSample& s) { return back.push_back(s.payload), true; });
  ASSERT_EQ(back.size(), 3u);
  EXPECT_TRUE(back[0] == big.payload);
  EXPECT_TRUE(back[1] == sample("action", 2).payload);  // reception order across topics
  EXPECT_TRUE(back[2] == noise.payload);
  // One chunk per topic, committed together: the observations' holds both, in 4 + 40 x 2
  // bytes of columns and the two payloads.
  EXPECT_EQ(rowsOf("SELECT t.name, c.first_sample, c.last_sample, c.count, c.compression, c.size "
                   "FROM chunks c JOIN topics t ON t.id = c.topic_id ORDER BY c.id"),
            "observation 1 3 2 zstd 104180\naction 2 2 1 zstd 48\n");
}

// A chunk is sealed when it reaches 1 MiB before compression, and at every commit.
TEST_F(RunStorage, ChunksAreSealedAtAMebibyteAndAtEveryCommit) {
  {
    SqliteRunWriter writer(path_, 1000000, std::chrono::hours(1));
    StoredSample s = sample("observation", 0);
    s.payload.assign(300000, 1);
    for (int i = 0; i < 7; ++i) writer.write(s);  // 4 x 300,040 bytes pass 1 MiB
    writer.commit();                              // seals the other 3
    writer.write(sample("action", 1));
    writer.finish();
  }
  EXPECT_EQ(rowsOf("SELECT topic_id, count FROM chunks ORDER BY id"), "1 4\n1 3\n2 1\n");
  EXPECT_EQ(rowsOf("SELECT name, count FROM topics ORDER BY id"), "observation 7\naction 1\n");
  EXPECT_EQ(rowsOf("SELECT guid FROM writers"), "01.0f.aa\n");
}

// A run file of schema 1 (a row per sample, deflated one by one) made as the recorder
// made it before chunks, by SQL: it still reads, every sample exactly and in order.
TEST_F(RunStorage, ARunFileOfSchemaOneStillReads) {
  writeSchemaOneFile(path_);
  SqliteRunReader reader(path_);
  EXPECT_EQ(reader.schemaVersion(), 1);
  EXPECT_TRUE(reader.metadata().complete);
  const auto topics = reader.topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0].name, "deflated");
  EXPECT_EQ(topics[0].count, 1);
  std::vector<std::string> seen;
  reader.forEach({}, 0, INT64_MAX, [&](const StoredSample& s) {
    seen.push_back(s.topic + " " + std::to_string(s.payload.size()) + " " + s.writer_guid);
    return true;
  });
  EXPECT_EQ(seen, (std::vector<std::string>{"plain 4 01.0f.aa", "deflated 4000 01.0f.aa"}));
}

TEST_F(RunStorage, AKilledWriterLeavesASoundFileWithEveryCommittedBatch) {
  const pid_t child = fork();
  if (child == 0) {
    SqliteRunWriter writer(path_, 100, std::chrono::hours(1));
    writer.setMetadata("run_id", "killed");
    for (int i = 0; i < 250; ++i) writer.write(sample("action", i));  // 2 batches committed
    _exit(0);  // as abrupt as SIGKILL for the file: no finish, no destructor
  }
  int status = 0;
  waitpid(child, &status, 0);
  SqliteRunReader reader(path_);
  EXPECT_FALSE(reader.metadata().complete);
  EXPECT_EQ(reader.topics().at(0).count, 200);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* check = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &check, nullptr);
  ASSERT_EQ(sqlite3_step(check), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(check, 0)), "ok");
  sqlite3_finalize(check);
  sqlite3_close(db);
}

// Killed with chunks open: observations of 50 kB seal a chunk every 21 (1 MiB), and every
// commit of 100 samples seals what is open. In the third batch a sealed chunk of 21
// observations is stored but not committed and 4 observations and 25 actions are still
// gathering when the writer dies: the file holds exactly the first two batches' chunks,
// every sample whole and in order.
TEST_F(RunStorage, AWriterKilledInTheMiddleOfAChunkKeepsEveryCommittedChunk) {
  const auto written = [](int i) {
    StoredSample s = sample(i % 2 ? "action" : "observation", i);
    if (i % 2 == 0) s.payload.assign(50000, static_cast<std::uint8_t>(i));
    return s;
  };
  const pid_t child = fork();
  if (child == 0) {
    SqliteRunWriter writer(path_, 100, std::chrono::hours(1));
    for (int i = 0; i < 250; ++i) writer.write(written(i));
    _exit(0);  // as abrupt as SIGKILL for the file: no finish, no destructor
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(rowsOf("PRAGMA integrity_check"), "ok\n");
  EXPECT_EQ(rowsOf("SELECT count FROM chunks ORDER BY id"), "21\n21\n8\n50\n21\n21\n8\n50\n");
  SqliteRunReader reader(path_);
  EXPECT_FALSE(reader.metadata().complete);
  int i = 0;
  reader.forEach({}, 0, INT64_MAX, [&](const StoredSample& s) {
    const StoredSample expected = written(i++);
    EXPECT_EQ(s.topic, expected.topic);
    EXPECT_EQ(s.sequence, expected.sequence);
    EXPECT_EQ(s.receive_time_ns, expected.receive_time_ns);
    EXPECT_TRUE(s.payload == expected.payload) << "sample " << i - 1;
    return true;
  });
  EXPECT_EQ(i, 200);
}

TEST_F(RunStorage, RefusesToOverwriteAndToWriteWhereItCannot) {
  { std::ofstream(path_) << "x"; }
  EXPECT_THROW(SqliteRunWriter w(path_), RunStorageError);
  try {
    SqliteRunWriter w("/nonexistent-dir/run.db");
    FAIL();
  } catch (const RunStorageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent-dir/run.db: cannot create the run file"));
  }
}

TEST_F(RunStorage, RefusesWhatIsNotACurrentRunFile) {
  EXPECT_EQ(errorOpening((dir_ / "missing.db").string()),
            (dir_ / "missing.db").string() + ": no such run file");
  const std::string text = (dir_ / "text.db").string();
  std::ofstream(text) << "this is not a database at all, just some text\n";
  EXPECT_THAT(errorOpening(text), HasSubstr("not a skyroute run file"));

  const std::string other = (dir_ / "other.db").string();
  sqlite3* db = nullptr;
  sqlite3_open(other.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(errorOpening(other), other + ": not a skyroute run file");

  {
    SqliteRunWriter writer(path_);
    writer.finish();
  }
  sqlite3_open(path_.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version=0", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(errorOpening(path_),
            path_ + ": run file schema version 0, this build reads versions 1 to 3");
  sqlite3_open(path_.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version=4", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(errorOpening(path_),
            path_ + ": run file schema version 4, this build reads versions 1 to 3");

  const std::string truncated = (dir_ / "truncated.db").string();
  {
    SqliteRunWriter writer(truncated);
    for (int i = 0; i < 2000; ++i) writer.write(sample("action", i));
    writer.finish();
  }
  fs::resize_file(truncated, fs::file_size(truncated) / 3);
  EXPECT_THAT(errorOpening(truncated),
              HasSubstr(truncated + ": the run file is damaged or truncated"));
  EXPECT_THAT(errorOpening(text), HasSubstr("not a skyroute run file (not an SQLite database)"));
}

// A copy of a live run file without its -wal is named as such, not "not a run file".
TEST_F(RunStorage, ACopyOfALiveFileWithoutItsWalIsNamed) {
  const std::string copy = (dir_ / "copy.db").string();
  SqliteRunWriter writer(path_);  // live: everything is still in the -wal
  writer.write(sample("action", 1));
  writer.commit();
  fs::copy_file(path_, copy);
  EXPECT_EQ(errorOpening(copy), copy +
                                    ": not a whole run file: it is in WAL mode and its -wal is "
                                    "not beside it (copy " +
                                    copy +
                                    "-wal with it, or copy it once its recording has "
                                    "finished)");
  // (Opening the copy made an empty -wal beside it, as SQLite does.)
  fs::copy_file(path_ + "-wal", copy + "-wal", fs::copy_options::overwrite_existing);
  EXPECT_EQ(errorOpening(copy), "no error");
}

// Every field of a run file is untrusted: a NULL where text belongs, a size that does not
// fit the payload, or a deflated size no zlib stream can reach is named as damage; nothing
// crashes and nothing is allocated for a size the payload cannot have.
class DamagedRunFile : public RunStorage {
 protected:
  // The error reading a copy of `base` changed by `sql` gives, or "no error".
  std::string damagedBy(const std::string& base, const std::string& sql) {
    const std::string copy = (dir_ / "damaged.db").string();
    fs::copy_file(base, copy, fs::copy_options::overwrite_existing);
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(copy.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    sqlite3_close(db);
    try {
      const SqliteRunReader reader(copy);
      reader.metadata();
      reader.topics();
      reader.forEach({}, 0, INT64_MAX, [](const StoredSample&) { return true; });
    } catch (const RunStorageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }
  // The schema says NOT NULL; a file made by another tool (or damaged) need not.
  const std::string unconstrained_run_ =
      "CREATE TABLE r2 (key, value); INSERT INTO r2 SELECT * FROM run; DROP TABLE run; "
      "ALTER TABLE r2 RENAME TO run; ";
};

TEST_F(DamagedRunFile, ChunksAreCheckedNotTrusted) {
  {
    SqliteRunWriter writer(path_);
    writer.setMetadata("run_id", "r");
    writer.write(sample("plain", 1));
    writer.finish();
  }
  EXPECT_THAT(
      damagedBy(path_, unconstrained_run_ + "UPDATE run SET value = NULL WHERE key = 'run_id'"),
      HasSubstr("damaged.db: damaged run file: the run table's run_id is NULL"));
  const auto chunkDamagedBy = [&](const std::string& sql) { return damagedBy(path_, sql); };
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET compression = 'lz4'"),
              HasSubstr("damaged.db: a chunk of plain: unknown compression"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET data = 'text'"),
              HasSubstr("a chunk of plain: its data is not a blob"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET size = size + 1"),
              HasSubstr("a chunk of plain: damaged chunk: it holds 48 bytes, not 49"));
  // A size no chunk can reach is refused once the frame runs out, having allocated only
  // what it decompressed to.
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET size = 20000000000"),
              HasSubstr("it holds 48 bytes, not 20000000000"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET size = 47"),
              HasSubstr("it holds more than the 47 bytes it claims"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET count = 2"),
              HasSubstr("damaged chunk: 2 samples in 48 bytes"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET count = 0"),
              HasSubstr("damaged chunk: 0 samples in 48 bytes"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET data = substr(data, 1, 10)"),
              HasSubstr("a chunk of plain: damaged chunk:"));
  EXPECT_THAT(chunkDamagedBy("UPDATE chunks SET data = CAST(data || x'00' AS BLOB)"),
              HasSubstr("a chunk of plain: damaged chunk:"));
  EXPECT_THAT(chunkDamagedBy("DELETE FROM writers"),
              HasSubstr("a sample of plain names writer 1, not in writers"));
  EXPECT_EQ(chunkDamagedBy("UPDATE run SET value = 'x' WHERE key = 'run_id'"), "no error");
}

// Found by the second hostile sweep: zstd chunks carried no checksum, so a changed byte
// of a block zstd stores raw read back as other samples. Schema 3 writes zstd's content
// checksum in every chunk and refuses a chunk without one.
TEST_F(DamagedRunFile, EveryChunkCarriesItsChecksumAndIsCheckedByIt) {
  {
    SqliteRunWriter writer(path_);
    writer.setMetadata("run_id", "r");
    writer.write(sample("plain", 1));
    writer.finish();
  }
  EXPECT_EQ(rowsOf("PRAGMA user_version"), "3\n");
  // The frame header's descriptor (byte 4) has Content_Checksum_flag (bit 2) set.
  EXPECT_EQ(rowsOf("SELECT unicode(CAST(substr(data, 5, 1) AS TEXT)) & 4 FROM chunks"), "4\n");
  EXPECT_THAT(damagedBy(path_,
                        "UPDATE chunks SET data = CAST(substr(data, 1, length(data) - 1) || "
                        "(CASE WHEN substr(data, -1) = x'00' THEN x'01' ELSE x'00' END) AS BLOB)"),
              HasSubstr("a chunk of plain: damaged chunk: zstd: Restored data doesn't match "
                        "checksum"));
  // The same frame without its checksum: the flag cleared, the last 4 bytes dropped.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "SELECT data FROM chunks", -1, &q, nullptr);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(q, 0));
  std::vector<std::uint8_t> frame(bytes, bytes + sqlite3_column_bytes(q, 0) - 4);
  sqlite3_finalize(q);
  frame[4] = static_cast<std::uint8_t>(frame[4] & ~4);
  sqlite3_prepare_v2(db, "UPDATE chunks SET data = ?", -1, &q, nullptr);
  sqlite3_bind_blob(q, 1, frame.data(), static_cast<int>(frame.size()), SQLITE_STATIC);
  ASSERT_EQ(sqlite3_step(q), SQLITE_DONE);
  sqlite3_finalize(q);
  sqlite3_close(db);
  EXPECT_THAT(damagedBy(path_, "SELECT 1"),
              HasSubstr("a chunk of plain: damaged chunk: its zstd frame carries no content "
                        "checksum, which every chunk of it has"));
  EXPECT_EQ(damagedBy(path_, "PRAGMA user_version=2"), "no error");  // schema 2 had none
}

// Found by the second hostile sweep: a failed sqlite3_step was taken for the end of the
// data, so a run file with a page zeroed exported "0 messages on 0 channels", exit 0.
TEST_F(DamagedRunFile, AStepThatFailsIsAnErrorNamingTheFileNotTheEnd) {
  {
    SqliteRunWriter writer(path_);
    writer.setMetadata("run_id", "r");
    for (int i = 0; i < 3000; ++i) writer.write(sample(i % 2 ? "odd" : "even", i));
    writer.finish();
  }
  const std::string copy = (dir_ / "zeroed.db").string();
  fs::copy_file(path_, copy);
  // The topics table's page zeroed, as in the sweep (page 3): opening still works (its
  // count is read from the name's index), reading the topics does not.
  const auto pages = std::stoll(rowsOf("PRAGMA page_count"));
  const long long root =
      std::stoll(rowsOf("SELECT rootpage FROM sqlite_master WHERE name = 'topics'"));
  {
    std::fstream file(copy, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp((root - 1) * 4096);
    const std::string zeros(4096, '\0');
    file.write(zeros.data(), zeros.size());
  }
  ASSERT_GT(pages, root);
  std::string error = "no error";
  try {
    const SqliteRunReader reader(copy);
    reader.forEach({}, 0, INT64_MAX, [](const StoredSample&) { return true; });
  } catch (const RunStorageError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, copy + ": cannot read the topics: database disk image is malformed");
}

TEST_F(DamagedRunFile, RowsOfSchemaOneAreCheckedNotTrusted) {
  const std::string old = (dir_ / "old.db").string();
  writeSchemaOneFile(old);
  const std::string unconstrained_samples =
      "CREATE TABLE s2 (id INTEGER PRIMARY KEY, topic_id, writer_guid, sequence, source_ns, "
      "receive_ns, encoding, size, payload); INSERT INTO s2 SELECT * FROM samples; "
      "DROP TABLE samples; ALTER TABLE s2 RENAME TO samples; ";
  EXPECT_THAT(damagedBy(old, unconstrained_samples + "UPDATE samples SET encoding = NULL"),
              HasSubstr("damaged run file: a sample's encoding is NULL"));
  EXPECT_THAT(damagedBy(old, unconstrained_samples + "UPDATE samples SET writer_guid = NULL"),
              HasSubstr("damaged run file: a sample's writer is NULL"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET size = -1 WHERE encoding = 'cdr'"),
              HasSubstr("a payload of plain has 4 bytes, its size says -1"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET size = -1 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("a deflated payload of deflated claims -1 bytes"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET size = 20000000000 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("a deflated payload of deflated claims 20000000000 bytes"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET size = 3000000000 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("claims 3000000000 bytes"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET payload = 'text' WHERE encoding = 'cdr'"),
              HasSubstr("a payload of plain is not a blob"));
  EXPECT_THAT(damagedBy(old, "UPDATE samples SET payload = substr(payload, 1, 10) WHERE id = 2"),
              HasSubstr("a stored payload is damaged (it does not inflate)"));
  EXPECT_EQ(damagedBy(old, "UPDATE run SET value = 'x' WHERE key = 'run_id'"), "no error");
}

}  // namespace
}  // namespace skyroute
