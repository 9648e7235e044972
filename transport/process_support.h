// What every skyroute process needs around its DDS loop: a stop flag wired to SIGINT
// and SIGTERM, dying with its parent (the launcher), timestamped log lines, and the
// count-and-drop record of bad messages.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>

#include "common/exit_status.h"

namespace skyroute {

// Set by SIGINT or SIGTERM once installStopSignals() ran.
std::atomic<bool>& stopRequested();
void installStopSignals();

// Asks the kernel to send SIGTERM to this process when its parent dies, so a killed
// launcher leaves no orphans. No effect when the parent is already gone.
void dieWithParent();

// "12:00:01.234 skyroute-world: message" on stderr.
void logLine(const std::string& process, const std::string& message);

// Bad messages are counted per reason and logged once per reason with their source;
// they are dropped and never stop the process.
class BadMessages {
 public:
  explicit BadMessages(std::string process) : process_(std::move(process)) {}
  void record(const std::string& topic, const std::string& reason, const std::string& source,
              std::uint64_t count = 1);
  std::uint64_t total() const { return total_; }
  // One line with the counts per reason (for the process's exit summary).
  std::string summary() const;

 private:
  std::string process_;
  std::map<std::string, std::uint64_t> counts_;
  std::uint64_t total_ = 0;
};

}  // namespace skyroute
