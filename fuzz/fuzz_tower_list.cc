// libFuzzer target: an OpenCelliD / MLS cell-tower list (`sites_from:`,
// common/tower_list.h), read over a 10 km x 4 km map near Bangi with every radio kept.
// Every input is read or refused with an InputError naming file, line and column;
// anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "common/error.h"
#include "common/tower_list.h"
#include "fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const skyroute::MapProjection projection({2.9, 101.74}, 10000, 4000);
  skyroute::TowerListSpec spec;
  spec.path = skyroute::fuzz::writeInput("towers.csv", data, size);
  try {
    skyroute::TowerSelection selection;
    skyroute::readTowerList(spec, projection, skyroute::Grid(40, 16, 250), selection);
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
