// libFuzzer target: the measurement CSV of `skyroute channel fit` and `fit_file:`
// (cellular_channel/channel_fit.h), read and, when it holds rows, fitted. Every input
// is read or refused with an InputError naming file and line; anything else is a
// finding.
#include <cstddef>
#include <cstdint>

#include "cellular_channel/channel_fit.h"
#include "common/error.h"
#include "fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skyroute::fuzz::writeInput("fit.csv", data, size);
  try {
    const auto rows = skyroute::readMeasurementsCsv(path);
    if (!rows.empty()) skyroute::fitEmpiricalModel(rows, skyroute::FitOptions{});
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
