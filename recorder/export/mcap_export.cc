#include "recorder/export/mcap_export.h"

#include <algorithm>
#include <map>

#include "recorder/export/idl_types.h"

namespace skyroute {

McapExportSummary exportMcap(const RunReader& run, std::ostream& out,
                             const std::vector<std::string>& topics, const McapOptions& options) {
  McapWriter writer(out, options);
  std::map<std::string, std::uint16_t> schema_of_type, channel_of_topic;
  for (const TopicSummary& topic : run.topics()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), topic.name) == topics.end())
      continue;
    auto schema = schema_of_type.find(topic.type);
    if (schema == schema_of_type.end()) {
      schema = schema_of_type
                   .emplace(topic.type, writer.addSchema(topic.type, "omgidl",
                                                         *idlStructOf(topic.type).idl_text))
                   .first;
    }
    channel_of_topic[topic.name] = writer.addChannel(schema->second, topic.name, "cdr");
  }
  const RunMetadata metadata = run.metadata();
  std::map<std::string, std::string> values = metadata.values;
  values["complete"] = metadata.complete ? "1" : "0";
  writer.addMetadata("skyroute_run", values);
  std::vector<std::string> selected;
  for (const auto& [name, id] : channel_of_topic) selected.push_back(name);
  if (!selected.empty()) {
    run.forEach(selected, 0, INT64_MAX, [&](const StoredSample& s) {
      writer.write(channel_of_topic.at(s.topic), static_cast<std::uint32_t>(s.sequence),
                   static_cast<std::uint64_t>(std::max<std::int64_t>(0, s.receive_time_ns)),
                   static_cast<std::uint64_t>(std::max<std::int64_t>(0, s.source_time_ns)),
                   s.payload.data(), s.payload.size());
      return true;
    });
  }
  writer.finish();
  return {writer.messageCount(), writer.chunkCount(), channel_of_topic.size()};
}

}  // namespace skyroute
