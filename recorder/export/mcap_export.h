// A run file as MCAP, the container Foxglove opens (https://mcap.dev/spec): each topic a
// channel of message encoding `cdr` whose payloads are the recorded CDR bytes as they
// were received (encapsulation header included), each type a schema of encoding
// `omgidl` holding the IDL file that defines it (https://mcap.dev/spec/registry), so a
// reader decodes every message with no plug-in. Log time is the recorder's reception
// time, publish time the writer's source time, and the sequence the writer's sequence
// number (its low 32 bits). The run table (run id, scenario, version, complete) is a
// Metadata record named `skyroute_run`.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "recorder/export/mcap_writer.h"
#include "recorder/run_storage.h"

namespace skyroute {

struct McapExportSummary {
  std::uint64_t messages = 0;
  std::uint32_t chunks = 0;
  std::size_t channels = 0;
};

// Every topic of the run, or those in `topics` when it is not empty.
McapExportSummary exportMcap(const RunReader& run, std::ostream& out,
                             const std::vector<std::string>& topics = {},
                             const McapOptions& options = {});

}  // namespace skyroute
