// skyroute-recorder: records every topic of a distributed run into a SQLite run file.
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/cli_checks.h"

#include "apps/process_cli.h"
#include "common/allocator.h"
#include "common/error.h"
#include "common/exit_status.h"
#include "common/seeds.h"
#include "recorder/node/recorder_node.h"
#include "recorder/sqlite_run_storage.h"
#include "recorder/threaded_run_writer.h"
#include "transport/process_support.h"
#include "transport/topic_selection.h"

int main(int argc, char** argv) {
  using namespace skyroute;
  CLI::App app{
      "skyroute-recorder: records the topics of a run (discovered, no per-type code; every "
      "one but the heartbeat and the derived link_report and observation unless --topics / "
      "--exclude choose) into a SQLite run file until the run shuts down"};
  RecorderOptions options;
  app.add_option("--out", options.out, "Run file to create (must not exist)")->required();
  app.add_option("--run-id", options.run_id, "Id of the run")->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain of the run")->check(CLI::Range(0, 232));
  app.add_option("--qos", options.qos_file, "Fast DDS XML profile file");
  addSecurityOption(app, options.security_dir);
  addPeerTimeoutOption(app, options.peer_timeout_s);
  app.add_option("--scenario", options.scenario_file, "Scenario file to store with the run");
  app.add_option("--timeout", options.timeout_s, "Seconds without any sample before giving up")
      ->check(finiteRange(0.1, 86400.0))
      ->capture_default_str();
  std::string topics;
  app.add_option("--topics", topics,
                 "Record only these topics, comma-separated, or 'all' for every topic of the run "
                 "(default: all but the derived link_report and observation)");
  app.add_option("--exclude", options.exclude,
                 "Do not record the topics this regular expression finds in their names");
  if (const int status = parseCommandLine(app, argc, argv); status >= 0) return status;
  try {
    if (!topics.empty()) options.topics = parseNameList(topics);
    checkTopicSelection(options.topics, options.exclude);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  installStopSignals();
  dieWithParent();
  keepFreedMemoryForReuse();
  try {
    SqliteRunWriter storage(options.out);  // fails now for an unwritable path
    storeRunMetadata(storage, options, SKYROUTE_VERSION);
    int status;
    {
      // Storing (deflating, SQLite) on a thread of its own, off the one that takes the
      // samples from DDS.
      ThreadedRunWriter threaded(storage);
      status = RecorderNode(options, threaded).run();
      logLine("skyroute-recorder", "at most " + std::to_string(threaded.peakQueuedBytes() >> 20) +
                                       " MB of samples waited to be stored");
    }
    if (storage.stayedInWal()) {
      logLine("skyroute-recorder", "a reader held " + options.out +
                                       " at the end: it stays in WAL mode (complete, "
                                       "its -wal beside it until the last reader closes it)");
    }
    return status;
  } catch (const RunStorageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitStorageFailed;
  } catch (const std::exception& e) {
    logLine("skyroute-recorder", std::string("fatal: ") + e.what());
    return kExitFailed;
  }
}
