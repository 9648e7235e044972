// One UAV flown through ns-3 3.37's LTE model (LENA with EPC and X2, the
// A3RsrpHandoverAlgorithm, its radio link failure detection) past a scenario's sites as
// eNBs, with the scenario's channel model as the path loss (a PropagationLossModel of
// ours that makes ns-3's RSRP the model's), so that only the handover logic differs
// from cellular_channel/mobility.h. Only for tests/ns3.
#pragma once

#include <vector>

#include "cellular_channel/channel_model.h"

namespace skyroute {

struct Ns3Flight {
  struct Change {
    double time_s;
    int site;  // index into the scenario's sites
  };
  std::vector<Change> connections;  // RRC connection established (first, after an RLF)
  std::vector<Change> handovers;    // HandoverEndOk at the UE
  std::vector<double> radio_link_failures_s;
};

// Flies `route` (metres on the map) at the scenario's speed and altitude for its length
// plus `extra_s`; ns-3 runs in this process (one flight at a time).
Ns3Flight flyInNs3(const Scenario& scenario, const ChannelModel& model,
                   const std::vector<Point>& route, double extra_s = 0.0);

// ns-3's eNB power and bandwidth, which our loss model accounts for.
inline constexpr double kNs3EnbTxPowerDbm = 46.0;
inline constexpr int kNs3ResourceBlocks = 50;

}  // namespace skyroute
