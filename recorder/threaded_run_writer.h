// A RunWriter that stores on a thread of its own: write() hands the sample to a queue
// and returns, and a worker thread passes everything, in order, to the RunWriter it
// wraps (compressing and writing into SQLite there), so a slow disk or a large batch
// does not hold up the thread that takes samples from DDS. The queue holds at most
// `max_queued_bytes` of payload; a write() that would pass it waits, so a recorder
// that cannot keep up slows the run through DDS's flow control instead of growing
// without bound or dropping anything.
//
// commit() returns once everything queued before it is stored and committed; finish()
// likewise, then finishes the wrapped writer. A failure of the wrapped writer
// (RunStorageError: a full disk) is thrown from the next call on the caller's thread,
// and nothing more is stored after it. What is still queued when the process is
// killed is lost, like an uncommitted batch: the file holds every commit before it.
//
// The worker is woken for batches, not for every sample: when 256 samples or 4 MiB are
// waiting, for a commit, metadata or finish, and otherwise looks every 10 ms. At batch 1
// (7,000 small samples a second) waking it per sample cost a futex wake and a context
// switch each, on cores the run itself needs.
#pragma once

#include <chrono>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "recorder/run_storage.h"

namespace skyroute {

class ThreadedRunWriter final : public RunWriter {
 public:
  explicit ThreadedRunWriter(RunWriter& storage, std::size_t max_queued_bytes = 256u << 20);
  ~ThreadedRunWriter() override;  // stores what is queued, without finishing

  void setMetadata(const std::string& key, const std::string& value) override;
  void write(const StoredSample& sample) override;
  void write(StoredSample&& sample) override;
  void commit() override;
  void finish() override;

  // The most payload bytes that were waiting at once (for the recorder's log).
  std::size_t peakQueuedBytes() const;

 private:
  struct Job {
    enum Kind { kSample, kMetadata, kCommit, kFinish };
    explicit Job(Kind k) : kind(k) {}
    Kind kind;
    StoredSample sample;
    std::string key, value;
  };
  void push(Job job, std::size_t bytes);
  void waitUntilDone();  // until the queue is empty and the worker idle; rethrows
  void rethrowFailure();
  void work();

  RunWriter& storage_;
  const std::size_t max_queued_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::size_t queued_bytes_ = 0, peak_queued_bytes_ = 0;
  bool busy_ = false, stopping_ = false;
  bool urgent_ = false;  // a job other than a sample waits: the worker takes it now
  std::exception_ptr failure_;
  std::thread worker_;  // last: starts once everything above exists
};

}  // namespace skyroute
