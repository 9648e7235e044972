// The recorder process (skyroute-recorder): joins a run's DDS domain, subscribes to every
// topic it discovers with the raw type (no per-type code), and stores each sample with
// its writer, sequence number and timestamps through a RunWriter. It ends with the run's
// shutdown, marking the file complete; a storage failure is reported at once, on the
// control topic too, so the launcher stops the run.
#pragma once

#include <string>

namespace skyroute {

struct RecorderOptions {
  std::string out;  // the run file to create
  std::string run_id = "run";
  int domain = 0;
  std::string qos_file;       // empty: qosFilePath()
  std::string scenario_file;  // stored in the run file when given
  double timeout_s = 30.0;    // longest silence before giving up
};

int runRecorderNode(const RecorderOptions& options);

}  // namespace skyroute
