// libFuzzer target: the run-file reader (recorder/sqlite_run_storage.h and
// recorder/playback/run_file.h), as `skyroute info` uses it: open, metadata, topics,
// every sample decoded into the run's contents. Every input is read or refused with an
// InputError (not a run file, damaged, truncated, ...); anything else is a finding. The
// seed corpus holds a real, small run file of each schema (1: a row per sample; 2: zstd
// chunks) for the fuzzer to damage.
#include <cstddef>
#include <cstdint>

#include "common/error.h"
#include "fuzz/fuzz_input_file.h"
#include "recorder/playback/run_file.h"
#include "recorder/sqlite_run_storage.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skyroute::fuzz::writeInput("run.db", data, size);
  try {
    const skyroute::SqliteRunReader reader(path);
    skyroute::readRunFile(reader, path);
  } catch (const skyroute::InputError&) {
    // Refused with a message: as it should be.
  }
  return 0;
}
