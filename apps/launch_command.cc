// `skyroute launch` (and `skyroute train` without --inproc): starts skyroute-channel,
// skyroute-world and skyroute-learner for one run on a DDS domain of its own, supervises
// them, collects the learners' policies from the policy topic and writes the same
// results as an in-process run.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include "apps/bad_input.h"
#include "apps/experiment.h"
#include "apps/progress_line.h"
#include "apps/report.h"
#include "apps/supervisor.h"
#include "apps/train_command.h"
#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/seeds.h"

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "learner/learner_batch.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/process_support.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;

constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr auto kStopGrace = std::chrono::milliseconds(2000);

struct Launch {
  Scenario scenario;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
  std::string run_id;
  int domain = 0;
  fs::path log_dir;
  fs::path record_dir;  // where the run file goes (created when inside --out)
  std::map<std::string, std::vector<std::string>> via;  // process -> command prefix
};

// Everything is checked before any process starts, so bad input exits 2 cleanly.
Launch prepare(const TrainOptions& options) {
  Launch launch;
  launch.scenario = loadScenario(options.scenario);
  makeChannelModel(launch.scenario);  // checks the model's parameters
  if (options.parallel_envs > 0) launch.scenario.parallel_envs = options.parallel_envs;
  launch.algorithms = parseNameList(options.algorithms);
  checkAlgorithmNames(launch.algorithms);
  launch.seeds = options.seeds.empty() ? launch.scenario.seeds : parseSeedList(options.seeds);
  const long pid = static_cast<long>(getpid());
  launch.run_id = options.run_id.empty()
                      ? "run-" + std::to_string(pid) + "-" + std::to_string(std::time(nullptr))
                      : options.run_id;
  // A domain per run keeps concurrent runs apart (reserved in runLaunch); the run id
  // filters anything that still crosses.
  launch.domain = options.domain;
  for (const std::string& item : options.via) {
    const auto eq = item.find('=');
    const std::string process = item.substr(0, eq);
    if (eq == std::string::npos ||
        (process != "world" && process != "channel" && process != "learner")) {
      throw UsageError("--via '" + item +
                       "': expected world=COMMAND, channel=COMMAND or learner=COMMAND");
    }
    std::istringstream words(item.substr(eq + 1));
    for (std::string word; words >> word;) launch.via[process].push_back(word);
    if (launch.via[process].empty()) throw UsageError("--via '" + item + "': no command");
  }
  if (!options.record.empty()) {
    const fs::path record(options.record);
    if (fs::exists(record))
      throw UsageError("--record " + options.record + ": already exists; not overwritten");
    const fs::path parent = record.has_parent_path() ? record.parent_path() : fs::path(".");
    // Inside --out the directory is created with the results; elsewhere it must exist.
    const auto relative =
        options.out.empty()
            ? fs::path("..")
            : fs::weakly_canonical(parent).lexically_relative(fs::weakly_canonical(options.out));
    const bool inside_out = !relative.empty() && *relative.begin() != "..";
    if (!inside_out) {
      if (!fs::is_directory(parent))
        throw UsageError("--record " + options.record + ": no directory " + parent.string());
      if (::access(parent.c_str(), W_OK) != 0)
        throw UsageError("--record " + options.record + ": cannot write in " + parent.string());
    }
    launch.record_dir = parent;
  }
  launch.log_dir = options.out.empty() ? fs::temp_directory_path() / ("skyroute-" + launch.run_id)
                                       : fs::path(options.out) / "logs";
  return launch;
}

std::vector<std::string> processArguments(const std::string& exe, const TrainOptions& options,
                                          const Launch& launch, bool with_learners) {
  std::vector<std::string> args = {exe,         options.scenario,
                                   "--run-id",  launch.run_id,
                                   "--domain",  std::to_string(launch.domain),
                                   "--timeout", std::to_string(options.timeout_s)};
  if (!options.record.empty()) args.push_back("--expect-recorder");
  if (with_learners) {
    std::string seeds;
    for (std::uint64_t s : launch.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(s);
    args.insert(args.end(), {"--algo", options.algorithms, "--seeds", seeds, "--parallel-envs",
                             std::to_string(launch.scenario.parallel_envs)});
  }
  return args;
}

// Reserves a DDS domain for this run on this machine: the first of 10..159, starting at
// one chosen by the pid, whose lock file this process can hold. The lock goes with the
// process, so a killed launcher frees its domain.
int reserveDomain(int& lock_fd) {
  constexpr int kFirst = 10, kCount = 150;
  const int start = static_cast<int>(getpid() % kCount);
  for (int k = 0; k < kCount; ++k) {
    const int domain = kFirst + (start + k) % kCount;
    const std::string path =
        (fs::temp_directory_path() / ("skyroute-domain-" + std::to_string(domain) + ".lock"))
            .string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      lock_fd = fd;
      return domain;
    }
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain among 10..159 on this machine");
}

// The full path of `program` as the shell would find it on $PATH.
std::string findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  throw UsageError("--via: cannot find '" + program + "' on PATH");
}

// Names the participants whose discovery lease expired: a process that stopped
// answering (hung, stopped, cut off) without exiting. Called on a DDS thread.
class PeerWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    dropped_.push_back(info.info.m_participantName.to_string());
  }
  std::vector<std::string> takeDropped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(dropped_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> dropped_;
};

class RunFailed : public std::runtime_error {
 public:
  RunFailed(const std::string& what, int status) : std::runtime_error(what), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

}  // namespace

int runLaunch(const TrainOptions& options, std::ostream& out, std::ostream& err) {
  Launch launch;
  if (const int status = reportingBadInput(err, [&] { return launch = prepare(options), 0; })) {
    return status;
  }
  installStopSignals();
  int domain_lock = -1;
  if (launch.domain < 0) launch.domain = reserveDomain(domain_lock);
  std::vector<std::unique_ptr<ChildProcess>> children;
  const auto stopAll = [&] {
    for (auto& child : children) child->stop(kStopGrace);
  };
  try {
    fs::create_directories(launch.log_dir);
    if (!launch.record_dir.empty()) fs::create_directories(launch.record_dir);
    const auto started = Clock::now();
    DdsNode node("skyroute-launch", launch.domain, qosFilePath());
    PeerWatch peers;
    node.participant()->set_listener(&peers);
    auto* policy_reader = node.makeReader<msg::PolicyPubSubType>(topic::kPolicy, profile::kRecords);
    auto* stats_reader =
        node.makeReader<msg::EpisodeStatsPubSubType>(topic::kEpisodeStats, profile::kRecords);
    auto* control_reader =
        node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
    auto* radio_reader =
        node.makeReader<msg::RadioMapPubSubType>(topic::kRadioMap, profile::kLatched);

    const std::string bin = executableDirectory();
    const std::string channel_exe =
        options.channel_exe.empty() ? bin + "/skyroute-channel" : options.channel_exe;
    const auto start = [&](const std::string& role, const std::string& exe, bool learners) {
      std::vector<std::string> argv = processArguments(exe, options, launch, learners);
      if (const auto it = launch.via.find(role); it != launch.via.end()) {
        argv.insert(argv.begin(), it->second.begin(), it->second.end());
        argv[0] = findProgram(argv[0]);
      }
      const std::string name = "skyroute-" + role;
      children.push_back(
          std::make_unique<ChildProcess>(name, argv, (launch.log_dir / (name + ".log")).string()));
    };
    if (!options.record.empty()) {
      children.push_back(std::make_unique<ChildProcess>(
          "skyroute-recorder",
          std::vector<std::string>{bin + "/skyroute-recorder", "--out", options.record, "--run-id",
                                   launch.run_id, "--domain", std::to_string(launch.domain),
                                   "--scenario", options.scenario, "--timeout",
                                   std::to_string(options.timeout_s)},
          (launch.log_dir / "skyroute-recorder.log").string()));
    }
    start("channel", channel_exe, false);
    start("world", bin + "/skyroute-world", true);
    start("learner", bin + "/skyroute-learner", true);

    const auto learners = learnerSlots(launch.algorithms, launch.seeds);
    const long long total_episodes =
        static_cast<long long>(learners.size()) * launch.scenario.learning.episodes;
    std::atomic<long long> episodes_done{0};
    std::optional<ProgressLine> progress;
    if (!options.quiet && isatty(STDERR_FILENO) && total_episodes > 0) {
      progress.emplace(err, "distributed training", total_episodes, episodes_done);
    }

    PolicyMap policies;
    std::optional<RunResult> optimum;
    std::string channel_model = "?";
    bool shutdown_seen = false;
    std::optional<std::string> abort_reason;  // the first process to give up, and why
    const auto complete = [&] { return optimum && policies.size() == learners.size(); };
    const auto takePolicies = [&] {
      takeAll<msg::Policy>(policy_reader, [&](const msg::Policy& m, const auto&) {
        if (m.run_id() != launch.run_id) return;
        RunResult run = fromPolicyMsg(m);
        if (run.algorithm == kOptimalName) {
          optimum = std::move(run);
        } else {
          policies[{run.algorithm, run.seed}] = std::move(run);
        }
      });
    };
    while (true) {
      if (stopRequested()) throw RunFailed("interrupted; stopped every process", kExitInterrupted);
      takePolicies();
      takeAll<msg::EpisodeStats>(stats_reader, [&](const msg::EpisodeStats& m, const auto&) {
        if (m.run_id() == launch.run_id)
          episodes_done += static_cast<long long>(m.episode().size());
      });
      takeAll<msg::RadioMap>(radio_reader, [&](const msg::RadioMap& m, const auto&) {
        if (m.run_id() == launch.run_id) channel_model = m.model();
      });
      takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
        if (m.run_id() != launch.run_id) return;
        if (m.command() == command::kShutdown) shutdown_seen = true;
        if (m.command() == command::kAbort && !abort_reason) {
          abort_reason = m.sender() + " aborted the run: " + m.reason();
        }
      });
      for (const std::string& name : peers.takeDropped()) {
        for (auto& child : children) {
          if (child->name() != name || child->poll()) continue;
          throw RunFailed(name +
                              " stopped answering (its DDS participant lease of 3 s "
                              "expired); stopped every process. Last lines of " +
                              child->logPath() + ":\n" + tailOfFile(child->logPath(), 12),
                          1);
        }
      }
      if (abort_reason) throw RunFailed(*abort_reason + "; stopped every process", 1);
      bool all_done = true;
      for (auto& child : children) {
        const auto status = child->poll();
        if (!status) {
          all_done = false;
          continue;
        }
        if (!exitedCleanly(*status)) {
          throw RunFailed(child->name() + " " + describeWaitStatus(*status) +
                              "; stopped the other processes. Last lines of " + child->logPath() +
                              ":\n" + tailOfFile(child->logPath(), 12),
                          1);
        }
      }
      if (all_done) {
        if (!shutdown_seen || !complete()) {
          // The records may still be in flight: give them a moment, then give up.
          const auto deadline = Clock::now() + std::chrono::seconds(5);
          while (!complete() && Clock::now() < deadline) {
            std::this_thread::sleep_for(kPoll);
            takePolicies();
          }
          if (!complete()) throw RunFailed("the processes ended without every policy arriving", 1);
        }
        break;
      }
      std::this_thread::sleep_for(kPoll);
    }
    progress.reset();

    Experiment experiment =
        experimentFromPolicies(launch.algorithms, launch.seeds, policies, *optimum, channel_model);
    experiment.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    auto rows = summarise(experiment, launch.algorithms);
    addHandovers(rows, launch.scenario);
    printTable(out, launch.scenario, experiment, rows);
    out << "distributed run " << launch.run_id << " on DDS domain " << launch.domain
        << "; process logs in " << launch.log_dir.string() << "\n";
    if (!options.out.empty()) {
      writeOutputs(options.out, launch.scenario, experiment, rows);
      out << "wrote " << options.out << "/summary.json, curves.csv, paths.csv\n";
    }
    if (!options.record.empty()) out << "recorded the run in " << options.record << "\n";
    if (!options.figures.empty()) {
      return drawFigures(options, launch.scenario, experiment, launch.algorithms, launch.seeds, out,
                         err);
    }
    return 0;
  } catch (const RunFailed& e) {
    stopAll();
    err << "\nerror: " << e.what() << "\n";
    return e.status();
  } catch (const std::exception& e) {
    stopAll();
    err << "\nerror: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace skyroute
