// The recorder's storing thread: everything arrives in order by the time commit()
// returns, the queue never holds more than its bound, and a storage failure comes back
// to the caller with nothing stored after it.
#include "recorder/threaded_run_writer.h"

#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

namespace skyroute {
namespace {

// Notes every call; optionally held at a gate, optionally failing at one sample.
class NotingWriter : public RunWriter {
 public:
  using RunWriter::write;
  void setMetadata(const std::string& key, const std::string& value) override {
    calls.push_back("meta " + key + "=" + value);
  }
  void write(const StoredSample& sample) override {
    std::unique_lock<std::mutex> lock(mutex_);
    gate_.wait(lock, [&] { return open_; });
    if (static_cast<int>(sequences.size()) == fail_at) throw RunStorageError("disk full (fake)");
    sequences.push_back(sample.sequence);
  }
  void commit() override { calls.push_back("commit"); }
  void finish() override { calls.push_back("finish"); }
  void open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
    }
    gate_.notify_all();
  }
  void close() { open_ = false; }

  std::vector<std::string> calls;
  std::vector<std::int64_t> sequences;
  int fail_at = -1;

 private:
  std::mutex mutex_;
  std::condition_variable gate_;
  bool open_ = true;
};

StoredSample sampleOf(std::int64_t sequence, std::size_t bytes) {
  StoredSample s;
  s.topic = "t";
  s.sequence = sequence;
  s.payload.assign(bytes, 7);
  return s;
}

TEST(ThreadedRunWriter, StoresEverythingInOrderBeforeCommitReturns) {
  NotingWriter storage;
  ThreadedRunWriter threaded(storage);
  threaded.setMetadata("run_id", "r");
  for (int i = 0; i < 1000; ++i) threaded.write(sampleOf(i, 64));
  threaded.commit();
  ASSERT_EQ(storage.sequences.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(storage.sequences[i], i);
  threaded.setMetadata("ended_at", "now");
  threaded.finish();
  EXPECT_EQ(storage.calls,
            (std::vector<std::string>{"meta run_id=r", "commit", "meta ended_at=now", "finish"}));
}

// A held storage fills the queue to its bound and no further: the writer waits.
TEST(ThreadedRunWriter, TheQueueStaysWithinItsBound) {
  NotingWriter storage;
  storage.close();
  ThreadedRunWriter threaded(storage, 300);
  std::thread producer([&] {
    for (int i = 0; i < 20; ++i) threaded.write(sampleOf(i, 100));
  });
  storage.open();
  producer.join();
  threaded.commit();
  EXPECT_EQ(storage.sequences.size(), 20u);
  EXPECT_LE(threaded.peakQueuedBytes(), 300u);
  EXPECT_GE(threaded.peakQueuedBytes(), 100u);
}

TEST(ThreadedRunWriter, AStorageFailureComesBackAndStopsStoring) {
  NotingWriter storage;
  storage.fail_at = 5;
  ThreadedRunWriter threaded(storage);
  for (int i = 0; i < 5; ++i) threaded.write(sampleOf(i, 10));
  threaded.commit();
  threaded.write(sampleOf(5, 10));  // fails on the storing thread
  EXPECT_THROW(threaded.commit(), RunStorageError);
  EXPECT_THROW(threaded.write(sampleOf(6, 10)), RunStorageError);
  EXPECT_THROW(threaded.finish(), RunStorageError);
  EXPECT_EQ(storage.sequences.size(), 5u);
  EXPECT_EQ(storage.calls, std::vector<std::string>{"commit"});
}

}  // namespace
}  // namespace skyroute
