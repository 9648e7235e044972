#include "recorder/export/mcap_export.h"

#include <algorithm>
#include <map>

#include "common/error.h"
#include "idl/idl_text.h"

namespace skyroute {

const std::string& idlTextOf(const std::string& type) {
  // "skyroute::msg::RadioMap" is defined where a file says "struct RadioMap {".
  const std::string name =
      type.substr(type.rfind(':') == std::string::npos ? 0 : type.rfind(':') + 1);
  for (const IdlFile& file : idlFiles()) {
    if (file.text.find("struct " + name + " {") != std::string::npos) return file.text;
  }
  throw InputError("no IDL of this build defines the type " + type);
}

McapExportSummary exportMcap(const RunReader& run, std::ostream& out,
                             const std::vector<std::string>& topics, const McapOptions& options) {
  McapWriter writer(out, options);
  std::map<std::string, std::uint16_t> schema_of_type, channel_of_topic;
  for (const TopicSummary& topic : run.topics()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), topic.name) == topics.end())
      continue;
    auto schema = schema_of_type.find(topic.type);
    if (schema == schema_of_type.end()) {
      schema =
          schema_of_type
              .emplace(topic.type, writer.addSchema(topic.type, "omgidl", idlTextOf(topic.type)))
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
