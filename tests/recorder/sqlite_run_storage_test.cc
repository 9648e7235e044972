// Run files: what goes in comes out, a writer killed mid-run leaves a sound file with
// every committed batch, and anything that is not a current run file is refused clearly.
#include "recorder/sqlite_run_storage.h"

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST_F(RunStorage, LargePayloadsAreDeflatedAndComeBackExactly) {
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
    writer.write(noise);  // incompressible: stored as it is
    writer.finish();
  }
  EXPECT_LT(fs::file_size(path_), 60000u);
  SqliteRunReader reader(path_);
  std::vector<std::vector<std::uint8_t>> back;
  reader.forEach({}, 0, INT64_MAX,
                 [&](const StoredSample& s) { return back.push_back(s.payload), true; });
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0] == big.payload);
  EXPECT_TRUE(back[1] == noise.payload);
  sqlite3* db = nullptr;
  sqlite3_open(path_.c_str(), &db);
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "SELECT encoding, size FROM samples ORDER BY id", -1, &q, nullptr);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)), "cdr+zlib");
  EXPECT_EQ(sqlite3_column_int64(q, 1), 100000);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)), "cdr");
  sqlite3_finalize(q);
  // A damaged deflated payload is reported, not returned.
  sqlite3_exec(db, "UPDATE samples SET payload = substr(payload, 1, 10) WHERE id = 1", nullptr,
               nullptr, nullptr);
  sqlite3_close(db);
  SqliteRunReader damaged(path_);
  EXPECT_THROW(damaged.forEach({}, 0, INT64_MAX, [](const StoredSample&) { return true; }),
               RunStorageError);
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
  EXPECT_EQ(errorOpening(path_), path_ + ": run file schema version 0, this build reads version 1");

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
TEST_F(RunStorage, DamagedFieldsAreRefusedNotTrusted) {
  {
    SqliteRunWriter writer(path_);
    writer.setMetadata("run_id", "r");
    writer.write(sample("plain", 1));
    StoredSample big = sample("deflated", 2);
    big.payload.assign(4000, 7);  // stored deflated
    writer.write(big);
    writer.finish();
  }
  const auto damagedBy = [&](const char* sql) {
    const std::string copy = (dir_ / "damaged.db").string();
    fs::copy_file(path_, copy, fs::copy_options::overwrite_existing);
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(copy.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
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
  };
  // The schema says NOT NULL; a file made by another tool (or damaged) need not.
  const std::string unconstrained_run =
      "CREATE TABLE r2 (key, value); INSERT INTO r2 SELECT * FROM run; DROP TABLE run; "
      "ALTER TABLE r2 RENAME TO run; ";
  const std::string unconstrained_samples =
      "CREATE TABLE s2 (id INTEGER PRIMARY KEY, topic_id, writer_guid, sequence, source_ns, "
      "receive_ns, encoding, size, payload); INSERT INTO s2 SELECT * FROM samples; "
      "DROP TABLE samples; ALTER TABLE s2 RENAME TO samples; ";
  EXPECT_THAT(
      damagedBy((unconstrained_run + "UPDATE run SET value = NULL WHERE key = 'run_id'").c_str()),
      HasSubstr("damaged.db: damaged run file: the run table's run_id is NULL"));
  EXPECT_THAT(damagedBy((unconstrained_samples + "UPDATE samples SET encoding = NULL").c_str()),
              HasSubstr("damaged run file: a sample's encoding is NULL"));
  EXPECT_THAT(damagedBy((unconstrained_samples + "UPDATE samples SET writer_guid = NULL").c_str()),
              HasSubstr("damaged run file: a sample's writer is NULL"));
  EXPECT_THAT(damagedBy("UPDATE samples SET size = -1 WHERE encoding = 'cdr'"),
              HasSubstr("a payload of plain has 4 bytes, its size says -1"));
  EXPECT_THAT(damagedBy("UPDATE samples SET size = -1 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("a deflated payload of deflated claims -1 bytes"));
  EXPECT_THAT(damagedBy("UPDATE samples SET size = 20000000000 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("a deflated payload of deflated claims 20000000000 bytes"));
  EXPECT_THAT(damagedBy("UPDATE samples SET size = 3000000000 WHERE encoding = 'cdr+zlib'"),
              HasSubstr("claims 3000000000 bytes"));
  EXPECT_THAT(damagedBy("UPDATE samples SET payload = 'text' WHERE encoding = 'cdr'"),
              HasSubstr("a payload of plain is not a blob"));
  EXPECT_EQ(damagedBy("UPDATE run SET value = 'x' WHERE key = 'run_id'"), "no error");
}

}  // namespace
}  // namespace skyroute
