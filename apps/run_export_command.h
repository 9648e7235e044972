// The run-file formats of `skyroute export` (mcap, csv): a recorded run as other tools
// read it, beside the mission formats a route exports to (mission_commands.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "apps/export_options.h"

namespace skyroute {

// "mcap" or "csv": formats of a whole run file rather than of one route.
bool isRunExportFormat(const std::string& format);
// The formats' names, for --format's help.
std::string runExportFormatNames();

// The paths an export will write (--out, or each route.<format> in the --out folder with
// --all), checked before any work: throws UsageError for an output that is one of the
// inputs (the run file or its journal, a results folder's files, the scenario) or that
// cannot be written as a regular file.
std::vector<std::string> checkedExportOutputs(const ExportOptions& options);

// 0; 2 for bad input (not a run file, an unknown topic, csv without exactly one topic);
// 1 when the file cannot be written.
int runRunExport(const ExportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace skyroute
