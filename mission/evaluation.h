// `skyroute evaluate`: a flight plan made elsewhere flown through a scenario's channel
// model, with what Table II reports (length, coverage reliability by eq. 4 exact along
// each leg, handovers), the legs that cross no-fly cells, and the longest stretch
// outside reliable coverage in metres and in seconds at the mission's speed (what an
// operator compares with the autopilot's lost-link timeout), the propulsion energy and
// the C2 link's outages as Table II defines them (docs/metrics.md). Beside it, the exact
// optimum between the cells of the mission's first and last positions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellular_channel/link_profile.h"
#include "common/run_result.h"
#include "common/scenario.h"
#include "mission/flight_plan.h"
#include "mission/route.h"
#include "sim_world/flight_energy.h"

namespace skyroute {

struct EvaluationOptions {
  std::optional<double> speed_mps;  // overrides the plan's cruise speed and the scenario's
};

// What flying a route needs and how its C2 link holds: the energy at the evaluation's
// speed (level flight, a stop at every turn), and the outage columns of Table II.
struct FlightCost {
  PathEnergy energy;
  bool over_battery = false;  // only with vehicle.battery_wh
  OutageMetrics outage;
};

struct Evaluation {
  FlightPlan plan;
  Scenario scenario;  // as flown: the mission's altitude, start and goal its end cells
  std::string channel_model;
  std::vector<Point> vertices;  // the plan's positions on the map
  RouteMetrics metrics;
  FlightCost cost;
  double speed_mps = 0.0;
  std::vector<int> no_fly_legs;          // 1-based
  std::vector<std::string> notes;        // what was assumed: altitude, speed, snaps
  std::optional<RouteMetrics> way_back;  // the return to launch, when the mission has one
  FlightCost way_back_cost;
  std::optional<RunResult> optimum;
  RouteMetrics optimum_metrics;
  FlightCost optimum_cost;
};

// Throws InputError for a position off the map (naming its item) or a scenario not
// placed on the earth.
Evaluation evaluateMission(const Scenario& scenario, const FlightPlan& plan,
                           const EvaluationOptions& options);

nlohmann::ordered_json evaluationJson(const Evaluation& evaluation);
std::string evaluationText(const Evaluation& evaluation);

}  // namespace skyroute

namespace skyroute {

// Draws the mission over the RSRP coverage map beside the exact optimum between its
// ends into `directory`/evaluation.png; returns the file's path. Throws
// std::runtime_error when it cannot be written.
std::string drawEvaluation(const Evaluation& evaluation, const std::string& directory,
                           int width_px);

}  // namespace skyroute
