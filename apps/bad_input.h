// How every subcommand reports bad input: one "error: ..." line and exit status 2.
#pragma once

#include <ostream>

#include "common/error.h"
#include "recorder/run_storage.h"

namespace skyroute {

// Runs `body`; a bad scenario, command line or run file becomes one line on `err` and
// kExitBadInput. Other exceptions pass through.
template <class Body>
int reportingBadInput(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const UsageError& e) {
    err << "error: " << e.what() << "\n";
  } catch (const RunStorageError& e) {
    err << "error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace skyroute
