#include "recorder/playback/run_file.h"

#include <algorithm>

#include "common/seeds.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"

namespace skyroute {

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
  run.path = path;
  run.metadata = reader.metadata();
  run.complete = run.metadata.complete;
  if (with_topic_summaries) run.topics = reader.topics();
  const auto& values = run.metadata.values;
  if (const auto yaml = values.find("scenario_yaml"); yaml != values.end()) {
    const auto file = values.find("scenario_file");
    try {
      run.scenario = parseScenario(yaml->second, file != values.end() ? file->second : path);
    } catch (const ConfigError&) {
      run.scenario.reset();  // stored as run; the tools say it is missing
    }
  }
  const auto run_id = values.find("run_id");
  // Only this run's messages count (another run on the same domain would be recorded too).
  const auto ours = [&](const std::string& id) {
    return run_id == values.end() || id == run_id->second;
  };
  reader.forEach({topic::kScenario, topic::kRadioMap, topic::kPolicy}, 0, INT64_MAX,
                 [&](const StoredSample& s) {
                   if (s.topic == topic::kScenario) {
                     msg::ScenarioText m;
                     if (!decodePayload<msg::ScenarioTextPubSubType>(s.payload, m))
                       return ++run.undecodable, true;
                     if (!ours(m.run_id())) return true;
                     run.algorithms = parseNameList(m.algorithms());
                     run.seeds = m.seeds();
                     run.parallel_envs = m.parallel_envs();
                   } else if (s.topic == topic::kRadioMap) {
                     msg::RadioMap m;
                     // Run files recorded before outage_probability was added read too.
                     if (!decodeGrownPayload<msg::RadioMapPubSubType>(s.payload, m, 1))
                       return ++run.undecodable, true;
                     if (!ours(m.run_id())) return true;
                     run.channel_model = m.model();
                   } else {
                     msg::Policy m;
                     if (!decodePayload<msg::PolicyPubSubType>(s.payload, m))
                       return ++run.undecodable, true;
                     if (!ours(m.run_id())) return true;
                     try {
                       run.addPolicy(fromPolicyMsg(m));
                     } catch (const BadMessage&) {
                       ++run.undecodable;  // decodes as CDR, but its lengths disagree
                     }
                   }
                   return true;
                 });
  if (run.scenario && run.parallel_envs > 0) run.scenario->parallel_envs = run.parallel_envs;
  return run;
}

}  // namespace skyroute
