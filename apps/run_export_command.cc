#include "apps/run_export_command.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>

#include "apps/cli_checks.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/seeds.h"
#include "mission/export_formats.h"
#include "recorder/export/csv_export.h"
#include "recorder/export/mcap_export.h"
#include "recorder/sqlite_run_storage.h"

namespace fs = std::filesystem;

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
      throw InputError("--topics: the run has no topic " + topic +
                       " (it has: " + joinNames(known, ", ") + ")");
    }
  }
  return wanted;
}

std::string mcapSummary(const McapExportSummary& s) {
  return std::to_string(s.messages) + " messages on " + std::to_string(s.channels) +
         " channels in " + std::to_string(s.chunks) + " zstd chunks";
}

std::string csvSummary(const CsvExportSummary& s) {
  std::string text = std::to_string(s.rows) + " rows from " + std::to_string(s.samples) +
                     " samples" + (s.row_field.empty() ? "" : ", a row per " + s.row_field);
  if (s.undecodable > 0) text += "; " + std::to_string(s.undecodable) + " undecodable, left out";
  if (!s.left_out.empty()) {
    text += "; not per row, left out:";
    for (const std::string& f : s.left_out) text += " " + f;
    text += " (choose another --rows)";
  }
  return text;
}

// The files an export reads: the run file (and its journal), or a results folder's
// summary and paths; the scenario given or named. None of them may be the output.
std::vector<std::string> exportInputs(const ExportOptions& options) {
  std::vector<std::string> inputs{options.scenario_file};
  if (fs::is_directory(options.source)) {
    for (const char* file : {"summary.json", "paths.csv", "curves.csv", "table.md", "table.csv"})
      inputs.push_back((fs::path(options.source) / file).string());
  } else {
    for (const char* suffix : {"", "-wal", "-journal", "-shm"})
      inputs.push_back(options.source + suffix);
  }
  return inputs;
}

// Every output checked before any work: a folder for --all (each route.<format> in it),
// a file otherwise; none of them an input or something other than a regular file.
}  // namespace

std::vector<std::string> checkedExportOutputs(const ExportOptions& options) {
  std::vector<std::string> outputs;
  if (options.all) {
    checkOutputDirectory(options.out, "--out");
    for (const ExportFormat& f : exportFormats())
      outputs.push_back((fs::path(options.out) / (std::string("route.") + f.extension)).string());
  } else {
    outputs.push_back(options.out);
  }
  const std::vector<std::string> inputs = exportInputs(options);
  for (const std::string& output : outputs) {
    checkOutputFile(output, "--out");
    checkOutputIsNoInput(output, inputs, "--out");
  }
  return outputs;
}

bool isRunExportFormat(const std::string& format) {
  return format == "mcap" || format == "csv";
}

std::string runExportFormatNames() {
  return "mcap, csv";
}

int runRunExport(const ExportOptions& options, std::ostream& out, std::ostream& err) {
  std::unique_ptr<SqliteRunReader> run;
  std::vector<std::string> topics;
  const bool csv = options.format == "csv";
  int status = reportingBadInput(err, [&] {
    checkedExportOutputs(options);
    run = std::make_unique<SqliteRunReader>(options.source);
    topics = chosenTopics(*run, options.topics);
    if (csv && topics.size() != 1)
      throw UsageError("csv writes one topic: give --topics NAME (skyroute info lists them)");
    if (!csv && !options.rows.empty()) throw UsageError("--rows is for --format csv");
    return 0;
  });
  if (status != 0) return status;
  std::string summary;
  try {
    status = reportingBadInput(err, [&] {
      if (const fs::path folder = fs::path(options.out).parent_path(); !folder.empty())
        fs::create_directories(folder);
      writeStreamAtomically(options.out, [&](std::ostream& file) {
        summary = csv ? csvSummary(exportCsv(*run, topics.front(), options.rows, file))
                      : mcapSummary(exportMcap(*run, file, topics));
      });
      return 0;
    });
  } catch (const std::runtime_error& e) {  // the disk, not the input
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  if (status != 0) return status;
  out << "wrote " << options.out << ": " << summary << "\n";
  return 0;
}

}  // namespace skyroute
