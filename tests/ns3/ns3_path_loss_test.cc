// Our TR 36.777 channel models against ns-3 3.37's TR 38.901 propagation models, where
// TR 36.777 takes TR 38.901's formulas (UE heights up to 22.5 m for UMa and UMi, 10 m
// for RMa): the deterministic LoS and NLoS path loss (shadowing off, the LoS state
// forced) at a grid of distances, heights and carriers, within 0.01 dB; UMa below 13 m,
// where its breakpoint is not drawn at random. ns-3's model is
// a reader of the same specification that someone else wrote. Skipped, saying why,
// where ns-3 (Debian's libns3-dev) is not installed.
#include <gtest/gtest.h>

#ifdef SKYROUTE_HAVE_NS3
#include <cmath>

#include "cellular_channel/tr36777_model.h"
#include "ns3/boolean.h"
#include "ns3/channel-condition-model.h"
#include "ns3/constant-position-mobility-model.h"
#include "ns3/double.h"
#include "ns3/three-gpp-propagation-loss-model.h"
#endif

namespace skyroute {
namespace {

#ifdef SKYROUTE_HAVE_NS3

struct Case {
  AerialScenario ours;
  ns3::Ptr<ns3::ThreeGppPropagationLossModel> theirs;
  double h_bs_m;
  std::vector<double> heights_m;
  std::vector<double> distances_m;
};

ns3::Ptr<ns3::ThreeGppPropagationLossModel> ns3Model(AerialScenario s) {
  switch (s) {
    case AerialScenario::kUma:
      return ns3::CreateObject<ns3::ThreeGppUmaPropagationLossModel>();
    case AerialScenario::kUmi:
      return ns3::CreateObject<ns3::ThreeGppUmiStreetCanyonPropagationLossModel>();
    case AerialScenario::kRma:
      return ns3::CreateObject<ns3::ThreeGppRmaPropagationLossModel>();
  }
  return nullptr;
}

// ns-3's loss between a site at the origin and a UE d metres away, h metres high.
double ns3LossDb(const ns3::Ptr<ns3::ThreeGppPropagationLossModel>& model, bool los, double fc_ghz,
                 double h_bs, double d2d, double h_ut) {
  model->SetAttribute("Frequency", ns3::DoubleValue(fc_ghz * 1e9));
  model->SetAttribute("ShadowingEnabled", ns3::BooleanValue(false));
  if (los) {
    model->SetChannelConditionModel(ns3::CreateObject<ns3::AlwaysLosChannelConditionModel>());
  } else {
    model->SetChannelConditionModel(ns3::CreateObject<ns3::NeverLosChannelConditionModel>());
  }
  auto bs = ns3::CreateObject<ns3::ConstantPositionMobilityModel>();
  auto ue = ns3::CreateObject<ns3::ConstantPositionMobilityModel>();
  bs->SetPosition(ns3::Vector(0.0, 0.0, h_bs));
  ue->SetPosition(ns3::Vector(d2d, 0.0, h_ut));
  return -model->CalcRxPower(0.0, bs, ue);
}

TEST(Ns3PathLoss, Tr38901LosAndNlosAgreeWithin001Db) {
  const std::vector<double> urban = {10.0, 25.0, 60.0, 150.0, 400.0, 900.0, 2000.0, 4900.0};
  const std::vector<double> rural = {10.0, 60.0, 300.0, 1200.0, 3000.0, 4900.0};
  const Case cases[] = {
      // UMa below 13 m: from 13 m TR 38.901 (Table 7.4.1-1, note 1) draws the effective
      // environment height h_E at random, and ns-3 does; ours keeps h_E = 1 m, its value
      // below 13 m and its most likely one above (docs/channel_models.md).
      {AerialScenario::kUma, ns3Model(AerialScenario::kUma), 25.0, {1.5, 10.0, 12.9}, urban},
      {AerialScenario::kUmi, ns3Model(AerialScenario::kUmi), 10.0, {1.5, 5.0, 22.5}, urban},
      {AerialScenario::kRma, ns3Model(AerialScenario::kRma), 35.0, {1.5, 5.0, 10.0}, rural},
  };
  const Tr36777Parameters p;  // h = 5 m, W = 20 m: ns-3's RMa values
  double worst = 0.0;
  int compared = 0;
  for (const Case& c : cases) {
    for (double fc : {0.8, 2.0, 3.5}) {
      for (double h : c.heights_m) {
        for (double d : c.distances_m) {
          const double los = tr36777::pathLossLos(c.ours, d, h, c.h_bs_m, fc, p);
          const double nlos = tr36777::pathLossNlos(c.ours, d, h, c.h_bs_m, fc, p);
          const double their_los = ns3LossDb(c.theirs, true, fc, c.h_bs_m, d, h);
          const double their_nlos = ns3LossDb(c.theirs, false, fc, c.h_bs_m, d, h);
          EXPECT_NEAR(los, their_los, 0.01)
              << static_cast<int>(c.ours) << " LoS fc " << fc << " h " << h << " d " << d;
          EXPECT_NEAR(nlos, their_nlos, 0.01)
              << static_cast<int>(c.ours) << " NLoS fc " << fc << " h " << h << " d " << d;
          worst = std::max({worst, std::fabs(los - their_los), std::fabs(nlos - their_nlos)});
          compared += 2;
        }
      }
    }
  }
  std::printf("%d path losses compared with ns-3 3.37: largest difference %.6f dB\n", compared,
              worst);
}

#else

TEST(Ns3PathLoss, Tr38901LosAndNlosAgreeWithin001Db) {
  GTEST_SKIP() << "ns-3 is not installed (Debian's libns3-dev; scripts/install-deps.sh "
                  "installs it): nothing to compare with";
}

#endif

}  // namespace
}  // namespace skyroute
