#include "apps/run_export_command.h"

#include <algorithm>
#include <memory>
#include <ostream>

#include "apps/cli_checks.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/seeds.h"
#include "recorder/export/mcap_export.h"
#include "recorder/sqlite_run_storage.h"

namespace skyroute {
namespace {

// The topics asked for, each checked against the run's.
std::vector<std::string> chosenTopics(const RunReader& run, const std::string& list) {
  if (list.empty()) return {};
  const std::vector<std::string> wanted = parseNameList(list);
  std::vector<std::string> known;
  for (const TopicSummary& t : run.topics()) known.push_back(t.name);
  for (const std::string& topic : wanted) {
    if (std::find(known.begin(), known.end(), topic) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError("--topics: the run has no topic " + topic + " (it has: " + names + ")");
    }
  }
  return wanted;
}

}  // namespace

bool isRunExportFormat(const std::string& format) {
  return format == "mcap";
}

std::string runExportFormatNames() {
  return "mcap";
}

int runRunExport(const ExportOptions& options, std::ostream& out, std::ostream& err) {
  std::unique_ptr<SqliteRunReader> run;
  std::vector<std::string> topics;
  int status = reportingBadInput(err, [&] {
    run = std::make_unique<SqliteRunReader>(options.source);
    topics = chosenTopics(*run, options.topics);
    return 0;
  });
  if (status != 0) return status;
  McapExportSummary summary;
  try {
    writeStreamAtomically(options.out,
                          [&](std::ostream& file) { summary = exportMcap(*run, file, topics); });
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  out << "wrote " << options.out << ": " << summary.messages << " messages on " << summary.channels
      << " channels in " << summary.chunks << " zstd chunks\n";
  return 0;
}

}  // namespace skyroute
