#include "common/scenario_blocks.h"

#include "common/config_block.h"

#include <cmath>
#include <utility>

namespace skyroute {
namespace {

// channel.reliable_zone, channel.interference and channel.fading, each a block of its own.
void readZone(const ConfigNode& b, const char* k, ChannelSpec& spec) {
  const auto zone = b.optionalChild(k);
  if (!zone) return;
  using Z = ReliableZoneSpec;
  readBlock<Z>(*zone, spec.reliable_zone,
               {numberKey("max_distance_m", &Z::max_distance_m, 0.0, 1e6),
                numberKey("max_altitude_m", &Z::max_altitude_m, 0.0, 1e5),
                optionalNumberKey("min_rsrp_dbm", &Z::min_rsrp_dbm, -200.0, 0.0),
                optionalNumberKey("min_rsrq_db", &Z::min_rsrq_db, -60.0, 0.0)});
}

void readInterference(const ConfigNode& b, const char* k, ChannelSpec& spec) {
  const auto interference = b.optionalChild(k);
  if (!interference) return;
  using I = InterferenceSpec;
  readBlock<I>(*interference, spec.interference,
               {numberKey("load", &I::load, 0.0, 1.0),
                numberKey("noise_figure_db", &I::noise_figure_db, 0.0, 30.0),
                numberKey("subcarrier_khz", &I::subcarrier_khz, 0.0, 1e4, /*min_open=*/true),
                optionalNumberKey("exact_within_m", &I::exact_within_m, 0.0, 1e7,
                                  /*min_open=*/true)});
}

void readFading(const ConfigNode& b, const char* k, ChannelSpec& spec) {
  const auto fading = b.optionalChild(k);
  if (!fading) return;
  spec.fading = FadingSpec{};
  readBlock<FadingSpec>(*fading, *spec.fading,
                        {numberKey("rician_k_db", &FadingSpec::rician_k_db, -50.0, 50.0)});
}

// channel.mobility (common/mobility_spec.h). The evaluation windows must be whole frames
// (ns-3 aborts otherwise); other times are rounded up to a frame (mobility.h).
A3Spec readA3(const ConfigNode& node, A3Spec a3) {
  readBlock<A3Spec>(node, a3,
                    {numberKey("hysteresis_db", &A3Spec::hysteresis_db, 0.0, 15.0),
                     numberKey("offset_db", &A3Spec::offset_db, -15.0, 15.0),
                     numberKey("time_to_trigger_s", &A3Spec::time_to_trigger_s, 0.0, 5.12)});
  return a3;
}

void requireWholeFrames(const ConfigNode& b, const char* key, double seconds) {
  const double frames = seconds / kRadioFrameS;
  if (b.has(key) && std::abs(frames - std::round(frames)) > 1e-6)
    b.child(key).fail("must be a whole number of 10 ms radio frames");
}

void readMobility(const ConfigNode& b, const char* k, ChannelSpec& spec) {
  const auto node = b.optionalChild(k);
  if (!node) return;
  using M = MobilitySpec;
  MobilitySpec& m = spec.mobility;
  const auto seconds = [](const char* key, double M::*member, double most) {
    return numberKey(key, member, 0.0, most);
  };
  readBlock<M>(*node, m,
               {numberKey("measurement_period_s", &M::measurement_period_s, kRadioFrameS, 10.0),
                {"l1_averaging",
                 [](const ConfigNode& n, const char* key, M& out) {
                   if (n.has(key)) out.l1_averaging = n.child(key).asBool();
                 }},
                integerKey("filter_k", &M::filter_k, 0, 19),
                choiceKey("algorithm", &M::algorithm, kHandoverAlgorithmNames),
                {"a3",
                 [](const ConfigNode& n, const char* key, M& out) {
                   if (n.has(key)) out.a3 = readA3(n.child(key), out.a3);
                 }},
                optionalNumberKey("height_threshold_m", &M::height_threshold_m, 0.0, 10000.0),
                {"a3_above",
                 [](const ConfigNode& n, const char* key, M& out) {
                   if (n.has(key)) out.a3_above = readA3(n.child(key), out.a3);
                 }},
                integerKey("triggering_cells", &M::triggering_cells, 1, 8),
                numberKey("a2_threshold_db", &M::a2_threshold_db, -40.0, 0.0),
                numberKey("a4_neighbour_offset_db", &M::a4_neighbour_offset_db, 0.0, 15.0),
                seconds("interruption_s", &M::interruption_s, 10.0),
                numberKey("qout_db", &M::qout_db, -30.0, 30.0),
                numberKey("qin_db", &M::qin_db, -30.0, 30.0),
                numberKey("qout_window_s", &M::qout_window_s, kRadioFrameS, 10.0),
                numberKey("qin_window_s", &M::qin_window_s, kRadioFrameS, 10.0),
                integerKey("n310", &M::n310, 1, 20),
                seconds("t310_s", &M::t310_s, 60.0),
                integerKey("n311", &M::n311, 1, 10),
                seconds("reestablishment_s", &M::reestablishment_s, 60.0),
                seconds("ping_pong_s", &M::ping_pong_s, 3600.0),
                integerKey("measured_cells", &M::measured_cells, 1, 64),
                numberKey("link_step_m", &M::link_step_m, 0.0, 100.0)});
  using Window = std::pair<const char*, double>;
  for (const auto& [key, value] :
       {Window{"measurement_period_s", m.measurement_period_s},
        Window{"qout_window_s", m.qout_window_s}, Window{"qin_window_s", m.qin_window_s}}) {
    requireWholeFrames(*node, key, value);
  }
  if (m.qin_db < m.qout_db)
    node->child(node->has("qin_db") ? "qin_db" : "qout_db")
        .fail("Qin must not be below Qout (in-sync needs a better link than out-of-sync)");
  if (m.a3_above && !m.height_threshold_m)
    node->child("a3_above").fail("needs height_threshold_m, the height above which it applies");
}

EpsilonSpec readEpsilon(const ConfigNode& learning) {
  EpsilonSpec e;
  const auto node = learning.optionalChild("epsilon");
  if (!node) return e;
  using E = EpsilonSpec;
  readBlock<E>(*node, e,
               {numberKey("start", &E::start, 0.0, 1.0), numberKey("end", &E::end, 0.0, 1.0),
                choiceKey("schedule", &E::schedule, kEpsilonScheduleNames),
                integerKey("decay_episodes", &E::decay_episodes, 1, 100'000'000)});
  if (e.end > e.start) node->child("end").fail("must not exceed epsilon.start");
  if (e.schedule == EpsilonSchedule::kExponential && e.end <= 0.0 && e.start > 0.0) {
    node->child("end").fail("must be above 0 for the exponential schedule");
  }
  return e;
}

FederationSpec readFederation(const ConfigNode& learning) {
  FederationSpec f;
  const auto node = learning.optionalChild("federation");
  if (!node) return f;
  using F = FederationSpec;
  readBlock<F>(
      *node, f,
      {integerKey("learners", &F::learners, 1, 1024),
       integerKey("round_episodes", &F::round_episodes, 1, 100'000'000),
       integerKey("round_steps", &F::round_steps, 0, 100'000'000),
       choiceKey("rule", &F::rule, kAggregationNames), numberKey("trim", &F::trim, 0.0, 0.5),
       choiceKey("missions", &F::missions, kFederationMissionNames)});
  if (f.trim >= 0.5) node->child("trim").fail("must be below 0.5 (half cut from each end)");
  return f;
}

}  // namespace

RewardTable readRewards(const ConfigNode& root) {
  RewardTable r;
  const auto node = root.optionalChild("rewards");
  if (!node) return r;
  using R = RewardTable;
  readBlock<R>(
      *node, r,
      {numberKey("goal", &R::goal, -1e6, 1e6), numberKey("move", &R::move, -1e6, 1e6),
       numberKey("invalid", &R::invalid, -1e6, 1e6),
       numberKey("reliable_move", &R::reliable_move, -1e6, 1e6),
       numberKey("climb_per_m", &R::climb_per_m, -1e6, 1e6),
       numberKey("descend_per_m", &R::descend_per_m, -1e6, 1e6),
       numberKey("energy_per_kj", &R::energy_per_kj, -1e6, 0.0),
       numberKey("outage_per_s", &R::outage_per_s, -1e6, 0.0),
       numberKey("handover", &R::handover, -1e6, 0.0), numberKey("rlf", &R::rlf, -1e6, 0.0)});
  return r;
}

VehicleSpec readVehicle(const ConfigNode& root) {
  VehicleSpec v;
  const auto node = root.optionalChild("vehicle");
  if (!node) return v;
  using V = VehicleSpec;
  const auto positive = [](const char* key, double V::*member, double most) {
    return numberKey(key, member, 0.0, most, /*min_open=*/true);
  };
  readBlock<V>(
      *node, v,
      {positive("weight_n", &V::weight_n, 1e6), positive("air_density", &V::air_density, 10.0),
       positive("rotor_radius_m", &V::rotor_radius_m, 100.0),
       positive("rotor_disc_area_m2", &V::rotor_disc_area_m2, 1e4),
       positive("blade_angular_velocity", &V::blade_angular_velocity, 1e5),
       positive("rotor_solidity", &V::rotor_solidity, 1.0),
       numberKey("fuselage_drag_ratio", &V::fuselage_drag_ratio, 0.0, 100.0),
       numberKey("induced_power_correction", &V::induced_power_correction, 0.0, 10.0),
       numberKey("profile_drag_coefficient", &V::profile_drag_coefficient, 0.0, 1.0),
       numberKey("turn_hover_s", &V::turn_hover_s, 0.0, 3600.0),
       positive("climb_mps", &V::climb_mps, 100.0), positive("descent_mps", &V::descent_mps, 100.0),
       optionalNumberKey("battery_wh", &V::battery_wh, 0.0, 1e7, /*min_open=*/true),
       numberKey("battery_reserve", &V::battery_reserve, 0.0, 0.99),
       choiceKey("over_battery", &V::over_battery, kOverBatteryNames)});
  return v;
}

MetricsSpec readMetrics(const ConfigNode& root) {
  MetricsSpec m;
  const auto node = root.optionalChild("metrics");
  if (!node) return m;
  using O = OutageSpec;
  readBlock<MetricsSpec>(
      *node, m, {{"outage", [](const ConfigNode& b, const char* k, MetricsSpec& out) {
                    if (const auto outage = b.optionalChild(k))
                      readBlock<O>(*outage, out.outage,
                                   {numberKey("sinr_db", &O::sinr_db, -100.0, 100.0),
                                    optionalNumberKey("rsrp_dbm", &O::rsrp_dbm, -200.0, 0.0),
                                    numberKey("sample_m", &O::sample_m, 0.0, 10000.0,
                                              /*min_open=*/true)});
                  }}});
  return m;
}

ChannelSpec readChannel(const ConfigNode& root) {
  ChannelSpec spec;
  spec.model_location = root.location();
  const auto node = root.optionalChild("channel");
  if (!node) return spec;
  using C = ChannelSpec;
  readBlock<C>(*node, spec,
               {{"model",
                 [](const ConfigNode& b, const char* k, C& out) {
                   out.model = b.string(k, out.model);
                   out.model_location = b.has(k) ? b.child(k).location() : b.location();
                 }},
                integerKey("neighbours", &C::neighbours, 1, 64),
                {"reliable_zone", readZone},
                {"interference", readInterference},
                {"fading", readFading},
                {"mobility", readMobility},
                {"parameters", [](const ConfigNode& b, const char* k, C& out) {
                   if (const auto parameters = b.optionalChild(k)) {
                     parameters->requireMap();
                     out.parameters = std::make_shared<const ConfigNode>(*parameters);
                   }
                 }}});
  return spec;
}

LearningSpec readLearning(const ConfigNode& root) {
  LearningSpec l;
  const auto node = root.optionalChild("learning");
  if (!node) return l;
  using L = LearningSpec;
  readBlock<L>(
      *node, l,
      {numberKey("alpha", &L::alpha, 0.0, 1.0, /*min_open=*/true),
       numberKey("gamma", &L::gamma, 0.0, 1.0),
       numberKey("lambda", &L::lambda, 0.0, 1.0),
       integerKey("episodes", &L::episodes, 1, 100'000'000),
       numberKey("q_init", &L::q_init, -1e6, 1e6),
       choiceKey("state", &L::state, kStateEncodingNames),
       {"epsilon", [](const ConfigNode& b, const char*, L& out) { out.epsilon = readEpsilon(b); }},
       {"federation",
        [](const ConfigNode& b, const char*, L& out) { out.federation = readFederation(b); }},
       integerKey("planning_steps", &L::planning_steps, 0, 1'000'000),
       numberKey("priority_threshold", &L::priority_threshold, 0.0, 1e6),
       choiceKey("shaping", &L::shaping, kShapingNames),
       choiceKey("model", &L::model, kModelKindNames),
       {"deep", [](const ConfigNode& b, const char* k, L& out) {
          if (const auto deep = b.optionalChild(k)) {
            deep->requireMap();  // its keys are the deep learners' module's to read
            out.deep = std::make_shared<const ConfigNode>(*deep);
          }
        }}});
  // After `state` is read: checked before it, the default always passed.
  if (l.model == ModelKind::kPredicted && l.state != StateEncoding::kCell) {
    node->child("model").fail("'predicted' needs learning.state: cell");
  }
  return l;
}

}  // namespace skyroute
