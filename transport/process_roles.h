// Which topics each skyroute process reads and writes: the table of
// docs/architecture.md ("Processes") as data, so that DDS Security's permissions
// documents grant each role exactly these topics (security/) and nothing else.
// Topic names are without the "skyroute_" prefix's spelling repeated: the constants of
// transport/topics.h.
#pragma once

#include <string>
#include <vector>

namespace skyroute {

struct ProcessRole {
  std::string name;  // world, channel, learner, aggregator, recorder, launcher, renderer, replay
  std::vector<std::string> reads;  // topic names (skyroute_...)
  std::vector<std::string> writes;
};

// Every role, in the order above.
const std::vector<ProcessRole>& processRoles();

// The role of that name; throws UsageError naming the roles otherwise.
const ProcessRole& processRole(const std::string& name);

}  // namespace skyroute
