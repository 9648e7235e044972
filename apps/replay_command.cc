#include "apps/replay_command.h"

#include <chrono>
#include <cstring>
#include <map>
#include <ostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "apps/bad_input.h"
#include "apps/run_file.h"
#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_responder.h"
#include "common/error.h"
#include "common/rng.h"
#include "common/seeds.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "learner/learner_batch.h"
#include "recorder/sqlite_run_storage.h"
#include "sim_world/world_batch.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"
#include "transport/process_support.h"
#include "transport/raw_type.h"

namespace skyroute {
namespace {

// FNV-1a over the canonical encoding (re-encoded into a zeroed buffer, so CDR padding
// never differs between the recording and the resimulation).
std::uint64_t canonicalHash(const msg::ObservationBatch& m) {
  const auto bytes = encodePayload<msg::ObservationBatchPubSubType>(m);
  return hashName(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

template <class T>
std::string firstDifference(const char* field, const std::vector<T>& recorded,
                            const std::vector<T>& replayed) {
  if (recorded.size() != replayed.size()) {
    return std::string(field) + " has " + std::to_string(recorded.size()) + " entries recorded, " +
           std::to_string(replayed.size()) + " resimulated";
  }
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (std::memcmp(&recorded[i], &replayed[i], sizeof(T)) != 0) {
      return std::string(field) + "[" + std::to_string(i) + "]: recorded " +
             std::to_string(recorded[i]) + ", resimulated " + std::to_string(replayed[i]);
    }
  }
  return "";
}

std::string describeMismatch(const msg::ObservationBatch& a, const msg::ObservationBatch& b) {
  for (const std::string& d :
       {firstDifference("cell", a.cell(), b.cell()),
        firstDifference("heading", a.heading(), b.heading()),
        firstDifference("speed_mps", a.speed_mps(), b.speed_mps()),
        firstDifference("reward", a.reward(), b.reward()),
        firstDifference("length_m", a.length_m(), b.length_m()),
        firstDifference("reliable_length_m", a.reliable_length_m(), b.reliable_length_m()),
        firstDifference("flags", a.flags(), b.flags()),
        firstDifference("serving_site", a.serving_site(), b.serving_site()),
        firstDifference("link_site", a.link_site(), b.link_site()),
        firstDifference("link_rsrp_dbm", a.link_rsrp_dbm(), b.link_rsrp_dbm()),
        firstDifference("link_rsrq_db", a.link_rsrq_db(), b.link_rsrq_db()),
        firstDifference("link_distance_m", a.link_distance_m(), b.link_distance_m())}) {
    if (!d.empty()) return d;
  }
  return "the encodings differ";
}

int resimulate(const RunFileContents& run, const SqliteRunReader& reader, std::ostream& out,
               std::ostream& err) {
  if (!run.scenario || run.algorithms.empty()) {
    err << "error: " << run.path
        << ": the scenario or the run's learners are not in the run file\n";
    return kExitBadInput;
  }
  const Scenario& scenario = *run.scenario;
  const auto model = makeChannelModel(scenario);
  const RadioMap radio = buildRadioMap(scenario, *model);
  const GridWorld world(scenario, radio);
  WorldBatch worlds(world,
                    slotSeeds(learnerSlots(run.algorithms, run.seeds), scenario.parallel_envs));
  const std::string run_id =
      run.metadata.values.count("run_id") ? run.metadata.values.at("run_id") : "";

  std::map<std::uint32_t, std::uint64_t> recorded;  // tick -> canonical hash
  reader.forEach({topic::kObservation}, 0, INT64_MAX, [&](const StoredSample& s) {
    msg::ObservationBatch m;
    // Only this run's lockstep (another run on the same domain would be recorded too).
    if (decodePayload<msg::ObservationBatchPubSubType>(s.payload, m) && m.run_id() == run_id)
      recorded[m.tick()] = canonicalHash(m);
    return true;
  });
  long long ticks = 0;
  std::optional<std::uint32_t> mismatch;
  std::optional<msg::ObservationBatch> mismatched;
  std::string problem;
  reader.forEach({topic::kAction}, 0, INT64_MAX, [&](const StoredSample& s) {
    msg::ActionBatch m;
    if (!decodePayload<msg::ActionBatchPubSubType>(s.payload, m)) {
      problem = "an action sample does not decode";
      return false;
    }
    if (m.run_id() != run_id) return true;
    try {
      const LinkQuery query = worlds.begin(fromMsg(m));
      msg::ObservationBatch replayed = toMsg(run_id, worlds.finish(answerLinkQuery(query, radio)));
      const auto it = recorded.find(m.tick());
      if (it == recorded.end()) {
        problem = "no recorded observation for tick " + std::to_string(m.tick());
        return false;
      }
      if (it->second != canonicalHash(replayed)) {
        mismatch = m.tick();
        mismatched = std::move(replayed);
        return false;
      }
    } catch (const std::exception& e) {
      problem = "tick " + std::to_string(m.tick()) + ": " + e.what();
      return false;
    }
    ++ticks;
    return true;
  });
  if (mismatch) {
    std::string detail = "the encodings differ";
    reader.forEach({topic::kObservation}, 0, INT64_MAX, [&](const StoredSample& s) {
      msg::ObservationBatch m;
      if (!decodePayload<msg::ObservationBatchPubSubType>(s.payload, m) || m.run_id() != run_id ||
          m.tick() != *mismatch)
        return true;
      detail = describeMismatch(m, *mismatched);
      return false;
    });
    out << "MISMATCH at tick " << *mismatch << " after " << ticks << " matching ticks: " << detail
        << "\n";
    return 1;
  }
  if (!problem.empty()) {
    out << "cannot resimulate: " << problem << " (after " << ticks << " matching ticks)\n";
    return 1;
  }
  out << "resimulated " << ticks << " ticks with a fresh world and channel (" << model->name()
      << "): every observation matches the recording bit for bit\n";
  return 0;
}

const char* profileFor(const std::string& topic_name) {
  if (topic_name == topic::kScenario || topic_name == topic::kRadioMap) return profile::kLatched;
  if (topic_name == topic::kAction || topic_name == topic::kLinkQuery ||
      topic_name == topic::kLinkReport || topic_name == topic::kObservation) {
    return profile::kLockstep;
  }
  return profile::kRecords;
}

int republish(const ReplayOptions& options, const RunFileContents& run,
              const SqliteRunReader& reader, std::ostream& out) {
  std::vector<std::string> topics =
      options.topics.empty() ? std::vector<std::string>{} : parseNameList(options.topics);
  std::int64_t first = INT64_MAX;
  for (const TopicSummary& t : run.topics)
    if (t.count > 0) first = std::min(first, t.first_receive_ns);
  const std::int64_t from = first + static_cast<std::int64_t>(options.start_s * 1e9);
  const std::int64_t to =
      options.end_s < 0 ? INT64_MAX : first + static_cast<std::int64_t>(options.end_s * 1e9);

  installStopSignals();
  DdsNode node("skyroute-replay", options.domain, qosFilePath());
  std::map<std::string, eprosima::fastdds::dds::DataWriter*> writers;
  for (const TopicSummary& t : run.topics) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), t.name) == topics.end())
      continue;
    writers[t.name] = node.makeWriter(
        t.name, eprosima::fastdds::dds::TypeSupport(new RawType(t.type)), profileFor(t.name));
  }
  // Give subscribers a moment to match before the first sample.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto started = std::chrono::steady_clock::now();
  long long sent = 0;
  RawSample raw;
  reader.forEach(topics, from, to, [&](const StoredSample& s) {
    if (stopRequested()) return false;
    if (!options.fast) {
      const auto due = started + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                     static_cast<double>(s.receive_time_ns - from) / options.rate));
      std::this_thread::sleep_until(due);
    }
    raw.bytes = s.payload;
    writers.at(s.topic)->write(&raw);
    ++sent;
    return true;
  });
  for (auto& [name, writer] : writers)
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  out << "replayed " << sent << " samples of " << writers.size() << " topics on DDS domain "
      << options.domain << "\n";
  return stopRequested() ? kExitInterrupted : 0;
}

}  // namespace

CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& options) {
  CLI::App* replay = app.add_subcommand(
      "replay", "Republish a recorded run on DDS, or resimulate it and check it");
  replay->add_option("run_file", options.run_file, "Run file (SQLite) written by --record")
      ->required();
  replay->add_option("--rate", options.rate, "Speed relative to the recording")
      ->check(CLI::PositiveNumber);
  replay->add_flag("--fast", options.fast, "As fast as possible, ignoring the recorded timing");
  replay->add_option("--topics", options.topics, "Comma-separated topics to replay (default: all)");
  replay->add_option("--start", options.start_s, "Start at this many seconds into the recording");
  replay->add_option("--end", options.end_s, "Stop at this many seconds into the recording");
  replay->add_option("--domain", options.domain, "DDS domain to publish on")
      ->check(CLI::Range(0, 232));
  replay->add_flag("--resimulate", options.resimulate,
                   "Feed the recorded actions into a fresh world and channel and check every "
                   "observation bit for bit (no DDS)");
  return replay;
}

int runReplay(const ReplayOptions& options, std::ostream& out, std::ostream& err) {
  return reportingBadInput(err, [&] {
    const SqliteRunReader reader(options.run_file);
    const RunFileContents run = readRunFile(options.run_file);
    return options.resimulate ? resimulate(run, reader, out, err)
                              : republish(options, run, reader, out);
  });
}

}  // namespace skyroute
