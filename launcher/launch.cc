#include "launcher/launch.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/lockstep.h"
#include "common/progress_line.h"
#include "common/seeds.h"
#include "launcher/run_setup.h"
#include "launcher/run_watch.h"
#include "launcher/supervisor.h"
#include "transport/participant_security.h"
#include "transport/process_options.h"
#include "transport/process_support.h"
#include "transport/topic_selection.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr auto kStopGrace = std::chrono::milliseconds(2000);
// A secured start that stalls is tried again, up to this many starts in all.
constexpr int kStartAttempts = 3;

// The full path of `program` as the shell would find it on $PATH.
std::string findProgram(const std::string& program, const char* option = "--via") {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  throw UsageError(std::string(option) + ": cannot find '" + program + "' on PATH");
}

// What --via may name: the processes of the run as their names without "skyroute-".
std::set<std::string> viaNames(int federation_learners) {
  if (federation_learners <= 1) return {"world", "channel", "learner"};
  std::set<std::string> names = {"channel", "aggregator", "learner"};
  for (int k = 0; k < federation_learners; ++k)
    names.insert(learnerProcessName(k).substr(std::string("skyroute-").size()));
  return names;
}

}  // namespace

RunAsked runAsked(const LaunchOptions& options) {
  return {options.scenario,      options.algorithms,           options.seeds,
          options.parallel_envs, !options.learner_exe.empty(), options.learners};
}

Launch::Launch(const LaunchOptions& options) : Launch(requestRun(runAsked(options)), options) {}

Launch::Launch(RunRequest request, const LaunchOptions& options)
    : options_(options), request_(std::move(request)) {
  if (federationLearners() > 1 && !options.learner_exe.empty()) {
    throw UsageError(
        "--learner-exe serves the lockstep learner; a federation's learners are "
        "skyroute-learner --learner-index");
  }
  run_id_ = options.run_id.empty() ? newRunId() : options.run_id;
  // A domain per run keeps concurrent runs apart (reserved in run()); the run id
  // filters anything that still crosses.
  domain_ = options.domain;
  for (const std::string& item : options.via) {
    const auto eq = item.find('=');
    const std::string process = item.substr(0, eq);
    if (eq == std::string::npos || !viaNames(federationLearners()).count(process)) {
      throw UsageError("--via '" + item + "': expected " +
                       (federationLearners() > 1
                            ? "channel=, aggregator=, learner= or learner-N= (N from 1 to " +
                                  std::to_string(federationLearners()) + ") COMMAND"
                            : std::string("world=COMMAND, channel=COMMAND or learner=COMMAND")));
    }
    std::istringstream words(item.substr(eq + 1));
    for (std::string word; words >> word;) via_[process].push_back(word);
    if (via_[process].empty()) throw UsageError("--via '" + item + "': no command");
  }
  if (!options.learner_exe.empty()) {
    std::istringstream words(options.learner_exe);
    for (std::string word; words >> word;) learner_command_.push_back(word);
    if (learner_command_.empty()) throw UsageError("--learner-exe: no command");
    learner_command_[0] = findProgram(learner_command_[0], "--learner-exe");
    if (::access(learner_command_[0].c_str(), X_OK) != 0)
      throw UsageError("--learner-exe: '" + learner_command_[0] + "' is not an executable");
  }
  if (options_.peer_timeout_s <= 0.0) {
    options_.peer_timeout_s =
        std::chrono::duration<double>(via_.empty() ? kDefaultPeerTimeout : kDefaultHostsPeerTimeout)
            .count();
  }
  if (!options.record.empty()) checkRecordPath();
  if (options.record.empty() && (!options.record_topics.empty() || !options.record_exclude.empty()))
    throw UsageError("--record-topics and --record-exclude choose what --record records");
  checkTopicSelection(options.record_topics, options.record_exclude, "--record-");
  if (!options.security.empty()) checkSecurity();
  log_dir_ = options.out.empty() ? fs::temp_directory_path() / ("skyroute-" + run_id_)
                                 : fs::path(options.out) / "logs";
}

void Launch::checkSecurity() {
  // Absolute, as the binaries' paths: a process started --via another host finds its
  // role's folder at the same path there.
  options_.security = fs::absolute(options_.security).lexically_normal().string();
  std::vector<std::string> roles = {"launcher", "channel", "learner"};
  roles.push_back(federationLearners() > 1 ? "aggregator" : "world");
  if (!options_.record.empty()) roles.push_back("recorder");
  // Every local role folder must be of the launcher's deployment: one copied from
  // another deployment starts, but no peer lets it in (found by the second hostile
  // sweep: it waited --timeout, then said "sent no heartbeat").
  const RoleFiles launcher = checkedRoleFiles({options_.security, "launcher"});
  const std::optional<std::string> ca = readFile(launcher.identity_ca);
  for (const std::string& role : roles) {
    if (everyProcessVia(role)) continue;
    const RoleFiles files = checkedRoleFiles({options_.security, role});
    if (readFile(files.identity_ca) != ca)
      throw UsageError("--security " + options_.security + ": " + files.identity_ca +
                       " is not the identity CA of the launcher's role folder: the " + role +
                       " folder is of another deployment (copy it from this one)");
  }
}

void Launch::checkRecordPath() {
  const fs::path record(options_.record);
  if (fs::exists(record))
    throw UsageError("--record " + options_.record + ": already exists; not overwritten");
  const fs::path parent = record.has_parent_path() ? record.parent_path() : fs::path(".");
  // Inside --out the directory is created with the results; elsewhere it must exist.
  const auto relative =
      options_.out.empty()
          ? fs::path("..")
          : fs::weakly_canonical(parent).lexically_relative(fs::weakly_canonical(options_.out));
  const bool inside_out = !relative.empty() && *relative.begin() != "..";
  if (!inside_out) {
    if (!fs::is_directory(parent))
      throw UsageError("--record " + options_.record + ": no directory " + parent.string());
    if (::access(parent.c_str(), W_OK) != 0)
      throw UsageError("--record " + options_.record + ": cannot write in " + parent.string());
  }
  record_dir_ = parent;
}

std::vector<std::string> Launch::recorderSelection() const {
  std::vector<std::string> args;
  const std::string topics = joinNames(options_.record_topics);
  if (!topics.empty()) args.insert(args.end(), {"--record-topics", topics});
  if (!options_.record_exclude.empty())
    args.insert(args.end(), {"--record-exclude", options_.record_exclude});
  return args;
}

std::vector<std::string> Launch::processArguments(const std::string& exe,
                                                  bool with_learners) const {
  std::vector<std::string> args =
      skyroute::processArguments(exe, {options_.scenario, run_id_, domain_, options_.timeout_s,
                                       options_.peer_timeout_s, options_.security});
  if (!options_.record.empty()) {
    args.push_back("--expect-recorder");
    const std::vector<std::string> selection = recorderSelection();
    args.insert(args.end(), selection.begin(), selection.end());
  }
  if (with_learners) {
    std::string seeds;
    for (std::uint64_t s : request_.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(s);
    args.insert(args.end(), {"--algo", options_.algorithms, "--seeds", seeds, "--parallel-envs",
                             std::to_string(request_.scenario.parallel_envs)});
  }
  return args;
}

const std::vector<std::string>* Launch::viaOf(const std::string& name) const {
  const std::string process = name.substr(std::string("skyroute-").size());
  if (const auto it = via_.find(process); it != via_.end()) return &it->second;
  // "learner=" for every learner of a federation not named on its own.
  if (process.rfind("learner-", 0) == 0)
    if (const auto it = via_.find("learner"); it != via_.end()) return &it->second;
  return nullptr;
}

bool Launch::everyProcessVia(const std::string& role) const {
  if (role != "learner" || federationLearners() <= 1) return viaOf("skyroute-" + role) != nullptr;
  for (int k = 0; k < federationLearners(); ++k)
    if (!viaOf(learnerProcessName(k))) return false;
  return true;
}

void Launch::startFederation(const StartProcess& start) const {
  const std::string bin = executableDirectory();
  const std::string learners = std::to_string(federationLearners());
  for (int k = 0; k < federationLearners(); ++k) {
    std::vector<std::string> argv = processArguments(bin + "/skyroute-learner", true);
    argv.insert(argv.end(), {"--learners", learners, "--learner-index", std::to_string(k)});
    start(learnerProcessName(k), argv);
  }
  std::vector<std::string> aggregator = processArguments(
      options_.aggregator_exe.empty() ? bin + "/skyroute-aggregator" : options_.aggregator_exe,
      true);
  aggregator.insert(aggregator.end(), {"--learners", learners});
  start("skyroute-aggregator", aggregator);
}

void Launch::startProcesses(std::vector<std::unique_ptr<ChildProcess>>& children) const {
  const std::string bin = executableDirectory();
  const StartProcess start = [&](const std::string& name, std::vector<std::string> argv) {
    if (const std::vector<std::string>* via = viaOf(name)) {
      argv.insert(argv.begin(), via->begin(), via->end());
      argv[0] = findProgram(argv[0]);
    }
    children.push_back(
        std::make_unique<ChildProcess>(name, argv, (log_dir_ / (name + ".log")).string()));
  };
  if (!options_.record.empty()) {
    std::vector<std::string> argv =
        recorderArguments(bin + "/skyroute-recorder", options_.record,
                          {options_.scenario, run_id_, domain_, options_.timeout_s,
                           options_.peer_timeout_s, options_.security});
    // The recorder takes the selection as --topics / --exclude.
    for (std::string arg : recorderSelection()) {
      if (arg.rfind("--record-", 0) == 0) arg = "--" + arg.substr(9);
      argv.push_back(arg);
    }
    start("skyroute-recorder", argv);
  }
  std::vector<std::string> channel = processArguments(
      options_.channel_exe.empty() ? bin + "/skyroute-channel" : options_.channel_exe, false);
  if (options_.answer_every_query) channel.push_back("--answer-every-query");
  if (federationLearners() > 1) {
    channel.insert(channel.end(), {"--learners", std::to_string(federationLearners())});
    start("skyroute-channel", channel);
    startFederation(start);
    return;
  }
  start("skyroute-channel", channel);
  start("skyroute-world", processArguments(bin + "/skyroute-world", true));
  if (learner_command_.empty()) {
    start("skyroute-learner", processArguments(bin + "/skyroute-learner", true));
  } else {
    std::vector<std::string> argv = processArguments(learner_command_[0], true);
    argv.insert(argv.begin() + 1, learner_command_.begin() + 1, learner_command_.end());
    start("skyroute-learner", argv);
  }
}

void Launch::announce(std::ostream& progress_out) const {
  if (options_.progress)
    for (const std::string& note : request_.scenario.placement_notes)
      progress_out << "placed: " << note << "\n";
  if (options_.progress || request_.memoryWorthStating())
    progress_out << "memory: the learner holds " << request_.memoryNote() << "\n";
}

Experiment Launch::run(std::ostream& progress_out) {
  installStopSignals();
  DomainLock domain_lock;
  if (domain_ < 0) domain_ = reserveDomain(domain_lock);
  fs::create_directories(log_dir_);
  if (!record_dir_.empty()) fs::create_directories(record_dir_);
  const auto started = SteadyClock::now();
  announce(progress_out);
  for (int attempt = 1;; ++attempt) {
    // Only a secured lockstep run's start is known to stall so (issue 30); the last
    // attempt fails as any run does.
    const bool may_restart =
        !options_.security.empty() && federationLearners() <= 1 && attempt < kStartAttempts;
    try {
      Experiment experiment = runOnce(progress_out, may_restart);
      experiment.seconds = std::chrono::duration<double>(SteadyClock::now() - started).count();
      return experiment;
    } catch (const StartStalled& e) {
      progress_out << e.what() << "; starting every process again (attempt " << attempt + 1
                   << " of " << kStartAttempts << ")" << std::endl;
      setAsideAttempt(attempt);
    }
  }
}

void Launch::setAsideAttempt(int attempt) const {
  // The logs are kept (NAME.attempt-1.log); the run file held nothing of the run yet.
  const std::string suffix = ".attempt-" + std::to_string(attempt) + ".log";
  for (const auto& entry : fs::directory_iterator(log_dir_)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".log" && name.find(".attempt-") == std::string::npos)
      fs::rename(entry.path(), log_dir_ / (entry.path().stem().string() + suffix));
  }
  if (options_.record.empty()) return;
  for (const char* tail : {"", "-wal", "-shm", "-journal"}) fs::remove(options_.record + tail);
}

Experiment Launch::runOnce(std::ostream& progress_out, bool restart_stalled_start) {
  std::vector<std::unique_ptr<ChildProcess>> children;
  const StopChildren stop_all{children, kStopGrace};
  const auto complete = [&](const RunContents& run) {
    return run.optimum && run.policies.size() == request_.learners().size();
  };
  const auto millis = [](double seconds) {
    return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
  };
  RunWatch watch(domain_, run_id_, children,
                 {millis(options_.timeout_s), millis(options_.peer_timeout_s)}, complete,
                 options_.security);
  watch.run().algorithms = request_.algorithms;
  watch.run().seeds = request_.runSeeds();
  if (restart_stalled_start) {
    const Scenario& s = request_.scenario;
    watch.restartStalledStart(HeartbeatWatch::startStallWindow(
        static_cast<long long>(s.grid.cellCount()) * static_cast<long long>(s.altitudes_m.size())));
  }

  startProcesses(children);
  watch.watchStarted();

  const long long total_episodes =
      static_cast<long long>(request_.learners().size()) * request_.scenario.learning.episodes;
  std::atomic<long long> episodes_done{0};
  std::optional<ProgressLine> progress;
  if (options_.progress && total_episodes > 0)
    progress.emplace(progress_out, "distributed training", total_episodes, episodes_done);
  try {
    while (!watch.poll(episodes_done)) {
      // A process gone quiet, and one that answers again, said at once (a partition of
      // the network or a stopped process), on their own lines.
      for (const std::string& notice : watch.takeNotices()) {
        if (progress) progress_out << "\n";
        progress_out << notice << std::endl;
      }
      if (stopRequested()) throw RunFailed("interrupted; stopped every process", kExitInterrupted);
      std::this_thread::sleep_for(kPoll);
    }
    if (!watch.shutdownSeen() || !complete(watch.run())) watch.awaitEveryPolicy();
  } catch (const StartStalled&) {
    progress.reset();
    throw;
  } catch (const RunFailed& e) {
    // Named the moment it is known; stopping the others (up to 2 s for a frozen one)
    // comes after.
    progress.reset();
    progress_out << "\nerror: " << e.what() << std::endl;
    throw RunFailed(e.what(), e.status(), /*reported=*/true);
  }
  progress.reset();
  recording_failure_ = watch.recordingFailure();
  const RunContents& run = watch.run();
  return experimentFromPolicies(request_.algorithms, request_.runSeeds(), run.policies,
                                *run.optimum, run.channel_model.empty() ? "?" : run.channel_model);
}

}  // namespace skyroute
