// Whole-process benchmark of the distributed runtime, all figures from one run:
//   1. the raw Fast DDS round trip of a small message between two processes (an echo
//      child), with the same QoS profile and waiting as the skyroute processes;
//   2. the lockstep step with real skyroute-world and skyroute-channel processes, at
//      batch 1, 64 and 1024, both ways in turn: action -> world -> observation with the
//      world answering the link queries from the channel's radio map (the default), and
//      action -> world -> link_query -> channel -> link_report -> world -> observation
//      (--answer-every-query): time per step (median, p99) and environment steps/s.
//   3. with --secure, the lockstep step at batch 1 and 1024 with DDS Security on (a
//      fresh deployment of `security init`, every process as its role) against off,
//      alternately in the same run; then batch 1024 again with a deployment of `security
//      init --encrypt-per-tick` (the per-tick topics' payloads encrypted too).
// This program plays the learner (uniformly random moves) so that only transport and
// the world/channel work are measured. Usage: bench_lockstep [--steps N] [--batch B] [--secure]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/allocator.h"
#include "common/lockstep.h"
#include "common/rng.h"
#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "launcher/supervisor.h"
#include "security/deployment.h"
#include "transport/control.h"
#include "transport/dds_node.h"
#include "transport/process_support.h"

namespace skyroute {
namespace {

using Clock = std::chrono::steady_clock;
const std::atomic<bool> kNever{false};

struct Percentiles {
  double median_us;
  double p99_us;
};

Percentiles percentiles(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)]};
}

// The echo child: sends every ping straight back.
int echo(int domain) {
  DdsNode node("bench-echo", domain, qosFilePath());
  auto* reader = node.makeReader<msg::ActionBatchPubSubType>("bench_ping", profile::kLockstep);
  auto* writer = node.makeWriter<msg::ActionBatchPubSubType>("bench_pong", profile::kLockstep);
  DataWaiter waiter;
  waiter.attach(reader);
  installStopSignals();
  while (!stopRequested()) {
    if (!waiter.wait(std::chrono::seconds(30), stopRequested())) break;
    takeAll<msg::ActionBatch>(reader, [&](msg::ActionBatch& m, const auto&) { writer->write(&m); });
  }
  return 0;
}

Percentiles rawRoundTrip(int domain, int samples) {
  ChildProcess child("bench-echo", {"/proc/self/exe", "--echo", std::to_string(domain)},
                     "/dev/null");
  DdsNode node("bench-ping", domain, qosFilePath());
  auto* writer = node.makeWriter<msg::ActionBatchPubSubType>("bench_ping", profile::kLockstep);
  auto* reader = node.makeReader<msg::ActionBatchPubSubType>("bench_pong", profile::kLockstep);
  waitForReaders(writer, 1, std::chrono::seconds(20), kNever);
  waitForWriters(reader, 1, std::chrono::seconds(20), kNever);
  DataWaiter waiter;
  waiter.attach(reader);
  msg::ActionBatch ping;
  ping.run_id("bench");
  ping.actions({0});
  std::vector<double> us;
  for (int i = 0; i < samples + 200; ++i) {
    ping.tick(static_cast<std::uint32_t>(i));
    const auto t0 = Clock::now();
    writer->write(&ping);
    bool got = false;
    while (!got && waiter.wait(std::chrono::seconds(5), kNever)) {
      takeAll<msg::ActionBatch>(reader, [&](const msg::ActionBatch& m, const auto&) {
        got = got || m.tick() == static_cast<std::uint32_t>(i);
      });
    }
    if (i >= 200)
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  return percentiles(us);
}

struct StepFigures {
  Percentiles step;
  double env_steps_per_s;
};

// `security`: a deployment the three processes join as their roles; empty: off.
// `every_query`: the channel answers every tick's link queries (two round trips a tick)
// instead of the world answering them from the radio map (one).
StepFigures lockstep(int domain, int batch, int steps, const std::string& scenario,
                     const std::string& security = "", bool every_query = false) {
  const std::string bin = executableDirectory();
  const std::string run_id = "bench" + std::to_string(batch);
  std::vector<std::string> common = {scenario, "--run-id", run_id, "--domain",
                                     std::to_string(domain)};
  if (!security.empty()) common.insert(common.end(), {"--security", security});
  std::vector<std::string> channel_args = {bin + "/skyroute-channel"};
  channel_args.insert(channel_args.end(), common.begin(), common.end());
  if (every_query) channel_args.push_back("--answer-every-query");
  std::vector<std::string> world_args = {bin + "/skyroute-world"};
  world_args.insert(world_args.end(), common.begin(), common.end());
  world_args.insert(world_args.end(), {"--algo", "qlearning", "--seeds", "1", "--parallel-envs",
                                       std::to_string(batch)});

  DdsNode node("bench-learner", domain, qosFilePath(), nullptr, run_id, {security, "learner"});
  auto* action_writer =
      node.makeWriter<msg::ActionBatchPubSubType>(topic::kAction, profile::kLockstep);
  auto* observation_reader =
      node.makeReader<msg::ObservationBatchPubSubType>(topic::kObservation, profile::kLockstep);
  auto* control_writer =
      node.makeWriter<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  auto* control_reader =
      node.makeReader<msg::ControlPubSubType>(topic::kControl, profile::kRecords);
  ChildProcess channel("skyroute-channel", channel_args, "/tmp/bench_channel.log");
  ChildProcess world("skyroute-world", world_args, "/tmp/bench_world.log");
  waitForReaders(action_writer, 1, std::chrono::seconds(30), kNever);
  waitForWriters(observation_reader, 1, std::chrono::seconds(30), kNever);
  {
    DataWaiter ready;
    ready.attach(control_reader);
    bool world_ready = false;
    while (!world_ready && ready.wait(std::chrono::seconds(20), kNever)) {
      takeAll<msg::Control>(control_reader, [&](const msg::Control& m, const auto&) {
        world_ready =
            world_ready || (m.sender() == "skyroute-world" && m.command() == command::kReady);
      });
    }
  }
  DataWaiter waiter;
  waiter.attach(observation_reader);
  Rng rng(1, "bench.actions");
  msg::ActionBatch actions;
  actions.run_id(run_id);
  actions.actions(std::vector<std::int32_t>(static_cast<std::size_t>(batch), kActionReset));
  std::vector<double> us;
  long long env_steps = 0;
  const auto started = Clock::now();
  for (int tick = 0; tick < steps; ++tick) {
    actions.tick(static_cast<std::uint32_t>(tick));
    const auto t0 = Clock::now();
    action_writer->write(&actions);
    std::optional<msg::ObservationBatch> obs;
    while (!obs && waiter.wait(std::chrono::seconds(10), kNever)) {
      takeAll<msg::ObservationBatch>(observation_reader,
                                     [&](msg::ObservationBatch& m, const auto&) {
                                       // Moved, as the learner's decoding does.
                                       if (m.tick() == static_cast<std::uint32_t>(tick))
                                         obs = std::move(m);
                                     });
    }
    if (!obs) {
      std::fprintf(stderr, "no observation at tick %d\n", tick);
      break;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    for (int s = 0; s < batch; ++s) {
      const auto slot = static_cast<std::size_t>(s);
      const bool over = (obs->flags()[slot] & (kTerminated | kTruncated)) != 0;
      if (actions.actions()[slot] != kActionReset) ++env_steps;
      actions.actions()[slot] = over ? kActionReset : static_cast<std::int32_t>(rng.below(4));
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
  sendControl(control_writer, run_id, "bench", command::kShutdown);
  control_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  for (int i = 0; i < 100 && (world.running() || channel.running()); ++i) {
    world.poll();
    channel.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {percentiles(us), static_cast<double>(env_steps) / seconds};
}

// Security on against off at `batch`, alternately (off, on, on, off) so that a drift of
// the machine weighs on both; the figures are the means of the two runs' medians.
void securityFigures(int domain, int batch, int steps, const std::string& scenario,
                     const std::string& deployment, const char* label) {
  double off_us = 0, on_us = 0, off_rate = 0, on_rate = 0;
  for (const bool secured : {false, true, true, false}) {
    const StepFigures f = lockstep(domain, batch, steps, scenario, secured ? deployment : "");
    (secured ? on_us : off_us) += f.step.median_us / 2;
    (secured ? on_rate : off_rate) += f.env_steps_per_s / 2;
  }
  std::printf(
      "security%s, batch %4d: step median %.1f us off, %.1f us on (%.2f x); %.3g vs %.3g "
      "environment steps/s (%.2f x)\n",
      label, batch, off_us, on_us, on_us / off_us, off_rate, on_rate, on_rate / off_rate);
}

}  // namespace
}  // namespace skyroute

int main(int argc, char** argv) {
  skyroute::keepFreedMemoryForReuse();
  if (argc == 3 && std::strcmp(argv[1], "--echo") == 0) return skyroute::echo(std::atoi(argv[2]));
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "bench_lockstep [--steps N] [--batch 1|64|1024] [--secure]: DDS round trip and lockstep "
        "step figures of this machine; --batch measures that batch alone; --secure adds batch 1 "
        "and 1024 with DDS Security on against off\n");
    return 0;
  }
  int steps = 3000;
  int only_batch = 0;  // --batch B: that batch alone (to profile one size); 0: all
  bool secure = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--batch") == 0 && i + 1 < argc) {
      only_batch = std::atoi(argv[++i]);
      if (only_batch != 1 && only_batch != 64 && only_batch != 1024) {
        std::fprintf(stderr, "bench_lockstep: --batch is 1, 64 or 1024, not %s\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--secure") == 0) {
      secure = true;
    } else {
      std::fprintf(stderr, "bench_lockstep: unknown argument %s (see --help)\n", argv[i]);
      return 2;
    }
  }
  const std::string scenario = std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml";
  const int domain = 150 + static_cast<int>(getpid() % 50);
  const auto raw = skyroute::rawRoundTrip(domain, steps);
  std::printf("raw DDS round trip (2 processes, small message): median %.1f us, p99 %.1f us\n",
              raw.median_us, raw.p99_us);
  // Each batch both ways in turn: the world answering the link queries from the radio
  // map (the default), and the channel asked each step (--answer-every-query).
  for (int batch : {1, 64, 1024}) {
    if (only_batch > 0 && batch != only_batch) continue;
    for (const bool every_query : {false, true}) {
      const auto f = skyroute::lockstep(domain, batch, batch == 1 ? steps : steps / 3, scenario, "",
                                        every_query);
      std::printf(
          "lockstep step, batch %4d, %s: median %.1f us, p99 %.1f us, %.3g environment steps/s",
          batch, every_query ? "channel asked each step" : "answered from the map  ",
          f.step.median_us, f.step.p99_us, f.env_steps_per_s);
      if (batch == 1)
        std::printf("  (%.2f x the raw round trip)", f.step.median_us / raw.median_us);
      std::printf("\n");
    }
  }
  if (secure) {
    const auto deployment =
        std::filesystem::temp_directory_path() / ("bench-security-" + std::to_string(getpid()));
    std::ostringstream progress;
    for (const bool encrypt_per_tick : {false, true}) {
      skyroute::SecurityInitOptions init;
      init.directory = (deployment / (encrypt_per_tick ? "full" : "default")).string();
      init.encrypt_per_tick = encrypt_per_tick;
      skyroute::initSecurity(init, progress);
    }
    for (int batch : {1, 1024})
      skyroute::securityFigures(domain, batch, batch == 1 ? steps : steps / 3, scenario,
                                (deployment / "default").string(), "");
    skyroute::securityFigures(domain, 1024, steps / 3, scenario, (deployment / "full").string(),
                              " with --encrypt-per-tick");
    std::filesystem::remove_all(deployment);
  }
  return 0;
}
