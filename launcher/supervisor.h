// Child processes of the launcher: started with their output in a log file, watched
// without blocking, stopped politely (SIGTERM) and then firmly (SIGKILL). A child is
// told to die with the launcher (PR_SET_PDEATHSIG), so no orphans stay behind even
// when the launcher itself is killed.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skyroute {

class ChildProcess {
 public:
  // Throws std::runtime_error when fork or the log file fails; a failed exec shows as
  // exit status 127 with the reason in the log.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  // kills and reaps a child still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  const std::string& logPath() const { return log_path_; }
  bool running() const { return !status_; }
  // Reaps the child if it ended; returns its wait status once it has.
  std::optional<int> poll();
  // SIGTERM, then SIGKILL after `grace`; reaps.
  void stop(std::chrono::milliseconds grace);

 private:
  std::string name_;
  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Stops every child of `children` (SIGTERM, then SIGKILL after `grace`) when it goes out
// of scope: a run's children never outlive its launch, however it ends.
struct StopChildren {
  std::vector<std::unique_ptr<ChildProcess>>& children;
  std::chrono::milliseconds grace;
  ~StopChildren() {
    for (auto& child : children) child->stop(grace);
  }
};

// "exited with status 3", "killed by signal 9 (Killed)".
std::string describeWaitStatus(int status);
bool exitedCleanly(int status);
// Whether the process exited (not killed) with status `code`.
bool exitedWith(int status, int code);

// The last `lines` lines of a text file as an error line shows them: terminal control
// codes (Fast DDS colours its log) left out, each line cut to 300 bytes.
std::string tailOfFile(const std::string& path, int lines);

// The directory of the running executable (to find the sibling process binaries).
std::string executableDirectory();

}  // namespace skyroute
