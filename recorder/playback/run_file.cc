#include "recorder/playback/run_file.h"

#include <algorithm>

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "results/run_accumulator.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"
#include "transport/topics.h"

namespace skyroute {
namespace {

// One stored record into the run; false when it does not decode, or decodes as CDR but
// its lengths disagree.
bool accumulate(const StoredSample& s, RunAccumulator& records) {
  if (s.topic == topic::kScenario) {
    msg::ScenarioText m;
    if (!decodePayload<msg::ScenarioTextPubSubType>(s.payload, m)) return false;
    records.announce(fromMsg(m));
  } else if (s.topic == topic::kRadioMap) {
    msg::RadioMap m;
    // Run files recorded before outage_probability (1 sequence), the mobility legs (a
    // long and 5 sequences) or answers_from_map (a long) were added read too.
    if (!decodeGrownPayload<msg::RadioMapPubSubType>(s.payload, m, 8)) return false;
    records.radioMap(m.run_id(), m.model(), m.answers_from_map() != 0);
  } else {
    msg::Policy m;
    if (!decodePayload<msg::PolicyPubSubType>(s.payload, m)) return false;
    if (!records.wants(m.run_id())) return true;
    try {
      records.policy(m.run_id(), fromPolicyMsg(m));
    } catch (const BadMessage&) {
      return false;
    }
  }
  return true;
}

}  // namespace

double RunFileContents::durationSeconds() const {
  std::int64_t first = INT64_MAX, last = 0;
  for (const TopicSummary& t : topics) {
    if (t.count == 0) continue;
    first = std::min(first, t.first_receive_ns);
    last = std::max(last, t.last_receive_ns);
  }
  return last > first ? static_cast<double>(last - first) * 1e-9 : 0.0;
}

std::string RunFileContents::runId() const {
  const auto it = metadata.values.find("run_id");
  return it == metadata.values.end() ? "" : it->second;
}

RunFileContents readRunFile(const RunReader& reader, const std::string& path,
                            bool with_topic_summaries) {
  RunFileContents run;
  run.metadata = reader.metadata();
  if (with_topic_summaries) run.topics = reader.topics();
  const auto& values = run.metadata.values;
  const auto run_id = values.find("run_id");
  // Only this run's records count (another run on the same domain would be recorded
  // too); the scenario is the one the metadata stores.
  RunAccumulator records({run_id == values.end() ? "" : run_id->second, run_id == values.end(),
                          /*scenario_from_announcement=*/false});
  records.contents().path = path;
  records.contents().complete = run.metadata.complete;
  if (const auto yaml = values.find("scenario_yaml"); yaml != values.end()) {
    const auto file = values.find("scenario_file");
    try {
      records.contents().scenario =
          parseScenario(yaml->second, file != values.end() ? file->second : path);
    } catch (const ConfigError&) {
      // stored as run; the tools say it is missing
    }
  }
  reader.forEach({topic::kScenario, topic::kRadioMap, topic::kPolicy}, 0, INT64_MAX,
                 [&](const StoredSample& s) {
                   if (!accumulate(s, records)) ++run.undecodable;
                   return true;
                 });
  static_cast<RunContents&>(run) = records.finish();
  return run;
}

}  // namespace skyroute
