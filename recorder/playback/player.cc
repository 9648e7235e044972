#include "recorder/playback/player.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <ostream>
#include <thread>

#include "common/seeds.h"
#include "transport/dds_node.h"
#include "transport/process_support.h"
#include "transport/raw_type.h"

namespace skyroute {
namespace {

const char* profileFor(const std::string& topic_name) {
  if (topic_name == topic::kScenario || topic_name == topic::kRadioMap) return profile::kLatched;
  if (topic_name == topic::kAction || topic_name == topic::kLinkQuery ||
      topic_name == topic::kLinkReport || topic_name == topic::kObservation) {
    return profile::kLockstep;
  }
  if (topic_name == topic::kFleetPlan) return profile::kLatched;
  if (topic_name == topic::kFleetState || topic_name == topic::kFleetLink ||
      topic_name == topic::kFleetStatesSent)
    return profile::kFleetLockstep;
  if (topic_name == topic::kFleetSites) return profile::kLockstep;
  return profile::kRecords;
}

}  // namespace

int republish(const PlayOptions& options, const RunFileContents& run, const RunReader& reader,
              std::ostream& out) {
  std::vector<std::string> topics =
      options.topics.empty() ? std::vector<std::string>{} : parseNameList(options.topics);
  std::int64_t first = INT64_MAX;
  for (const TopicSummary& t : run.topics)
    if (t.count > 0) first = std::min(first, t.first_receive_ns);
  const std::int64_t from = first + static_cast<std::int64_t>(options.start_s * 1e9);
  const std::int64_t to =
      options.end_s < 0 ? INT64_MAX : first + static_cast<std::int64_t>(options.end_s * 1e9);

  installStopSignals();
  DdsNode node("skyroute-replay", options.domain, qosFilePath(), nullptr, "",
               {options.security_dir, "replay"});
  std::map<std::string, eprosima::fastdds::dds::DataWriter*> writers;
  for (const TopicSummary& t : run.topics) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), t.name) == topics.end())
      continue;
    writers[t.name] = node.makeWriter(t.name, rawTypeFor(t.type), profileFor(t.name));
  }
  // Give subscribers a moment to match before the first sample: until some writer has a
  // reader (discovery of a busy machine's participants can take seconds; up to 5 s, then
  // nobody listens), and half a second more for the subscriber's other readers.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  const auto anyMatched = [&] {
    for (const auto& [name, writer] : writers) {
      eprosima::fastdds::dds::PublicationMatchedStatus status;
      writer->get_publication_matched_status(status);
      if (status.current_count > 0) return true;
    }
    return false;
  };
  while (!anyMatched() && !stopRequested() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto started = std::chrono::steady_clock::now();
  long long sent = 0;
  RawSample raw;
  reader.forEach(topics, from, to, [&](const StoredSample& s) {
    if (stopRequested()) return false;
    if (!options.fast) {
      const auto due = started + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                     static_cast<double>(s.receive_time_ns - from) / options.rate));
      std::this_thread::sleep_until(due);
    }
    raw.bytes = s.payload;
    writers.at(s.topic)->write(&raw);
    ++sent;
    return true;
  });
  for (auto& [name, writer] : writers)
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  out << "replayed " << sent << " samples of " << writers.size() << " topics on DDS domain "
      << options.domain << "\n";
  return stopRequested() ? kExitInterrupted : 0;
}

}  // namespace skyroute
