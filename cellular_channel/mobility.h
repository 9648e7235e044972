// A UE's mobility in RRC_CONNECTED along a flight, in time (TS 36.331 5.5 and 5.3.11,
// TS 36.133 7.6), as ns-3 3.37's LTE model does it, so that the two can be compared:
//
//   every radio frame (10 ms)   the serving cell's wideband SINR against Qout / Qin:
//                               N310 consecutive out-of-sync indications (one per
//                               qout_window of frames all below Qout) start T310, N311
//                               in-sync ones (qin_window of frames above Qin) stop it;
//                               T310 expiring is a radio link failure (RLF);
//   every measurement period    each measured cell's RSRP and RSRQ (the mean in dB of
//                               the period's frames, l1_averaging) through the layer-3
//                               filter F = (1 - a) F + a M, a = 2^(-k/4) (in dB, the
//                               first measurement taken as it is); event A3 per
//                               neighbour: entering Mn - Hys > Mp + Off starts its
//                               time-to-trigger, not entering at a later measurement
//                               cancels it; or A2/A4 on RSRQ;
//   a report                    when `triggering_cells` neighbours have held A3 for the
//                               time-to-trigger, the strongest (filtered) of them is the
//                               target; the handover executes for `interruption_s`, and
//                               fails (HOF) when the target's mean SINR over it is
//                               below Qout;
//   after an RLF or a HOF       RRC re-establishment to the strongest cell, taking
//                               `reestablishment_s`; measurements and timers restart.
//
// A handover back to the cell served before the last one, within `ping_pong_s` of it,
// is a ping-pong. Times are kept in whole frames: a time-to-trigger, T310 or
// interruption that is not a multiple of 10 ms is rounded up to the next frame.
#pragma once

#include <string>
#include <vector>

#include "common/mobility_spec.h"

namespace skyroute {

struct CellSample {
  int site = -1;
  double rsrp_dbm = 0.0;
  double rsrq_db = 0.0;
};

// What the UE sees at time t of its flight. A view answers for any t in [0, duration].
class RadioView {
 public:
  virtual ~RadioView() = default;
  // The cells the UE measures at t (the serving cell among them when it is measurable).
  virtual void measure(double t_s, int serving, std::vector<CellSample>& out) = 0;
  // The wideband SINR of `site` were it serving at t.
  virtual double sinrDb(double t_s, int site) = 0;
  // The strongest site at t: the first serving cell, and the cell re-established to.
  virtual int strongest(double t_s) = 0;
  virtual double altitudeM(double t_s) = 0;
  virtual double flownM(double t_s) = 0;  // distance flown from the take-off
};

enum class MobilityEventKind { kHandover, kHandoverFailure, kRadioLinkFailure, kReestablishment };
const char* mobilityEventName(MobilityEventKind kind);

struct MobilityEvent {
  MobilityEventKind kind = MobilityEventKind::kHandover;
  double time_s = 0.0;  // when it completed (a handover) or was declared (a failure)
  double flown_m = 0.0;
  int from = -1;
  int to = -1;  // the new serving cell; -1 for a failure
  bool ping_pong = false;
};

// What a flight's mobility cost: the link block of every table and export.
struct MobilityMetrics {
  int handovers = 0;  // completed ones
  int ping_pongs = 0;
  int handover_failures = 0;
  int radio_link_failures = 0;
  double interruption_s = 0.0;  // handover execution and re-establishment
  double flown_m = 0.0;
  double handoversPerKm() const { return flown_m > 0.0 ? handovers / (flown_m / 1000.0) : 0.0; }
};

struct MobilityTrace {
  MobilityMetrics metrics;
  std::vector<MobilityEvent> events;
  std::vector<int> serving;  // at each measurement instant, t = m * period; -1 interrupted
  // The cell serving at the end: a handover's target while it executes, the strongest
  // cell while a re-establishment is under way.
  int final_serving = -1;
  bool ended_executing = false;  // a handover was executing at the end
};

// One line saying how `spec` decides, for the tables' notes ("A3 on RSRP: hysteresis
// 3 dB, ...").
std::string describeMobility(const MobilitySpec& spec);

// "3 handovers (1.50 per km, 1 ping-pong), 0 handover failures, 1 radio link failure,
// 0.35 s interrupted": the metrics in the text of `evaluate` and `mission`.
std::string mobilityText(const MobilityMetrics& m);

// The state machine's clock: a flight of `duration_s` has frames 0..lastRadioFrame of
// kRadioFrameS each, and a measurement every framesPerMeasurement of them.
long long lastRadioFrame(double duration_s);
long long framesPerMeasurement(const MobilitySpec& spec);

// Flies `duration_s` of `view` through the state machine; `first_serving` serves first,
// or the strongest cell at t = 0 when it is -1.
MobilityTrace flyMobility(RadioView& view, double duration_s, const MobilitySpec& spec,
                          int first_serving = -1);

}  // namespace skyroute
