// rewards.outage_per_s, on a hand-built line of nine 100 m cells with a site 1 m below
// the UAV at each end (x = 50 and 850 m): the SINR is symmetric about x = 450, and a
// threshold of the SINR at x = 300 puts the link out on (300, 600), so of the cells'
// centres (50, 150, ..., 850) those at 350, 450 and 550 are out. The ideal disc model
// has no shadowing and no fading: their outage probability is 1, every other one 0.
#include <cstdio>

#include <gtest/gtest.h>

#include "cellular_channel/interference.h"
#include "cellular_channel/link_responder.h"
#include "tests/test_world.h"

namespace skyroute {
namespace {

std::string lineYaml(const std::string& extra) {
  return "name: line\narea: {width_m: 900, height_m: 100, cell_size_m: 100}\n"
         "flight: {altitude_m: 80, speed_mps: 15}\n"
         "sites: [{name: A, x_m: 50, y_m: 50, antenna_height_m: 79}, "
         "{name: B, x_m: 850, y_m: 50, antenna_height_m: 79}]\n"
         "start: [0, 0]\ngoal: [8, 0]\nchannel: {model: ideal_disc}\n" +
         extra;
}

// metrics.outage.sinr_db at the SINR of x = 300 m, written exactly.
std::string outageAt300() {
  const Scenario probe = parseScenario(lineYaml(""), "line.yaml");
  const auto model = makeChannelModel(probe);
  const std::vector<double> rsrp = {model->link(probe.sites, 0, {300.0, 50.0}, 80.0).rsrp_dbm,
                                    model->link(probe.sites, 1, {300.0, 50.0}, 80.0).rsrp_dbm};
  char text[80];
  std::snprintf(text, sizeof text, "metrics: {outage: {sinr_db: %.17g}}\n",
                sinrDb(rsrp, 0, probe.channel.interference));
  return text;
}

constexpr int kEast = 0;

TEST(OutageReward, TheRadioMapHoldsEachCentresOutageProbability) {
  const test::TestWorld h(lineYaml(outageAt300() + "rewards: {outage_per_s: -0.5}\n"));
  EXPECT_EQ(h.radio.outage_probability,
            (std::vector<double>{0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0}));
  // Without the key the map holds none, and a cell's link says 0.
  const test::TestWorld paper(lineYaml(outageAt300()));
  EXPECT_TRUE(paper.radio.outage_probability.empty());
  EXPECT_EQ(paper.radio.cellLink(4).outage_probability, 0.0);
}

// A move into an out cell pays outage_per_s x 1 x its 100 m / 15 m/s; one into a cell
// in coverage pays nothing more; the goal move is flown too and pays its share.
TEST(OutageReward, AMoveIntoAnOutCellPaysItsSecondsInOutage) {
  const std::string outage = outageAt300();
  const test::TestWorld h(lineYaml(outage + "rewards: {outage_per_s: -0.5}\n"));
  const test::TestWorld paper(lineYaml(outage));
  for (int cell = 0; cell < 8; ++cell) {
    const double without = paper.world.transition(cell, kEast).reward;
    const double expected =
        cell + 1 >= 3 && cell + 1 <= 5 ? without + -0.5 * (100.0 / 15.0) : without;
    EXPECT_EQ(h.world.transition(cell, kEast).reward, expected) << "from cell " << cell;
  }
  // Stepping the world pays what the table holds, with the report's probability.
  test::TestWorld stepped(lineYaml(outage + "rewards: {outage_per_s: -0.5}\n"));
  stepped.world.reset(1);
  double total = 0.0;
  for (int k = 0; k < 8; ++k) total += stepped.world.step(kEast).reward;
  double table = 0.0;
  for (int cell = 0; cell < 8; ++cell) table += h.world.transition(cell, kEast).reward;
  EXPECT_EQ(total, table);
  EXPECT_EQ(stepped.world.stats().episode_return, table);
}

// The channel process's link report carries the probability per slot, so the world in
// another process pays the same reward.
TEST(OutageReward, TheLinkReportCarriesTheProbability) {
  const test::TestWorld h(lineYaml(outageAt300() + "rewards: {outage_per_s: -0.5}\n"));
  const LinkReport report = answerLinkQuery(LinkQuery{7, {2, 3, -1}}, h.radio);
  EXPECT_EQ(report.outage_probability, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(report.cellLink(1).outage_probability, 1.0);
  const test::TestWorld paper(lineYaml(outageAt300()));
  EXPECT_TRUE(answerLinkQuery(LinkQuery{7, {2, 3}}, paper.radio).outage_probability.empty());
}

}  // namespace
}  // namespace skyroute
