// `channel.mobility`: how the UAV, as an LTE UE in RRC_CONNECTED, changes and loses its
// serving cell along a flight (cellular_channel/mobility.h runs it). Every default is
// ns-3 3.37's LTE model (LENA), so that its handovers can be compared with ours:
//
//   measurement_period_s  0.2   LteUePhy::UeMeasurementsFilterPeriod (200 ms reports)
//   l1_averaging          true  a report's RSRP / RSRQ are the mean (in dB) of the
//                               period's frames, as LteUePhy averages its subframes;
//                               false: the frame of the report alone
//   filter_k              4     TS 36.331 filterCoefficient fc4: F = (1 - a) F + a M,
//                               a = 1 / 2^(k / 4), in dB (5.5.3.2)
//   A3 (a3_rsrp)                A3RsrpHandoverAlgorithm: hysteresis 3 dB, 256 ms TTT,
//                               offset 0 (TS 36.331 5.5.4.4: Mn - Hys > Mp + Off)
//   A2/A4 (a2a4_rsrq)           A2A4RsrqHandoverAlgorithm: serving RSRQ below
//                               ServingCellThreshold 30 (-4.5 dB) and a neighbour
//                               NeighbourCellOffset 1 (0.5 dB) better
//   interruption_s        0.05  handover execution (no data; TS 36.133 5.1.1 bounds it)
//   Qout / Qin            -5 / -3.9 dB wideband SINR (LteUePhy Qout, Qin: 10 % / 2 %
//                               BLER of a hypothetical PDCCH, TS 36.133 7.6), averaged
//                               per 10 ms frame, over 200 / 100 ms (NumQoutEvalSf,
//                               NumQinEvalSf)
//   N310 6, T310 1 s, N311 2    LteUeRrc: N310 out-of-sync indications start T310, N311
//                               in-sync ones stop it, T310 expiring is a radio link
//                               failure (TS 36.331 5.3.11)
//   reestablishment_s     0.2   after a failure, RRC re-establishment to the strongest
//                               cell (not in ns-3, whose UE goes idle and attaches again;
//                               TS 36.133 6.1.2 gives 50 ms plus search and random access)
//   ping_pong_s           1.0   a return to the previous cell this soon after a handover
//   measured_cells        8     the UE measures the serving and strongest cells and this
//                               many nearest (TS 36.133 8.1.2.2.1: at least 8 per carrier)
//   link_step_m           1     the links are evaluated every metre flown and held between
//                               (0: at every frame's own point); ours, for speed
//   aerial (Release 15)         A3's offset, hysteresis and TTT above a height threshold
//                               (TS 36.331 heightThreshold), and numberOfTriggeringCells
#pragma once

#include <optional>

#include "common/named.h"

namespace skyroute {

enum class HandoverAlgorithm { kA3Rsrp, kA2A4Rsrq };
inline constexpr Named<HandoverAlgorithm> kHandoverAlgorithmNames[] = {
    {"a3_rsrp", HandoverAlgorithm::kA3Rsrp}, {"a2a4_rsrq", HandoverAlgorithm::kA2A4Rsrq}};

// Event A3's entering condition: a neighbour's filtered RSRP above the serving one's by
// offset + hysteresis, held for the time-to-trigger.
struct A3Spec {
  double hysteresis_db = 3.0;
  double offset_db = 0.0;
  double time_to_trigger_s = 0.256;
};

struct MobilitySpec {
  double measurement_period_s = 0.2;
  bool l1_averaging = true;
  int filter_k = 4;
  HandoverAlgorithm algorithm = HandoverAlgorithm::kA3Rsrp;
  A3Spec a3;
  // Release 15: A3 above `height_threshold_m` (the UAV's altitude above ground), when set.
  std::optional<double> height_threshold_m;
  std::optional<A3Spec> a3_above;
  int triggering_cells = 1;       // neighbours that must meet A3 together (numberOfTriggeringCells)
  double a2_threshold_db = -4.5;  // A2A4: the serving RSRQ below which to look
  double a4_neighbour_offset_db = 0.5;  // A2A4: how much better the neighbour's RSRQ
  double interruption_s = 0.05;
  double qout_db = -5.0;
  double qin_db = -3.9;
  double qout_window_s = 0.2;
  double qin_window_s = 0.1;
  int n310 = 6;
  double t310_s = 1.0;
  int n311 = 2;
  double reestablishment_s = 0.2;
  double ping_pong_s = 1.0;
  int measured_cells = 8;
  double link_step_m = 1.0;

  // The A3 parameters at `altitude_m`.
  const A3Spec& a3At(double altitude_m) const {
    return height_threshold_m && a3_above && altitude_m > *height_threshold_m ? *a3_above : a3;
  }
};

// The radio frame: the state machine's clock, and the unit the SINR is averaged over.
inline constexpr double kRadioFrameS = 0.01;

}  // namespace skyroute
