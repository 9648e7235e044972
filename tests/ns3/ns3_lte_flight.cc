#include "tests/ns3/ns3_lte_flight.h"

#include <cmath>
#include <map>

#include "ns3/core-module.h"
#include "ns3/internet-module.h"
#include "ns3/lte-module.h"
#include "ns3/mobility-module.h"
#include "ns3/point-to-point-epc-helper.h"
#include "ns3/propagation-loss-model.h"

namespace skyroute {
namespace {

// The flight being simulated: ns-3 builds its loss model from a TypeId, so it reads the
// scenario from here.
const Scenario* g_scenario = nullptr;
const ChannelModel* g_model = nullptr;
Ns3Flight* g_flight = nullptr;
std::map<std::uint16_t, int> g_site_of_cell;

// Loss = P_tx - 10 log10(12 N_RB) - RSRP: ns-3's RSRP (the eNB's power spread over the
// 12 N_RB subcarriers, less the loss) is then the model's. Reciprocal for the uplink.
class SkyrouteLoss : public ns3::PropagationLossModel {
 public:
  static ns3::TypeId GetTypeId() {
    static ns3::TypeId tid = ns3::TypeId("skyroute::SkyrouteLoss")
                                 .SetParent<ns3::PropagationLossModel>()
                                 .SetGroupName("Propagation")
                                 .AddConstructor<SkyrouteLoss>();
    return tid;
  }

 private:
  static int siteAt(const ns3::Vector& v) {
    for (std::size_t i = 0; i < g_scenario->sites.size(); ++i) {
      const Site& s = g_scenario->sites[i];
      if (std::fabs(s.position.x - v.x) < 1e-6 && std::fabs(s.position.y - v.y) < 1e-6 &&
          std::fabs(s.antenna_height_m - v.z) < 1e-6)
        return static_cast<int>(i);
    }
    return -1;
  }
  double DoCalcRxPower(double tx_dbm, ns3::Ptr<ns3::MobilityModel> a,
                       ns3::Ptr<ns3::MobilityModel> b) const override {
    ns3::Vector enb = a->GetPosition(), ue = b->GetPosition();
    int site = siteAt(enb);
    if (site < 0) std::swap(enb, ue), site = siteAt(enb);
    if (site < 0) return -1000.0;  // neither end is an eNB
    const double rsrp = g_model->link(g_scenario->sites, site, {ue.x, ue.y}, ue.z).rsrp_dbm;
    const double loss = kNs3EnbTxPowerDbm - 10.0 * std::log10(12.0 * kNs3ResourceBlocks) - rsrp;
    return tx_dbm - loss;
  }
  int64_t DoAssignStreams(int64_t) override { return 0; }
};

NS_OBJECT_ENSURE_REGISTERED(SkyrouteLoss);

void record(std::vector<Ns3Flight::Change>& into, std::uint16_t cell) {
  into.push_back({ns3::Simulator::Now().GetSeconds(), g_site_of_cell.at(cell)});
}
void onConnection(std::uint64_t, std::uint16_t cell, std::uint16_t) {
  record(g_flight->connections, cell);
}
void onHandover(std::uint64_t, std::uint16_t cell, std::uint16_t) {
  record(g_flight->handovers, cell);
}
void onRadioLinkFailure(std::uint64_t, std::uint16_t, std::uint16_t) {
  g_flight->radio_link_failures_s.push_back(ns3::Simulator::Now().GetSeconds());
}

}  // namespace

Ns3Flight flyInNs3(const Scenario& scenario, const ChannelModel& model,
                   const std::vector<Point>& route, double extra_s) {
  using namespace ns3;
  Ns3Flight flight;
  g_scenario = &scenario, g_model = &model, g_flight = &flight;
  g_site_of_cell.clear();
  Config::SetDefault("ns3::LteEnbPhy::TxPower", DoubleValue(kNs3EnbTxPowerDbm));
  Config::SetDefault("ns3::LteUePhy::TxPower", DoubleValue(23.0));
  Config::SetDefault("ns3::LteEnbNetDevice::DlBandwidth", UintegerValue(kNs3ResourceBlocks));
  Config::SetDefault("ns3::LteEnbNetDevice::UlBandwidth", UintegerValue(kNs3ResourceBlocks));
  Config::SetDefault("ns3::LteUePhy::NoiseFigure",
                     DoubleValue(scenario.channel.interference.noise_figure_db));

  Ptr<LteHelper> lte = CreateObject<LteHelper>();
  Ptr<PointToPointEpcHelper> epc = CreateObject<PointToPointEpcHelper>();
  lte->SetEpcHelper(epc);
  lte->SetPathlossModelType(SkyrouteLoss::GetTypeId());
  lte->SetHandoverAlgorithmType("ns3::A3RsrpHandoverAlgorithm");
  const A3Spec& a3 = scenario.channel.mobility.a3;
  lte->SetHandoverAlgorithmAttribute("Hysteresis", DoubleValue(a3.hysteresis_db));
  lte->SetHandoverAlgorithmAttribute(
      "TimeToTrigger", TimeValue(MilliSeconds(std::llround(a3.time_to_trigger_s * 1000.0))));

  NodeContainer enbs, ues;
  enbs.Create(static_cast<uint32_t>(scenario.sites.size()));
  ues.Create(1);
  Ptr<ListPositionAllocator> at = CreateObject<ListPositionAllocator>();
  for (const Site& s : scenario.sites)
    at->Add(Vector(s.position.x, s.position.y, s.antenna_height_m));
  MobilityHelper fixed;
  fixed.SetPositionAllocator(at);
  fixed.SetMobilityModel("ns3::ConstantPositionMobilityModel");
  fixed.Install(enbs);
  MobilityHelper moving;
  moving.SetMobilityModel("ns3::WaypointMobilityModel");
  moving.Install(ues);
  Ptr<WaypointMobilityModel> path = ues.Get(0)->GetObject<WaypointMobilityModel>();
  double t = 0.0;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (i > 0) t += distance(route[i - 1], route[i]) / scenario.speed_mps;
    path->AddWaypoint(Waypoint(Seconds(t), Vector(route[i].x, route[i].y, scenario.altitude_m)));
  }

  NetDeviceContainer enb_devices = lte->InstallEnbDevice(enbs);
  NetDeviceContainer ue_devices = lte->InstallUeDevice(ues);
  for (uint32_t i = 0; i < enb_devices.GetN(); ++i)
    g_site_of_cell[DynamicCast<LteEnbNetDevice>(enb_devices.Get(i))->GetCellId()] =
        static_cast<int>(i);
  InternetStackHelper internet;
  internet.Install(ues);
  epc->AssignUeIpv4Address(ue_devices);
  lte->Attach(ue_devices);  // initial cell selection: the strongest
  lte->AddX2Interface(enbs);
  Config::ConnectWithoutContext("/NodeList/*/DeviceList/*/LteUeRrc/ConnectionEstablished",
                                MakeCallback(&onConnection));
  Config::ConnectWithoutContext("/NodeList/*/DeviceList/*/LteUeRrc/HandoverEndOk",
                                MakeCallback(&onHandover));
  Config::ConnectWithoutContext("/NodeList/*/DeviceList/*/LteUeRrc/RadioLinkFailure",
                                MakeCallback(&onRadioLinkFailure));
  Simulator::Stop(Seconds(t + extra_s));
  Simulator::Run();
  Simulator::Destroy();
  g_flight = nullptr;
  return flight;
}

}  // namespace skyroute
