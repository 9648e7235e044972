// libFuzzer target: the scenario reader (common/scenario.h). Every input either parses
// or is refused with an InputError (one line naming file, line and key); a crash, a
// sanitizer report, a hang or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "common/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    skyroute::parseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
