// Resimulating a run file: feeds every recorded action batch into a fresh world and
// channel built from the stored scenario, and compares each observation with the
// recorded one by a hash of its canonical encoding (re-encoded into a zeroed buffer,
// since CDR padding bytes of a reused DDS buffer are not defined). No DDS.
#pragma once

#include <iosfwd>

#include "recorder/playback/run_file.h"

namespace skyroute {

// 0 when every observation matches; 1 at the first difference (named by field and
// slot on `out`) or when the file cannot be resimulated; 2 when it lacks the scenario.
int resimulate(const RunFileContents& run, const RunReader& reader, std::ostream& out,
               std::ostream& err);

}  // namespace skyroute
