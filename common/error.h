// Errors that reach the user. A ConfigError points at the exact place in a scenario
// file (file, line, column, key path) so the command can print one clear line and
// exit with status 2 before writing anything.
#pragma once

#include <stdexcept>
#include <string>

namespace skyroute {

// Exit status for bad input (configuration or command line), as the CLI promises.
inline constexpr int kExitBadInput = 2;

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

class ConfigError : public std::runtime_error {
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
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skyroute
