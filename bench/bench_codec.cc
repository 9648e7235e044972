// The work of one lockstep tick without the transport: the world's and the channel's
// steps, the conversions to and from the IDL types and CDR (de)serialisation of every
// message, at batch 1, 64 and 1024. Subtracted from bench_lockstep's step time it shows
// what the DDS transport itself costs.
#include <benchmark/benchmark.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/link_responder.h"
#include "common/allocator.h"
#include "common/rng.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "sim_world/world_batch.h"
#include "transport/messages.h"

namespace skyroute {
namespace {

template <class PubSub, class Message>
Message roundTrip(const Message& message) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<Message*>(&message))());
  type.serialize(const_cast<Message*>(&message), &payload);
  Message out;
  type.deserialize(&payload, &out);
  return out;
}

void BM_TickWithoutTransport(benchmark::State& state) {
  const Scenario scenario =
      loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/paper.yaml");
  const RadioMap radio = buildRadioMap(scenario, *makeChannelModel(scenario));
  const GridWorld world(scenario, radio);
  const auto slots = static_cast<std::size_t>(state.range(0));
  WorldBatch worlds(world, std::vector<std::uint64_t>(slots, 1));
  Rng rng(1, "bench");
  ActionBatch actions{0, std::vector<std::int32_t>(slots, kActionReset)};
  for (auto _ : state) {
    const auto action_msg = roundTrip<msg::ActionBatchPubSubType>(toMsg("r", actions));
    const auto query_msg =
        roundTrip<msg::LinkQueryPubSubType>(toMsg("r", worlds.begin(fromMsg(action_msg))));
    const auto report_msg = roundTrip<msg::LinkReportPubSubType>(
        toMsg("r", answerLinkQuery(fromMsg(query_msg), radio)));
    // Decoded as the learner does, the message's columns moved into the batch.
    const ObservationBatch obs = fromMsg(
        roundTrip<msg::ObservationBatchPubSubType>(toMsg("r", worlds.finish(fromMsg(report_msg)))));
    ++actions.tick;
    for (std::size_t s = 0; s < slots; ++s) {
      actions.actions[s] = (obs.flags[s] & (kTerminated | kTruncated))
                               ? kActionReset
                               : static_cast<std::int32_t>(rng.below(4));
    }
  }
  state.counters["env_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_TickWithoutTransport)->Arg(1)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace skyroute

int main(int argc, char** argv) {
  // Without this the 1024 case measures page faults, not the codec (see allocator.h).
  skyroute::keepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
