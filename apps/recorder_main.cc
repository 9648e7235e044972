// skyroute-recorder: records every topic of a distributed run into a SQLite run file.
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/allocator.h"
#include "common/error.h"
#include "recorder/recorder_node.h"
#include "recorder/run_storage.h"
#include "transport/process_support.h"

int main(int argc, char** argv) {
  CLI::App app{
      "skyroute-recorder: records every topic of a run (discovered, no per-type code) "
      "into a SQLite run file until the run shuts down"};
  skyroute::RecorderOptions options;
  app.add_option("--out", options.out, "Run file to create (must not exist)")->required();
  app.add_option("--run-id", options.run_id, "Id of the run")->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain of the run")->check(CLI::Range(0, 232));
  app.add_option("--qos", options.qos_file, "Fast DDS XML profile file");
  app.add_option("--scenario", options.scenario_file, "Scenario file to store with the run");
  app.add_option("--timeout", options.timeout_s, "Seconds without any sample before giving up")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : skyroute::kExitBadInput;
  }
  skyroute::installStopSignals();
  skyroute::dieWithParent();
  skyroute::keepFreedMemoryForReuse();
  try {
    return skyroute::runRecorderNode(options);
  } catch (const skyroute::RunStorageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    skyroute::logLine("skyroute-recorder", std::string("fatal: ") + e.what());
    return 1;
  }
}
