// The storage side of recording: run files hold samples and what is known about the
// run, and know nothing of DDS (as rosbag2's storage layer knows files, not topics).
// The recorder writes through RunWriter; info and replay read through RunReader.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.h"

namespace skyroute {

// One recorded sample: the topic, its type, the serialized CDR payload as received and
// where and when it came from.
struct StoredSample {
  std::string topic;
  std::string type;
  std::vector<std::uint8_t> payload;
  std::string writer_guid;
  std::int64_t sequence = 0;
  std::int64_t source_time_ns = 0;   // the writer's timestamp
  std::int64_t receive_time_ns = 0;  // when the recorder took it
};

// What a run file says about its run (key-value in the `run` table).
struct RunMetadata {
  std::map<std::string, std::string> values;  // run_id, scenario_yaml, version, started_at, ...
  bool complete = false;                      // the recorder finished it cleanly
};

struct TopicSummary {
  std::string name;
  std::string type;
  std::int64_t count = 0;
  std::int64_t first_receive_ns = 0;
  std::int64_t last_receive_ns = 0;
};

// A run file that cannot be opened, read or written. To the tools that read one it is
// bad input (exit 2); the recorder, which writes, reports it as a storage failure.
class RunStorageError : public InputError {
 public:
  using InputError::InputError;
};

class RunWriter {
 public:
  virtual ~RunWriter() = default;
  virtual void setMetadata(const std::string& key, const std::string& value) = 0;
  virtual void write(const StoredSample& sample) = 0;
  // The same, for a caller done with the sample: a writer that keeps it may move it.
  virtual void write(StoredSample&& sample) { write(static_cast<const StoredSample&>(sample)); }
  // Makes everything written so far durable.
  virtual void commit() = 0;
  // Commits, stores the per-topic counts and marks the run complete.
  virtual void finish() = 0;
};

class RunReader {
 public:
  virtual ~RunReader() = default;
  virtual RunMetadata metadata() const = 0;
  virtual std::vector<TopicSummary> topics() const = 0;
  // Visits samples in reception order; empty `topics` means all. Stop by returning false.
  virtual void forEach(const std::vector<std::string>& topics, std::int64_t from_ns,
                       std::int64_t to_ns,
                       const std::function<bool(const StoredSample&)>& visit) const = 0;
};

}  // namespace skyroute
