// One topic of a run file as CSV (RFC 4180) for pandas and spreadsheets: a header of the
// IDL's field names, then rows of decoded values (recorder/export/idl_types.h), samples
// in reception order. A sample gives one row per element of its row field (the type's
// first sequence, or the one asked for: per slot for the lockstep batches and episode
// statistics); a scalar field repeats on each of its rows; a sequence k times as long as
// the row field (a slot's k links) gives k columns NAME[0] .. NAME[k-1]; a sequence of
// another length is left out and named in the summary. A type without sequences gives a
// row per sample. Numbers read back exactly; an empty cell is a value the sample lacks.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "recorder/run_storage.h"

namespace skyroute {

struct CsvExportSummary {
  std::uint64_t samples = 0, rows = 0, undecodable = 0;
  std::string row_field;              // "" when the type has no sequence
  std::vector<std::string> left_out;  // sequences of another length than the row field
};

// Throws InputError for a topic the run lacks or a row field that is not a sequence of
// its type.
CsvExportSummary exportCsv(const RunReader& run, const std::string& topic,
                           const std::string& row_field, std::ostream& out);

}  // namespace skyroute
