// What every distributed run sets up before its processes start: a DDS domain of its
// own on this machine, held for the run, and the command line its processes share.
#pragma once

#include <string>
#include <vector>

namespace skyroute {

// The lock file of the reserved domain, held open (and so flock'ed) for the run and
// closed after it, the children stopped first (declare it before them).
struct DomainLock {
  int fd = -1;
  DomainLock() = default;
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  ~DomainLock();
};

// Reserves a DDS domain for this run on this machine: the first of first..first+count-1
// (launches take 10..159; the tests hold theirs above, tests/test_domain.h), starting at
// one chosen by the pid, whose lock file this process can hold. The lock goes with the
// process, so a killed launcher frees its domain. Throws std::runtime_error when none is
// free.
int reserveDomain(DomainLock& lock, int first = 10, int count = 150);

// A run's id when none is given: the launcher's pid and the time.
std::string newRunId();

// The arguments every process of a run takes (apps/process_cli.h): its scenario, the
// run's id and domain, the waits, and the deployment with --security.
struct ProcessRun {
  std::string scenario;
  std::string run_id;
  int domain = 0;
  double timeout_s = 30.0;
  double peer_timeout_s = 3.0;
  std::string security;  // empty: off
};
std::vector<std::string> processArguments(const std::string& exe, const ProcessRun& run);
// skyroute-recorder's, recording the run into the run file `record`.
std::vector<std::string> recorderArguments(const std::string& exe, const std::string& record,
                                           const ProcessRun& run);

}  // namespace skyroute
