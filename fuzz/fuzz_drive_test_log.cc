// libFuzzer target: a drive-test log of the `measured_map` channel model
// (cellular_channel/measured_map_model.h), as the 60 m layer of a small map placed on
// the earth. Every input gives a model or an InputError naming the file; anything else
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/scenario.h"
#include "fuzz/fuzz_input_file.h"

namespace {

std::string scenarioText() {
  return "name: fuzz\n"
         "area: {width_m: 1000, height_m: 500, cell_size_m: 250,\n"
         "       origin: {latitude_deg: 2.9, longitude_deg: 101.7}}\n"
         "flight: {altitude_m: 60, speed_mps: 15}\n"
         "sites:\n"
         "  - {name: A, pci: 1, x_m: 100, y_m: 100}\n"
         "  - {name: B, pci: 2, x_m: 900, y_m: 400}\n"
         "start: [0, 0]\n"
         "goal: [3, 1]\n"
         "channel:\n"
         "  model: measured_map\n"
         "  parameters: {data: \"" +
         skyroute::fuzz::scratchDirectory().string() + "\", radius_m: 60}\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  skyroute::fuzz::writeInput("60m.csv", data, size);
  static const skyroute::Scenario scenario = skyroute::parseScenario(scenarioText(), "fuzz.yaml");
  try {
    skyroute::makeChannelModel(scenario);
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
