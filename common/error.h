// Errors that reach the user. A ConfigError points at the exact place in a scenario
// file (file, line, column, key path) so the command can print one clear line and
// exit with status 2 before writing anything.
#pragma once

#include <cstddef>
#include <ostream>
#include <stdexcept>
#include <string>

#include "common/exit_status.h"

namespace skyroute {

// Input a user can fix (a scenario, a command line, a file that is not a run file): one
// line naming what is wrong, exit status 2, nothing written.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SourceLocation {
  std::string file;
  long long line = 0;  // 1-based; 0 when unknown (a tower list may have billions of lines)
  int column = 0;      // 1-based; 0 when unknown
};

// `text` in single quotes for an error line, cut to its first `max_bytes` bytes with the
// whole length said ("'AAAA...' (5000000 bytes)"), so that a bad field of megabytes
// gives a line a terminal can show.
std::string quotedExcerpt(const std::string& text, std::size_t max_bytes = 80);

class ConfigError : public InputError {
 public:
  ConfigError(SourceLocation where, std::string key_path, std::string message);

  const SourceLocation& where() const { return where_; }
  const std::string& keyPath() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

// A bad command-line argument (seed list, algorithm name, ...).
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

// A component's own code failed (a learner written in Python raised): not a bad
// message from a peer, so it is never counted and dropped; it ends the process, which
// reports it.
class ComponentFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `body`; bad input becomes one "error: ..." line on `err` and kExitBadInput.
// Other exceptions pass through.
template <class Body>
int reportingBadInput(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    err << "error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace skyroute
