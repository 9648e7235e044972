#include "recorder/playback/resimulation.h"

#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_responder.h"
#include "common/lockstep.h"
#include "common/rng.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "sim_world/world_batch.h"
#include "transport/dds_node.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"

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

// Observation batches of the run `run_id` in the file, visited in recording order.
template <class Visit>
void forEachObservation(const RunReader& reader, const std::string& run_id, Visit&& visit) {
  reader.forEach({topic::kObservation}, 0, INT64_MAX, [&](const StoredSample& s) {
    msg::ObservationBatch m;
    // Only this run's lockstep (another run on the same domain would be recorded too).
    if (!decodePayload<msg::ObservationBatchPubSubType>(s.payload, m) || m.run_id() != run_id)
      return true;
    return visit(m);
  });
}

// The world and the channel of the run, rebuilt from its scenario, stepping each
// recorded action batch as the processes did.
struct Resimulation {
  Resimulation(const RunFileContents& run)
      : model(makeChannelModel(*run.scenario)),
        radio(buildRadioMap(*run.scenario, *model)),
        worlds(GridWorld(*run.scenario, radio),
               slotSeeds(learnerSlots(run.algorithms, run.seeds), run.scenario->parallel_envs)),
        run_id(run.runId()) {}

  // False at the first action batch whose observation differs or cannot be checked
  // (`problem` or `mismatch` says which).
  bool step(const msg::ActionBatch& m, const std::map<std::uint32_t, std::uint64_t>& recorded) {
    try {
      const LinkQuery query = worlds.begin(fromMsg(m));
      msg::ObservationBatch replayed = toMsg(run_id, worlds.finish(answerLinkQuery(query, radio)));
      const auto it = recorded.find(m.tick());
      if (it == recorded.end()) {
        problem = "no recorded observation for tick " + std::to_string(m.tick());
        unanswered_tick = m.tick();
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
  }

  std::unique_ptr<ChannelModel> model;
  RadioMap radio;
  WorldBatch worlds;
  std::string run_id;
  long long ticks = 0;
  std::optional<std::uint32_t> mismatch;
  std::optional<msg::ObservationBatch> mismatched;
  std::string problem;
  std::optional<std::uint32_t> unanswered_tick;  // an action whose observation is not there
};

}  // namespace

int resimulate(const RunFileContents& run, const RunReader& reader, std::ostream& out,
               std::ostream& err) {
  if (!run.scenario || run.algorithms.empty()) {
    err << "error: " << run.path
        << ": the scenario or the run's learners are not in the run file\n";
    return kExitBadInput;
  }
  Resimulation sim(run);
  std::map<std::uint32_t, std::uint64_t> recorded;  // tick -> canonical hash
  forEachObservation(reader, sim.run_id, [&](const msg::ObservationBatch& m) {
    recorded[m.tick()] = canonicalHash(m);
    return true;
  });
  if (recorded.empty() && run.complete) {
    err << "error: " << run.path << ": holds no " << topic::kObservation
        << " samples to compare with: the default recording leaves them out (they are "
           "derived); record with --record-topics all to resimulate\n";
    return kExitBadInput;
  }
  reader.forEach({topic::kAction}, 0, INT64_MAX, [&](const StoredSample& s) {
    msg::ActionBatch m;
    if (!decodePayload<msg::ActionBatchPubSubType>(s.payload, m)) {
      sim.problem = "an action sample does not decode";
      return false;
    }
    return m.run_id() != sim.run_id || sim.step(m, recorded);
  });
  if (sim.mismatch) {
    std::string detail = "the encodings differ";
    forEachObservation(reader, sim.run_id, [&](const msg::ObservationBatch& m) {
      if (m.tick() != *sim.mismatch) return true;
      detail = describeMismatch(m, *sim.mismatched);
      return false;
    });
    out << "MISMATCH at tick " << *sim.mismatch << " after " << sim.ticks
        << " matching ticks: " << detail << "\n";
    return kExitFailed;
  }
  // A recorder that stopped early may hold an action whose observation it never stored:
  // the end of what it has, not a difference.
  if (!run.complete && (sim.problem.empty() || sim.unanswered_tick)) {
    out << "the recording is INCOMPLETE (its recorder stopped early): resimulated its " << sim.ticks
        << " ticks with a fresh world and channel (" << sim.model->name()
        << "), every observation it holds matches bit for bit\n";
    return kExitOk;
  }
  if (!sim.problem.empty()) {
    out << "cannot resimulate: " << sim.problem << " (after " << sim.ticks << " matching ticks)\n";
    return kExitFailed;
  }
  out << "resimulated " << sim.ticks << " ticks with a fresh world and channel ("
      << sim.model->name() << "): every observation matches the recording bit for bit\n";
  return kExitOk;
}

}  // namespace skyroute
