#include "launcher/run_setup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace skyroute {

DomainLock::~DomainLock() {
  if (fd >= 0) ::close(fd);
}

int reserveDomain(DomainLock& lock, int first, int count) {
  const int start = static_cast<int>(getpid() % count);
  for (int k = 0; k < count; ++k) {
    const int domain = first + (start + k) % count;
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("skyroute-domain-" + std::to_string(domain) + ".lock"))
                                 .string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      lock.fd = fd;
      return domain;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain among " + std::to_string(first) + ".." +
                           std::to_string(first + count - 1) + " on this machine");
}

std::string newRunId() {
  return "run-" + std::to_string(static_cast<long>(getpid())) + "-" +
         std::to_string(std::time(nullptr));
}

namespace {

// What every process of the run takes: its id and domain, the waits, the deployment.
std::vector<std::string> withRunArguments(std::vector<std::string> args, const ProcessRun& run) {
  args.insert(args.end(), {"--run-id", run.run_id, "--domain", std::to_string(run.domain),
                           "--timeout", std::to_string(run.timeout_s), "--peer-timeout",
                           std::to_string(run.peer_timeout_s)});
  if (!run.security.empty()) args.insert(args.end(), {"--security", run.security});
  return args;
}

}  // namespace

std::vector<std::string> processArguments(const std::string& exe, const ProcessRun& run) {
  return withRunArguments({exe, run.scenario}, run);
}

std::vector<std::string> recorderArguments(const std::string& exe, const std::string& record,
                                           const ProcessRun& run) {
  return withRunArguments({exe, "--out", record, "--scenario", run.scenario}, run);
}

}  // namespace skyroute
