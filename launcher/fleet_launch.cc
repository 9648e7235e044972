#include "launcher/fleet_launch.h"

#include <filesystem>
#include <map>
#include <memory>
#include <ostream>

#include "common/error.h"
#include "common/progress_line.h"
#include "idl/skyroute_fleetPubSubTypes.h"
#include "launcher/run_setup.h"
#include "launcher/run_watch.h"
#include "launcher/supervisor.h"
#include "transport/fleet_messages.h"
#include "transport/process_options.h"
#include "transport/process_support.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;
// The longest wait between two looks at the processes; the channel's samples are taken
// as soon as they arrive (a reader's history of samples not yet taken is searched
// through at each arrival: a thousand UAVs' links of 20 ms made the flight quadratic).
constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr auto kStopGrace = std::chrono::milliseconds(2000);

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

// The channel's samples as they arrive, checked, then laid out as networkOver's timeline.
class ChannelSamples {
 public:
  ChannelSamples(const FleetFlight& flight, int sites) : flight_(flight), sites_(sites) {}

  void take(eprosima::fastdds::dds::DataReader* links, eprosima::fastdds::dds::DataReader* sites) {
    const std::size_t uavs = flight_.routes.size();
    const auto site_count = static_cast<std::size_t>(sites_);
    takeAll<msg::FleetLink>(links, [&](const msg::FleetLink& m, const auto&) {
      try {
        const FleetUavLink link = fromMsg(m, uavs, site_count);
        if (link.tick < flight_.samples) links_[link.tick][link.uav] = link;
      } catch (const BadMessage&) {
        ++bad_;  // a missing sample is named at the end
      }
    });
    takeAll<msg::FleetSites>(sites, [&](const msg::FleetSites& m, const auto&) {
      try {
        FleetSiteSample s = fromMsg(m, site_count);
        if (s.tick < flight_.samples) sites_by_tick_[s.tick] = std::move(s);
      } catch (const BadMessage&) {
        ++bad_;
      }
    });
  }
  long long sitesHeard() const { return static_cast<long long>(sites_by_tick_.size()); }
  bool complete() const { return sites_by_tick_.size() == flight_.samples; }

  FleetNetworkTimeline timeline() const {
    if (!complete()) {
      throw RunFailed("the channel ended the run with " + std::to_string(sitesHeard()) + " of " +
                          std::to_string(flight_.samples) + " samples arrived (" +
                          std::to_string(bad_) + " bad)",
                      1);
    }
    NetworkTimelineBuilder builder(flight_.sample_s, flight_.routes.size());
    for (std::uint32_t k = 0; k < flight_.samples; ++k) {
      NetworkInstant n;
      n.site_load = sites_by_tick_.at(k).load;
      n.rise_db = sites_by_tick_.at(k).rise_db;
      std::vector<int> who;
      if (const auto it = links_.find(k); it != links_.end()) {
        for (const auto& [uav, link] : it->second) {
          who.push_back(uav);
          n.serving.push_back(link.serving_site);
          n.sinr_db.push_back(link.sinr_db);
          n.share.push_back(link.share);
          n.rate_kbps.push_back(link.rate_kbps);
          n.outage.push_back(link.outage ? 1 : 0);
          n.rb_power_dbm.push_back(link.rb_power_dbm);
        }
      }
      builder.add(static_cast<double>(k) * flight_.sample_s, who, n);
    }
    return std::move(builder).finish(sites_);
  }

 private:
  const FleetFlight& flight_;
  const int sites_;
  std::map<std::uint32_t, std::map<int, FleetUavLink>> links_;  // per sample, per UAV
  std::map<std::uint32_t, FleetSiteSample> sites_by_tick_;
  long long bad_ = 0;
};

void startFleetProcesses(const FleetLaunchOptions& options, const ProcessRun& run,
                         const fs::path& log_dir,
                         std::vector<std::unique_ptr<ChildProcess>>& children) {
  const std::string bin = executableDirectory();
  const std::string worlds = std::to_string(options.worlds);
  const auto start = [&](const std::string& name, std::vector<std::string> argv) {
    if (!options.record.empty() && name != "skyroute-recorder") argv.push_back("--expect-recorder");
    children.push_back(
        std::make_unique<ChildProcess>(name, argv, (log_dir / (name + ".log")).string()));
  };
  if (!options.record.empty())
    start("skyroute-recorder", recorderArguments(bin + "/skyroute-recorder", options.record, run));
  std::vector<std::string> channel = processArguments(bin + "/skyroute-channel", run);
  channel.insert(channel.end(), {"--fleet", "--worlds", worlds});
  start("skyroute-channel", channel);
  for (int i = 0; i < options.worlds; ++i) {
    std::vector<std::string> world = processArguments(bin + "/skyroute-world", run);
    world.insert(world.end(), {"--fleet", "--worlds", worlds, "--world-index", std::to_string(i)});
    start(worldProcessName(options.worlds, i), world);
  }
}

}  // namespace

void checkFleetWorlds(int worlds, std::size_t uavs) {
  if (worlds < 1 || static_cast<std::size_t>(worlds) > uavs) {
    throw UsageError("--worlds " + std::to_string(worlds) + ": between 1 and the " +
                     std::to_string(uavs) + " UAVs of the fleet");
  }
}

FleetNetworkTimeline flyFleet(const FleetLaunchOptions& options, const Scenario& scenario,
                              const NetworkMap& map, const FleetPlan& plan,
                              std::ostream& progress_out) {
  checkFleetWorlds(options.worlds, plan.routes.size());
  const double sample_s = scenario.fleet.network.sample_s;
  const FleetFlight flight{plan.algorithm, sample_s,
                           flightSamples(sample_s, flightEnd(scenario, plan.routes)), plan.routes};
  installStopSignals();
  DomainLock domain_lock;
  ProcessRun run{options.scenario,
                 newRunId(),
                 reserveDomain(domain_lock),
                 options.timeout_s,
                 options.peer_timeout_s > 0.0
                     ? options.peer_timeout_s
                     : std::chrono::duration<double>(kDefaultPeerTimeout).count(),
                 /*security=*/""};
  const fs::path log_dir = options.log_dir.empty()
                               ? fs::temp_directory_path() / ("skyroute-" + run.run_id)
                               : fs::path(options.log_dir);
  fs::create_directories(log_dir);
  std::vector<std::unique_ptr<ChildProcess>> children;
  const StopChildren stop_all{children, kStopGrace};
  RunWatch watch(run.domain, run.run_id, children,
                 {millis(options.timeout_s), millis(run.peer_timeout_s)},
                 [](const RunContents&) { return true; });
  DdsNode& node = watch.node();
  auto* plan_writer =
      node.makeWriter<msg::FleetPlanPubSubType>(topic::kFleetPlan, profile::kLatched);
  auto* link_reader = node.makeRunReader<msg::FleetLinkPubSubType>(
      topic::kFleetLink, profile::kFleetRecords, run.run_id);
  auto* sites_reader = node.makeRunReader<msg::FleetSitesPubSubType>(
      topic::kFleetSites, profile::kFleetRecords, run.run_id);
  msg::FleetPlan plan_message = toMsg(run.run_id, flight);
  if (!plan_writer->write(&plan_message)) throw RunFailed("could not publish the fleet plan", 1);

  startFleetProcesses(options, run, log_dir, children);
  watch.watchStarted();
  ChannelSamples samples(flight, map.sites);
  DataWaiter arrivals;
  arrivals.attach(link_reader);
  arrivals.attach(sites_reader);
  std::atomic<long long> done{0}, ignored{0};
  std::optional<ProgressLine> progress;
  if (options.progress && flight.samples > 0)
    progress.emplace(progress_out, "flying " + plan.algorithm, flight.samples, done);
  try {
    while (!watch.poll(ignored)) {
      samples.take(link_reader, sites_reader);
      // The run is over: the plan's writer leaves, so the recorder sees every writer of
      // the run gone and finishes the file at once.
      if (watch.shutdownSeen() && plan_writer) {
        node.deleteWriter(plan_writer);
        plan_writer = nullptr;
      }
      done = samples.sitesHeard();
      for (const std::string& notice : watch.takeNotices()) {
        if (progress) progress_out << "\n";
        progress_out << notice << std::endl;
      }
      if (stopRequested()) throw RunFailed("interrupted; stopped every process", kExitInterrupted);
      arrivals.wait(kPoll, stopRequested());
    }
    samples.take(link_reader, sites_reader);  // the channel's last, acknowledged before it left
    progress.reset();
    return samples.timeline();
  } catch (const RunFailed& e) {
    progress.reset();
    progress_out << "\nerror: " << e.what() << std::endl;
    throw RunFailed(e.what(), e.status(), /*reported=*/true);
  }
}

}  // namespace skyroute
