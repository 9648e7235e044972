// How a launched run reports that it did not end well: what happened and the exit
// status (common/exit_status.h) it asks for. Thrown by the run's watch and the launch.
#pragma once

#include <stdexcept>
#include <string>

namespace skyroute {

// A run that did not end well: what happened, and the exit status it asks for.
class RunFailed : public std::runtime_error {
 public:
  RunFailed(const std::string& what, int status, bool reported = false)
      : std::runtime_error(what), status_(status), reported_(reported) {}
  int status() const { return status_; }
  // Already printed (as "error: ...") when it was found.
  bool reported() const { return reported_; }

 private:
  int status_;
  bool reported_;
};

// A secured run whose start stalled before anything ran (HeartbeatWatch::startStalled):
// the launcher may start every process again.
class StartStalled : public RunFailed {
 public:
  explicit StartStalled(const std::string& what) : RunFailed(what, 1) {}
};

}  // namespace skyroute
