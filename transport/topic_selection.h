// Which topics a recording keeps, chosen as `ros2 bag record` chooses: only the topics
// listed when a list is given ("all": every one), less those whose names an ECMAScript
// regular expression finds (std::regex_search). The heartbeat is never recorded (it says
// how a process fares, not what it did) and the control topic always is (it says how
// the run ended, and the recorder ends with it).
//
// Without a list or an expression, the default leaves out the lockstep's two derived
// answers, kDefaultRecordExclude: the channel's link reports (the radio map's entries
// for the queried cells; the radio map and the queries are recorded) and the world's
// observations (what the recorded actions give again in a fresh world). They are 96 %
// of the bytes the demo's run sends (uncompressed), and recording them doubles its
// time; everything a run decided and learned (scenario, radio map, actions, queries,
// episodes, policies, control) is kept. `replay --resimulate` compares observations,
// so it needs "all".
#pragma once

#include <string>
#include <vector>

namespace skyroute {

inline constexpr const char* kDefaultRecordExclude = "link_report|observation";
inline constexpr const char* kAllTopics = "all";

// Throws UsageError naming a topic that is not recordable, or a bad expression, and the
// option (`option_prefix` + "topics" / "exclude") that gave it.
void checkTopicSelection(const std::vector<std::string>& topics, const std::string& exclude,
                         const std::string& option_prefix = "--");

// The expression in force: `exclude`, or the default's when nothing was chosen.
std::string effectiveExclude(const std::vector<std::string>& topics, const std::string& exclude);

// Whether `topic` is recorded (after checkTopicSelection passed).
bool recordsTopic(const std::vector<std::string>& topics, const std::string& exclude,
                  const std::string& topic);

}  // namespace skyroute
