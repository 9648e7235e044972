// libFuzzer target: the checks every received message passes (transport/messages.h)
// and the run id filter (transport/run_filter.h), and the exports' IDL-driven decoder
// (recorder/export/idl_types.h) of the same payload. The first byte picks the topic type,
// the rest is the serialized sample as it comes off the wire (or out of a run file).
// Every input decodes and converts, or is refused (decode failure, BadMessage); a
// crash, a sanitizer report or any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "recorder/export/idl_types.h"
#include "transport/messages.h"
#include "transport/payload_codec.h"
#include "transport/run_filter.h"

namespace {

using namespace skyroute;

template <class PubSubType, class Convert>
void check(const std::vector<std::uint8_t>& payload, Convert convert) {
  typename PubSubType::type message;
  if (!decodePayload<PubSubType>(payload, message)) return;
  try {
    convert(message);
  } catch (const BadMessage&) {
    // Refused by its checks: as it should be.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::vector<std::uint8_t> payload(data + 1, data + size);
  payloadHasRunId(payload.data(), static_cast<std::uint32_t>(payload.size()), "run-1");
  const Grid grid{4, 2, 250.0};
  static const char* const kTypes[] = {"ActionBatch",      "LinkQuery", "LinkReport",
                                       "ObservationBatch", "RadioMap",  "Policy"};
  try {
    decodeCdr(idlStructOf(std::string("skyroute::msg::") + kTypes[data[0] % 6]), payload);
  } catch (const std::invalid_argument&) {
    // Refused: cut inside a field, or not CDR.
  }
  switch (data[0] % 6) {
    case 0:
      check<msg::ActionBatchPubSubType>(payload, [](const auto& m) { fromMsg(m); });
      break;
    case 1:
      check<msg::LinkQueryPubSubType>(payload, [](const auto& m) { fromMsg(m); });
      break;
    case 2:
      check<msg::LinkReportPubSubType>(payload, [](const auto& m) { fromMsg(m); });
      break;
    case 3:
      check<msg::ObservationBatchPubSubType>(payload, [](const auto& m) { fromMsg(m); });
      break;
    case 4:
      check<msg::RadioMapPubSubType>(payload, [&](const auto& m) { fromMsg(m, grid); });
      break;
    default:
      check<msg::PolicyPubSubType>(payload, [](const auto& m) { fromPolicyMsg(m); });
  }
  return 0;
}
