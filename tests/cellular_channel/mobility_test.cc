// The UE's mobility state machine (cellular_channel/mobility.h) on constructed links
// whose every event is worked out by hand below: a crossing of two sites, deep fades
// shorter and longer than what T310 allows, a return within the ping-pong time, a
// handover into a cell too weak to take it, A2/A4, two triggering cells, and A3 by
// height; then along a flown path of a real scenario.
#include "cellular_channel/mobility.h"

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/handover.h"
#include "common/scenario.h"

namespace skyroute {
namespace {

// Links given as functions of time: RSRP per site, and one SINR per site.
class FunctionView : public RadioView {
 public:
  using Level = std::function<double(double t)>;
  FunctionView(std::vector<Level> rsrp, std::vector<Level> sinr)
      : rsrp_(std::move(rsrp)), sinr_(std::move(sinr)) {}
  void measure(double t, int, std::vector<CellSample>& out) override {
    out.clear();
    for (std::size_t s = 0; s < rsrp_.size(); ++s)
      if (measured_(static_cast<int>(s), t))
        out.push_back({static_cast<int>(s), rsrp_[s](t), rsrp_[s](t) + 70.0});  // RSRQ: a shift
  }
  double sinrDb(double t, int site) override { return sinr_[static_cast<std::size_t>(site)](t); }
  int strongest(double t) override {
    int best = 0;
    for (std::size_t s = 1; s < rsrp_.size(); ++s)
      if (rsrp_[s](t) > rsrp_[static_cast<std::size_t>(best)](t)) best = static_cast<int>(s);
    return best;
  }
  double altitudeM(double t) override { return altitude_(t); }
  double flownM(double t) override { return 10.0 * t; }
  Level altitude_ = [](double) { return 80.0; };
  std::function<bool(int site, double t)> measured_ = [](int, double) { return true; };

 private:
  std::vector<Level> rsrp_, sinr_;
};

FunctionView::Level constant(double v) {
  return [v](double) { return v; };
}

const MobilityEvent* only(const MobilityTrace& trace, MobilityEventKind kind) {
  const MobilityEvent* found = nullptr;
  for (const MobilityEvent& e : trace.events) {
    if (e.kind != kind) continue;
    EXPECT_EQ(found, nullptr) << "more than one " << mobilityEventName(kind);
    found = &e;
  }
  return found;
}

// A falls 1 dB/s from -80 dBm, B rises 1 dB/s from -100.1 dBm. With neither layer-1
// averaging nor the layer-3 filter, A3's B - 3 > A holds for t > 11.55 s: first
// measured at 11.6 s (the 200 ms grid), still at 11.8 s, so the 256 ms time-to-trigger
// (26 frames) ends at 11.86 s; the execution's 50 ms (5 frames) ends at 11.91 s, where
// B serves. Layer-1 averaging (the default) reports the mean of the period's 20 frames,
// t - 0.19 .. t, which for a steady slope is the value at t - 0.095 s: A3 then holds
// for t > 11.645 s, measured at 11.8 s, done at 12.11 s. The layer-3 filter (k = 4,
// a = 1/2) lags a steady slope of s per measurement by s (1 - a) / a = 0.2 dB for each
// cell: t > 11.845 s, measured at 12.0 s, done at 12.31 s.
TEST(Mobility, TwoSitesCrossingHandOverOnceAtTheWorkedOutTime) {
  FunctionView view({[](double t) { return -80.0 - t; }, [](double t) { return -100.1 + t; }},
                    {constant(20.0), constant(20.0)});
  MobilitySpec spec;
  spec.filter_k = 0;
  spec.l1_averaging = false;
  const MobilityTrace trace = flyMobility(view, 20.0, spec);
  EXPECT_EQ(trace.metrics.handovers, 1);
  EXPECT_EQ(trace.metrics.ping_pongs, 0);
  EXPECT_EQ(trace.metrics.radio_link_failures, 0);
  EXPECT_DOUBLE_EQ(trace.metrics.interruption_s, 0.05);
  const MobilityEvent* h = only(trace, MobilityEventKind::kHandover);
  ASSERT_NE(h, nullptr);
  EXPECT_NEAR(h->time_s, 11.91, 1e-9);
  EXPECT_EQ(h->from, 0);
  EXPECT_EQ(h->to, 1);
  EXPECT_NEAR(h->flown_m, 119.1, 1e-9);
  EXPECT_DOUBLE_EQ(trace.metrics.flown_m, 200.0);
  EXPECT_DOUBLE_EQ(trace.metrics.handoversPerKm(), 5.0);
  // The serving cell at each measurement: A until 11.8 s, B from 12.0 s.
  ASSERT_EQ(trace.serving.size(), 101u);
  EXPECT_EQ(trace.serving[59], 0);
  EXPECT_EQ(trace.serving[60], 1);

  spec.l1_averaging = true;
  const MobilityTrace averaged_trace = flyMobility(view, 20.0, spec);
  const MobilityEvent* averaged = only(averaged_trace, MobilityEventKind::kHandover);
  ASSERT_NE(averaged, nullptr);
  EXPECT_NEAR(averaged->time_s, 12.11, 1e-9);
  const MobilityTrace filtered = flyMobility(view, 20.0, MobilitySpec{});
  const MobilityEvent* f = only(filtered, MobilityEventKind::kHandover);
  ASSERT_NE(f, nullptr);
  EXPECT_NEAR(f->time_s, 12.31, 1e-9);
}

// One site; its SINR is 10 dB but -10 dB (below Qout, -5 dB) from 5 s for `fade_s`.
// Out-of-sync: 20 frames below Qout make one indication, the 6th (N310) at frame
// 500 + 120 - 1 = 619 starts T310 (100 frames): it expires at frame 719 unless two
// in-sync indications (10 good frames each) come first, i.e. unless the fade ends
// before frame 700: a fade under 2 s survives, one over 2 s is a radio link failure at
// 7.19 s, then 200 ms of re-establishment.
MobilityTrace fade(double fade_s) {
  FunctionView view({constant(-80.0)}, {[fade_s](double t) {
                      return t >= 5.0 - 1e-9 && t < 5.0 + fade_s - 1e-9 ? -10.0 : 10.0;
                    }});
  return flyMobility(view, 20.0, MobilitySpec{});
}

TEST(Mobility, AFadeShorterThanT310AllowsIsNoFailureALongerOneIs) {
  for (double fade_s : {1.0, 1.5, 1.99}) {
    const MobilityTrace trace = fade(fade_s);
    EXPECT_EQ(trace.metrics.radio_link_failures, 0) << fade_s;
    EXPECT_EQ(trace.metrics.interruption_s, 0.0) << fade_s;
  }
  for (double fade_s : {2.01, 2.5}) {
    const MobilityTrace trace = fade(fade_s);
    EXPECT_EQ(trace.metrics.radio_link_failures, 1) << fade_s;
    const MobilityEvent* rlf = only(trace, MobilityEventKind::kRadioLinkFailure);
    ASSERT_NE(rlf, nullptr);
    EXPECT_NEAR(rlf->time_s, 7.19, 1e-9) << fade_s;
    const MobilityEvent* back = only(trace, MobilityEventKind::kReestablishment);
    ASSERT_NE(back, nullptr);
    EXPECT_NEAR(back->time_s, 7.39, 1e-9);
    EXPECT_EQ(back->to, 0);
    EXPECT_NEAR(trace.metrics.interruption_s, 0.2, 1e-9) << fade_s;
  }
  // A fade that never ends, from frame 0: T310 starts at frame 119 and expires at 219;
  // re-established at frame 239, the next run starts there: failures every 239 frames,
  // at 2.19 + 2.39 k s, 8 of them up to 20 s.
  FunctionView dead({constant(-80.0)}, {constant(-10.0)});
  const MobilityTrace trace = flyMobility(dead, 20.0, MobilitySpec{});
  ASSERT_GE(trace.events.size(), 2u);
  EXPECT_NEAR(trace.events[0].time_s, 2.19, 1e-9);
  EXPECT_NEAR(trace.events[2].time_s, 4.58, 1e-9);
  EXPECT_EQ(trace.metrics.radio_link_failures, 8);
}

// A for t < 10 s and from 10 + `stay_s`, B strongest between (10 dB apart, unfiltered).
// The measurement at 10.0 s averages frames 9.81-10.0 s, only the last of them B's: A3
// is first met at 10.2 s, held at 10.4 s, triggered at 10.46 s, done at 10.51 s. Back
// to A: met at 10 + stay + 0.2 s, done 0.31 s later; a ping-pong when that is within
// ping_pong_s (1 s) of the first.
MobilityTrace visitB(double stay_s, double ping_pong_s = 1.0) {
  const auto inB = [stay_s](double t) { return t >= 10.0 - 1e-9 && t < 10.0 + stay_s - 1e-9; };
  FunctionView view({[inB](double t) { return inB(t) ? -90.0 : -80.0; },
                     [inB](double t) { return inB(t) ? -80.0 : -90.0; }},
                    {constant(20.0), constant(20.0)});
  MobilitySpec spec;
  spec.filter_k = 0;
  spec.ping_pong_s = ping_pong_s;
  return flyMobility(view, 20.0, spec);
}

TEST(Mobility, AReturnWithinThePingPongTimeIsAPingPong) {
  const MobilityTrace quick = visitB(0.6);
  EXPECT_EQ(quick.metrics.handovers, 2);
  EXPECT_EQ(quick.metrics.ping_pongs, 1);
  ASSERT_EQ(quick.events.size(), 2u);
  EXPECT_NEAR(quick.events[0].time_s, 10.51, 1e-9);
  EXPECT_NEAR(quick.events[1].time_s, 11.11, 1e-9);
  EXPECT_FALSE(quick.events[0].ping_pong);
  EXPECT_TRUE(quick.events[1].ping_pong);
  EXPECT_NEAR(quick.metrics.interruption_s, 0.1, 1e-9);
  const MobilityTrace slow = visitB(1.6);  // back at 12.11 s, 1.6 s after: not one
  EXPECT_EQ(slow.metrics.handovers, 2);
  EXPECT_EQ(slow.metrics.ping_pongs, 0);
  EXPECT_EQ(visitB(1.6, 2.0).metrics.ping_pongs, 1);  // within a 2 s ping-pong time
}

// B is the stronger from 10 s but its SINR is below Qout: met at 10.2 s (as above), the
// handover fails at its end (10.51 s), and the UE re-establishes 200 ms later to the
// strongest cell, B.
TEST(Mobility, AHandoverIntoACellBelowQoutFails) {
  FunctionView view({[](double t) { return t < 10.0 - 1e-9 ? -80.0 : -90.0; },
                     [](double t) { return t < 10.0 - 1e-9 ? -90.0 : -80.0; }},
                    {constant(20.0), constant(-8.0)});
  MobilitySpec spec;
  spec.filter_k = 0;
  const MobilityTrace trace = flyMobility(view, 11.0, spec);
  EXPECT_EQ(trace.metrics.handovers, 0);
  EXPECT_EQ(trace.metrics.handover_failures, 1);
  const MobilityEvent* hof = only(trace, MobilityEventKind::kHandoverFailure);
  ASSERT_NE(hof, nullptr);
  EXPECT_NEAR(hof->time_s, 10.51, 1e-9);
  const MobilityEvent* back = only(trace, MobilityEventKind::kReestablishment);
  ASSERT_NE(back, nullptr);
  EXPECT_NEAR(back->time_s, 10.71, 1e-9);
  EXPECT_EQ(back->to, 1);
  EXPECT_NEAR(trace.metrics.interruption_s, 0.25, 1e-9);
}

// A2/A4 on RSRQ (here RSRP + 70 dB): A's RSRQ is -t dB, B's -6 dB; averaged over the
// period, A reads -(t - 0.095). A2 holds from t > 4.595 s, but B is 0.5 dB better only
// from t >= 6.595 s: measured at 6.6 s (the grid has 6.4 and 6.6), the handover starts
// there and is done at 6.65 s.
TEST(Mobility, A2A4HandsOverWhenTheServingRsrqIsLowAndANeighbourBetter) {
  FunctionView view({[](double t) { return -70.0 - t; }, constant(-76.0)},
                    {constant(20.0), constant(20.0)});
  MobilitySpec spec;
  spec.filter_k = 0;
  spec.algorithm = HandoverAlgorithm::kA2A4Rsrq;
  const MobilityTrace trace = flyMobility(view, 10.0, spec);
  const MobilityEvent* h = only(trace, MobilityEventKind::kHandover);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->to, 1);
  EXPECT_NEAR(h->time_s, 6.65, 1e-9);
}

// With numberOfTriggeringCells 2, one neighbour meeting A3 is not enough; two are, and
// the stronger is the target.
TEST(Mobility, TwoTriggeringCellsNeedTwoNeighbours) {
  const auto rising = [](double offset) {
    return [offset](double t) { return t < 5.0 ? -100.0 : -70.0 + offset; };
  };
  MobilitySpec spec;
  spec.filter_k = 0;
  spec.triggering_cells = 2;
  FunctionView one({constant(-80.0), rising(0.0), constant(-120.0)},
                   {constant(20.0), constant(20.0), constant(20.0)});
  EXPECT_EQ(flyMobility(one, 10.0, spec).metrics.handovers, 0);
  FunctionView two({constant(-80.0), rising(0.0), rising(2.0)},
                   {constant(20.0), constant(20.0), constant(20.0)});
  const MobilityTrace trace = flyMobility(two, 10.0, spec);
  ASSERT_EQ(trace.metrics.handovers, 1);
  EXPECT_EQ(trace.events[0].to, 2);
  spec.triggering_cells = 1;
  EXPECT_EQ(flyMobility(one, 10.0, spec).metrics.handovers, 1);
  // A triggered cell no longer measured no longer counts: cell 1 triggers at 5.26 s and
  // is lost from 6 s, cell 2 triggers from 8 s: one cell, no handover (and no lookup of
  // the lost cell's filtered value, which threw before).
  spec.triggering_cells = 2;
  FunctionView lost(
      {constant(-80.0), rising(0.0), [](double t) { return t < 8.0 ? -100.0 : -70.0; }},
      {constant(20.0), constant(20.0), constant(20.0)});
  lost.measured_ = [](int site, double t) { return site != 1 || t < 6.0; };
  EXPECT_EQ(flyMobility(lost, 10.0, spec).metrics.handovers, 0);
}

// Release 15: above 100 m the A3 hysteresis is 12 dB, so a neighbour 10 dB stronger
// hands over at 80 m and not at 150 m.
TEST(Mobility, A3ByHeightUsesTheSetAboveTheThreshold) {
  MobilitySpec spec;
  spec.filter_k = 0;
  spec.height_threshold_m = 100.0;
  spec.a3_above = A3Spec{12.0, 0.0, 0.256};
  FunctionView view({constant(-90.0), [](double t) { return t < 5.0 ? -100.0 : -80.0; }},
                    {constant(20.0), constant(20.0)});
  EXPECT_EQ(flyMobility(view, 10.0, spec).metrics.handovers, 1);
  view.altitude_ = [](double) { return 150.0; };
  EXPECT_EQ(flyMobility(view, 10.0, spec).metrics.handovers, 0);
}

// Two sites 2,750 m apart on a row of 12 cells of 250 m, with the `flight` block and the
// channel's `mobility` block given.
Scenario rowOfTwoSites(const std::string& flight, const std::string& mobility) {
  return parseScenario("name: row\narea: {width_m: 3000, height_m: 500, cell_size_m: 250}\n" +
                           flight +
                           "\nsites:\n  - {name: A, x_m: 125, y_m: 125}\n"
                           "  - {name: B, x_m: 2875, y_m: 125}\nstart: [0, 0]\ngoal: [11, 0]\n"
                           "channel:\n  " +
                           mobility + "\n",
                       "row.yaml");
}

// Along a flown path: two sites 2,750 m apart on a row, the empirical model (RSRP
// falling 10.55 dB per decade of horizontal distance). Unfiltered, A3 holds where B is
// 10^(3 / 10.55) = 1.925 times closer than A: x > 1934.8 m, flown 1809.8 m from the
// take-off (x = 125 m) at 15 m/s: 120.65 s, measured at 120.8 s, triggered at 121.06 s,
// done at 121.11 s (1816.65 m flown).
TEST(Mobility, AlongARowOfTwoSitesTheHandoverIsWhereTheFormulaSays) {
  const Scenario s =
      rowOfTwoSites("flight: {altitude_m: 80, speed_mps: 15}", "mobility: {filter_k: 0}");
  const auto model = makeChannelModel(s);
  std::vector<Cell> row;
  for (int x = 0; x < 12; ++x) row.push_back({x, 0});
  const MobilityTrace trace = flyPath(s, *model, row);
  ASSERT_EQ(trace.metrics.handovers, 1);
  EXPECT_NEAR(trace.events[0].time_s, 121.11, 1e-9);
  EXPECT_NEAR(trace.events[0].flown_m, 1816.65, 1e-6);
  EXPECT_NEAR(trace.metrics.flown_m, 2750.0, 1e-9);
  // There and back again: two handovers, far apart (no ping-pong).
  std::vector<Cell> back = row;
  for (int x = 10; x >= 0; --x) back.push_back({x, 0});
  const MobilityTrace both = flyPath(s, *model, back);
  EXPECT_EQ(both.metrics.handovers, 2);
  EXPECT_EQ(both.metrics.ping_pongs, 0);
}

// A path flies each leg at its layer's altitude: the row of two sites flown in the upper
// layer (120 m, after a climb at the take-off, which takes no time) meets Release 15's
// A3 set above 100 m, 15 dB of hysteresis and 15 dB of offset, more than B ever gains
// over A anywhere along the row: no handover. In the
// lower layer (80 m) the ordinary 3 dB set hands over once.
TEST(Mobility, EachLegFliesAtItsLayersAltitude) {
  const Scenario s = rowOfTwoSites(
      "flight: {altitudes_m: [80, 120], speed_mps: 15}\nactions: standard_3d",
      "mobility: {height_threshold_m: 100, a3_above: {hysteresis_db: 15, offset_db: 15}}");
  const auto model = makeChannelModel(s);
  std::vector<Cell> low, high = {{0, 0, 0}};
  for (int x = 0; x < 12; ++x) low.push_back({x, 0, 0}), high.push_back({x, 0, 1});
  EXPECT_EQ(flyPath(s, *model, low).metrics.handovers, 1);
  const MobilityTrace up = flyPath(s, *model, high);
  EXPECT_EQ(up.metrics.handovers, 0);
  EXPECT_NEAR(up.metrics.flown_m, 2750.0, 1e-9);
}

}  // namespace
}  // namespace skyroute
