// Which topics a recording keeps, chosen as `ros2 bag record` chooses: only the topics
// listed when a list is given, less those whose names an ECMAScript regular expression
// finds (std::regex_search). The heartbeat is never recorded (it says how a process
// fares, not what it did) and the control topic always is (it says how the run ended,
// and the recorder ends with it).
#pragma once

#include <string>
#include <vector>

namespace skyroute {

// Throws UsageError naming a topic that is not recordable, or a bad expression, and the
// option (`option_prefix` + "topics" / "exclude") that gave it.
void checkTopicSelection(const std::vector<std::string>& topics, const std::string& exclude,
                         const std::string& option_prefix = "--");

// Whether `topic` is recorded (after checkTopicSelection passed).
bool recordsTopic(const std::vector<std::string>& topics, const std::string& exclude,
                  const std::string& topic);

}  // namespace skyroute
