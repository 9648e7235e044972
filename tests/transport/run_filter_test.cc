// The run id filter reads the head of a serialized sample by hand: checked here against
// bytes written out by hand (CDR little and big endian) and against what the generated
// types serialize. Also the payload decoder's refusal of an empty payload (found by
// fuzz/fuzz_messages.cc: it copied from a null pointer).
#include "transport/run_filter.h"

#include <gtest/gtest.h>

#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/payload_codec.h"

namespace skyroute {
namespace {

bool has(const std::vector<std::uint8_t>& bytes, const std::string& run_id) {
  return payloadHasRunId(bytes.data(), static_cast<std::uint32_t>(bytes.size()), run_id);
}

TEST(RunIdFilter, ReadsTheRunIdAtTheHeadOfACdrSample) {
  // CDR_LE header, length 6 (five characters and the NUL), "run-7".
  const std::vector<std::uint8_t> le = {0, 1, 0, 0, 6, 0, 0, 0, 'r', 'u', 'n', '-', '7', 0};
  EXPECT_TRUE(has(le, "run-7"));
  EXPECT_FALSE(has(le, "run-8"));
  EXPECT_FALSE(has(le, "run-"));    // a prefix is not the run id
  EXPECT_FALSE(has(le, "run-77"));  // nor is a longer one
  const std::vector<std::uint8_t> be = {0, 0, 0, 0, 0, 0, 0, 6, 'r', 'u', 'n', '-', '7', 0};
  EXPECT_TRUE(has(be, "run-7"));
}

TEST(RunIdFilter, RefusesWhatIsNotASkyrouteSample) {
  EXPECT_FALSE(has({}, "run-7"));
  EXPECT_FALSE(has({0, 1, 0, 0}, "run-7"));                             // header only
  EXPECT_FALSE(has({0, 1, 0, 0, 6, 0, 0, 0, 'r', 'u', 'n'}, "run-7"));  // cut short
  EXPECT_FALSE(has({0, 1, 0, 0, 255, 255, 255, 255, 'r'}, "run-7"));    // length past the end
  // XCDR2 (0x0007) and a missing NUL are not what skyroute writes.
  EXPECT_FALSE(has({0, 7, 0, 0, 6, 0, 0, 0, 'r', 'u', 'n', '-', '7', 0}, "run-7"));
  EXPECT_FALSE(has({0, 1, 0, 0, 6, 0, 0, 0, 'r', 'u', 'n', '-', '7', 'x'}, "run-7"));
}

TEST(RunIdFilter, AgreesWithTheGeneratedTypes) {
  msg::LinkReport report;
  report.run_id("launch-42-1797");
  report.tick(9);
  report.link_rsrp_dbm({-80.5, -91.0});
  const auto bytes = encodePayload<msg::LinkReportPubSubType>(report);
  EXPECT_TRUE(has(bytes, "launch-42-1797"));
  EXPECT_FALSE(has(bytes, "launch-42-1798"));
}

TEST(PayloadCodec, AnEmptyPayloadDoesNotDecode) {
  msg::ActionBatch m;
  EXPECT_FALSE(decodePayload<msg::ActionBatchPubSubType>({}, m));
}

}  // namespace
}  // namespace skyroute
