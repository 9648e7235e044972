#include "transport/topic_selection.h"

#include <algorithm>
#include <iterator>
#include <regex>

#include "common/error.h"
#include "common/seeds.h"
#include "transport/topics.h"

namespace skyroute {

void checkTopicSelection(const std::vector<std::string>& topics, const std::string& exclude,
                         const std::string& option_prefix) {
  const auto known = [](const std::string& t) {
    return std::find_if(std::begin(topic::kRecordable), std::end(topic::kRecordable),
                        [&](const char* k) { return t == k; }) != std::end(topic::kRecordable);
  };
  const bool all = std::find(topics.begin(), topics.end(), kAllTopics) != topics.end();
  if (all && topics.size() > 1)
    throw UsageError(option_prefix + "topics: " + kAllTopics + " stands alone (every topic)");
  for (const std::string& t : topics) {
    if (known(t) || all) continue;
    const std::string names = joinNames(
        std::vector<std::string>(std::begin(topic::kRecordable), std::end(topic::kRecordable)),
        ", ");
    throw UsageError(option_prefix + "topics: no topic " + t + " to record (the topics: " + names +
                     ")");
  }
  try {
    std::regex{exclude};
  } catch (const std::regex_error& e) {
    throw UsageError(option_prefix + "exclude " + exclude + ": not a regular expression (" +
                     e.what() + ")");
  }
}

std::string effectiveExclude(const std::vector<std::string>& topics, const std::string& exclude) {
  return topics.empty() && exclude.empty() ? kDefaultRecordExclude : exclude;
}

bool recordsTopic(const std::vector<std::string>& topics, const std::string& exclude,
                  const std::string& topic) {
  if (topic == topic::kHeartbeat) return false;
  if (topic == topic::kControl) return true;
  const bool all = topics.size() == 1 && topics[0] == kAllTopics;
  if (!topics.empty() && !all && std::find(topics.begin(), topics.end(), topic) == topics.end())
    return false;
  const std::string in_force = effectiveExclude(topics, exclude);
  return in_force.empty() || !std::regex_search(topic, std::regex(in_force));
}

}  // namespace skyroute
