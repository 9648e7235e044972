// The IDL subset read from text, and recorded CDR payloads decoded by it: the values the
// generated types wrote, as text that reads back exactly.
#include "recorder/export/idl_types.h"

#include <gtest/gtest.h>

#include "idl/skyroute_runPubSubTypes.h"
#include "idl/skyroute_stepPubSubTypes.h"
#include "transport/payload_codec.h"

namespace skyroute {
namespace {

TEST(IdlTypes, ReadTheSubsetWithModulesAndComments) {
  const auto structs = parseIdl(
      "// a comment\nmodule a { module b {\n/* block\n comment */ struct S {\n"
      "  unsigned long long n;  // trailing\n  sequence<string> names;\n  boolean ok;\n"
      "  long long big; unsigned short u;\n};\n}; };\nstruct T { double x; };\n");
  ASSERT_EQ(structs.size(), 2u);
  EXPECT_EQ(structs[0].name, "a::b::S");
  ASSERT_EQ(structs[0].fields.size(), 5u);
  EXPECT_EQ(structs[0].fields[0].type, IdlPrimitive::kULongLong);
  EXPECT_EQ(structs[0].fields[1].name, "names");
  EXPECT_TRUE(structs[0].fields[1].sequence);
  EXPECT_EQ(structs[0].fields[1].type, IdlPrimitive::kString);
  EXPECT_EQ(structs[0].fields[3].type, IdlPrimitive::kLongLong);
  EXPECT_EQ(structs[0].fields[4].type, IdlPrimitive::kUShort);
  EXPECT_EQ(structs[1].name, "T");
  try {
    parseIdl("struct S {\n  map<long, long> m;\n};\n");
    ADD_FAILURE() << "a map is outside the subset";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "IDL line 2: type 'map' is outside the subset");
  }
}

// An annotation (the fleet topics' @key) leaves the field as it is in the payload.
TEST(IdlTypes, AKeyAnnotationIsAFieldLikeAnyOther) {
  const auto structs = parseIdl("struct S { string run_id; @key long uav; double x; };");
  ASSERT_EQ(structs.size(), 1u);
  ASSERT_EQ(structs[0].fields.size(), 3u);
  EXPECT_EQ(structs[0].fields[1].name, "uav");
  EXPECT_EQ(structs[0].fields[1].type, IdlPrimitive::kLong);
  const IdlStruct& state = idlStructOf("skyroute::msg::FleetState");
  ASSERT_EQ(state.fields.size(), 4u);
  EXPECT_EQ(state.fields[1].name, "uav");
  EXPECT_EQ(state.fields[3].name, "state");
}

TEST(IdlTypes, DecodeWhatTheGeneratedTypeWrote) {
  msg::EpisodeStats m;
  m.run_id("run-1");
  m.tick(7);
  m.algorithm({"qlearning", "sarsa"});
  m.seed({1, 18446744073709551615ull});
  m.episode({0, -3});
  m.episode_return({-0.1, 1e300});
  m.steps({5, 6});
  m.coverage_reliability({0.5, 1.0 / 3.0});
  m.epsilon({1.0, 0.25});
  m.reached_goal({1, 0});
  const auto fields = decodeCdr(idlStructOf("skyroute::msg::EpisodeStats"),
                                encodePayload<msg::EpisodeStatsPubSubType>(m));
  ASSERT_EQ(fields.size(), 10u);
  EXPECT_EQ(fields[0].values, std::vector<std::string>{"run-1"});
  EXPECT_EQ(fields[1].values, std::vector<std::string>{"7"});
  EXPECT_EQ(fields[2].values, (std::vector<std::string>{"qlearning", "sarsa"}));
  EXPECT_EQ(fields[3].values, (std::vector<std::string>{"1", "18446744073709551615"}));
  EXPECT_EQ(fields[4].values, (std::vector<std::string>{"0", "-3"}));
  EXPECT_EQ(fields[5].values, (std::vector<std::string>{"-0.1", "1e+300"}));
  EXPECT_EQ(fields[7].values, (std::vector<std::string>{"0.5", "0.3333333333333333"}));
  EXPECT_EQ(fields[9].values, (std::vector<std::string>{"1", "0"}));
}

// A radio map recorded before outage_probability: the field reads as empty; a payload
// cut inside a field is refused.
TEST(IdlTypes, AnOlderPayloadReadsItsNewFieldsAsEmpty) {
  msg::RadioMap m;
  m.run_id("r");
  m.cols(2);
  m.rows(1);
  m.reliable({1, 0});
  m.zone_layer({0});
  auto bytes = encodePayload<msg::RadioMapPubSubType>(m);
  // outage_probability, the mobility legs' 6 fields and answers_from_map
  bytes.resize(bytes.size() - 32);
  const IdlStruct& type = idlStructOf("skyroute::msg::RadioMap");
  const auto fields = decodeCdr(type, bytes);
  const std::size_t zone_layer = type.fields.size() - 9;
  EXPECT_EQ(type.fields[zone_layer + 1].name, "outage_probability");
  EXPECT_EQ(type.fields.back().name, "answers_from_map");
  for (std::size_t f = zone_layer + 1; f < type.fields.size(); ++f)
    EXPECT_EQ(fields[f].values.size(), 0u) << type.fields[f].name;
  EXPECT_EQ(fields[zone_layer].values, std::vector<std::string>{"0"});
  bytes.resize(bytes.size() - 2);
  EXPECT_THROW(decodeCdr(type, bytes), std::invalid_argument);
  EXPECT_THROW(decodeCdr(type, {0, 9, 0, 0}), std::invalid_argument);  // no such encoding
}

}  // namespace
}  // namespace skyroute
