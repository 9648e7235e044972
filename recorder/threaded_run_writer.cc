#include "recorder/threaded_run_writer.h"

#include <algorithm>

namespace skyroute {
namespace {

constexpr std::size_t kWakeAtSamples = 256;
constexpr std::size_t kWakeAtBytes = std::size_t{4} << 20;
constexpr std::chrono::milliseconds kLookEvery(10);

}  // namespace

ThreadedRunWriter::ThreadedRunWriter(RunWriter& storage, std::size_t max_queued_bytes)
    : storage_(storage),
      max_queued_bytes_(std::max<std::size_t>(max_queued_bytes, 1)),
      worker_([this] { work(); }) {}

ThreadedRunWriter::~ThreadedRunWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void ThreadedRunWriter::rethrowFailure() {
  if (failure_) std::rethrow_exception(failure_);
}

void ThreadedRunWriter::push(Job job, std::size_t bytes) {
  std::unique_lock<std::mutex> lock(mutex_);
  // Wait for room, but let a sample larger than the whole queue in when it is empty.
  changed_.wait(lock, [&] {
    return failure_ || queue_.empty() || queued_bytes_ + bytes <= max_queued_bytes_;
  });
  rethrowFailure();
  urgent_ = urgent_ || job.kind != Job::kSample;
  queue_.push_back(std::move(job));
  queued_bytes_ += bytes;
  peak_queued_bytes_ = std::max(peak_queued_bytes_, queued_bytes_);
  const bool wake = urgent_ || queue_.size() >= kWakeAtSamples || queued_bytes_ >= kWakeAtBytes;
  lock.unlock();
  if (wake) changed_.notify_all();
}

void ThreadedRunWriter::waitUntilDone() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || (queue_.empty() && !busy_); });
  rethrowFailure();
}

void ThreadedRunWriter::setMetadata(const std::string& key, const std::string& value) {
  Job job(Job::kMetadata);
  job.key = key;
  job.value = value;
  push(std::move(job), 0);
}

void ThreadedRunWriter::write(const StoredSample& sample) {
  Job job(Job::kSample);
  job.sample = sample;
  push(std::move(job), sample.payload.size());
}

void ThreadedRunWriter::write(StoredSample&& sample) {
  const std::size_t bytes = sample.payload.size();
  Job job(Job::kSample);
  job.sample = std::move(sample);
  push(std::move(job), bytes);
}

void ThreadedRunWriter::commit() {
  push(Job(Job::kCommit), 0);
  waitUntilDone();
}

void ThreadedRunWriter::finish() {
  push(Job(Job::kFinish), 0);
  waitUntilDone();
}

std::size_t ThreadedRunWriter::peakQueuedBytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_queued_bytes_;
}

void ThreadedRunWriter::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait_for(lock, kLookEvery, [&] {
      return stopping_ || urgent_ || queue_.size() >= kWakeAtSamples ||
             queued_bytes_ >= kWakeAtBytes;
    });
    if (queue_.empty()) {
      if (stopping_) return;  // everything stored
      continue;
    }
    std::deque<Job> jobs;
    jobs.swap(queue_);
    urgent_ = false;
    busy_ = true;
    std::exception_ptr failed = failure_;
    lock.unlock();
    std::size_t bytes = 0;
    for (Job& job : jobs) {
      bytes += job.kind == Job::kSample ? job.sample.payload.size() : 0;
      if (failed) continue;  // after a failure nothing more is stored
      try {
        switch (job.kind) {
          case Job::kSample:
            storage_.write(std::move(job.sample));
            break;
          case Job::kMetadata:
            storage_.setMetadata(job.key, job.value);
            break;
          case Job::kCommit:
            storage_.commit();
            break;
          case Job::kFinish:
            storage_.finish();
            break;
        }
      } catch (...) {
        failed = std::current_exception();
      }
    }
    lock.lock();
    busy_ = false;
    queued_bytes_ -= bytes;  // the batch's payload stays counted until it is stored
    failure_ = failed;
    changed_.notify_all();
  }
}

}  // namespace skyroute
