#include "mission/evaluation.h"

#include <cmath>
#include <cstdio>

#include "cellular_channel/channel_model.h"
#include "common/error.h"
#include "mission/mobility_json.h"
#include "planner/exact_optimum.h"

namespace skyroute {
namespace {

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// One altitude for the whole flight: the plan's, if every positioned item gives the
// same; otherwise the scenario's (one flight altitude per scenario), said in a note.
double flightAltitude(const FlightPlan& plan, double scenario_altitude,
                      std::vector<std::string>& notes) {
  double low = INFINITY, high = -INFINITY;
  for (std::size_t i = 0; i < plan.altitudes_m.size(); ++i) {
    const double h = plan.altitudes_m[i];
    if (h == h) low = std::min(low, h), high = std::max(high, h);
  }
  if (low > high) {
    notes.push_back("the mission gives no altitude above home: flown at the scenario's " +
                    formatted("%.0f m", scenario_altitude));
    return scenario_altitude;
  }
  if (high - low < 0.5 && low > 0.0) return low;
  notes.push_back("the mission's altitudes vary (" + formatted("%.0f", low) + " to " +
                  formatted("%.0f m", high) + "): flown at the scenario's " +
                  formatted("%.0f m", scenario_altitude) +
                  ", skyroute has one flight altitude per scenario");
  return scenario_altitude;
}

FlightCost flightCost(const Scenario& s, const FlightEnergy& flight, const PathEnergy& energy,
                      const LinkProfile& link) {
  return {energy, flight.overBattery(energy), outageMetrics(s, link)};
}

Cell cellOf(const Grid& grid, Point p) {
  return {std::min(grid.cols() - 1, static_cast<int>(std::floor(p.x / grid.cellSize()))),
          std::min(grid.rows() - 1, static_cast<int>(std::floor(p.y / grid.cellSize())))};
}

void planOptimumBetweenEnds(Evaluation& e, const ChannelModel& model) {
  Scenario& s = e.scenario;
  s.start = cellOf(s.grid, e.vertices.front());
  s.goal = cellOf(s.grid, e.vertices.back());
  const std::vector<char> no_fly = noFlyFlags(s);
  if (s.start == s.goal) {
    e.notes.push_back("the mission ends in the cell it starts in: no optimum between them");
    return;
  }
  if (no_fly[static_cast<std::size_t>(s.grid.index(s.start))] ||
      no_fly[static_cast<std::size_t>(s.grid.index(s.goal))]) {
    e.notes.push_back("the mission starts or ends in a no-fly cell: no optimum between them");
    return;
  }
  const RadioMap radio = buildRadioMap(s, model);
  e.optimum = planOptimal(s, GridWorld(s, radio), 0);
  if (!e.optimum->greedy.stats.reached_goal) {
    e.notes.push_back(
        "the exact optimum does not reach the mission's last cell within episode.max_steps");
  }
  e.optimum_metrics = measureRoute(s, model, turnPoints(s.grid, e.optimum->greedy.path));
  // As Table II measures a path of the grid (climbs included).
  const std::vector<Cell>& path = e.optimum->greedy.path;
  const FlightEnergy flight(s);
  e.optimum_cost = flightCost(s, flight, flight.ofPath(path), linkProfile(s, model, path));
}

// The position on the scenario's map; InputError naming the item when it is off the map
// (or not a place at all: PROJ gives no number for what it cannot project).
Point onMap(const Scenario& scenario, const MapProjection& projection, const FlightPlan& plan,
            GeoPoint position, const std::string& item) {
  const double width = scenario.grid.cols() * scenario.grid.cellSize();
  const double height = scenario.grid.rows() * scenario.grid.cellSize();
  const Point p = projection.toMap(position);
  if (!(p.x >= 0.0 && p.y >= 0.0 && p.x <= width && p.y <= height)) {
    throw InputError(plan.source + ": " + item +
                     " is off the map: " + formatted("%.0f m east", p.x) + ", " +
                     formatted("%.0f m north", p.y) + " of the south-west corner of a " +
                     formatted("%.0f m", width) + " x " + formatted("%.0f m", height) + " map");
  }
  return p;
}

}  // namespace

Evaluation evaluateMission(const Scenario& scenario, const FlightPlan& plan,
                           const EvaluationOptions& options) {
  Evaluation e;
  e.plan = plan;
  e.scenario = scenario;
  const MapProjection projection = mapProjection(scenario, "evaluate");
  for (std::size_t i = 0; i < plan.points.size(); ++i)
    e.vertices.push_back(onMap(scenario, projection, plan, plan.points[i], plan.point_items[i]));
  e.scenario.altitude_m = flightAltitude(plan, scenario.altitude_m, e.notes);
  e.speed_mps =
      options.speed_mps ? *options.speed_mps : plan.cruise_speed_mps.value_or(scenario.speed_mps);
  if (!options.speed_mps && !plan.cruise_speed_mps) {
    e.notes.push_back("the mission gives no cruise speed: the scenario's " +
                      formatted("%.1f m/s", e.speed_mps) + " (--speed to change)");
  }
  e.scenario.speed_mps = e.speed_mps;  // the handovers' time-to-trigger flies at it
  const auto model = makeChannelModel(e.scenario);
  e.channel_model = model->name();
  e.metrics = measureRoute(e.scenario, *model, e.vertices);
  const FlightEnergy flight(e.scenario);
  e.cost = flightCost(e.scenario, flight, flight.ofPolyline(e.vertices),
                      linkProfile(e.scenario, *model, e.vertices));
  if (plan.return_to) {
    const std::vector<Point> way_back{
        e.vertices.back(),
        onMap(scenario, projection, plan, *plan.return_to, "the return to launch")};
    e.way_back = measureRoute(e.scenario, *model, way_back);
    e.way_back_cost = flightCost(e.scenario, flight, flight.ofPolyline(way_back),
                                 linkProfile(e.scenario, *model, way_back));
    if (e.way_back->legs.front().crosses_no_fly) {
      e.notes.push_back("the return to launch crosses no-fly cells");
    }
  }
  for (std::size_t i = 0; i < e.metrics.legs.size(); ++i) {
    if (e.metrics.legs[i].crosses_no_fly) e.no_fly_legs.push_back(static_cast<int>(i + 1));
  }
  planOptimumBetweenEnds(e, *model);
  return e;
}

nlohmann::ordered_json evaluationJson(const Evaluation& e) {
  const bool battery = e.scenario.vehicle.battery_wh.has_value();
  const auto metrics = [&](const RouteMetrics& r, const FlightCost& c) {
    nlohmann::ordered_json json{{"length_m", r.length_m},
                                {"coverage_reliability", r.coverageReliability()},
                                {"longest_outside_coverage_m", r.longest_outside_m},
                                {"longest_outside_coverage_s", r.longest_outside_m / e.speed_mps},
                                {"energy_wh", c.energy.wattHours()},
                                {"energy_j_per_km", c.energy.joulesPerKm()}};
    addMobilityJson(json, r.mobility);
    if (battery) json["over_battery"] = c.over_battery;
    json["outage_share"] = c.outage.share;
    json["outages"] = c.outage.count;
    json["longest_outage_m"] = c.outage.longest_m;
    json["longest_outage_s"] = c.outage.longest_s;
    if (c.outage.expected_share) json["expected_outage"] = *c.outage.expected_share;
    return json;
  };
  nlohmann::ordered_json legs = nlohmann::ordered_json::array();
  for (const LegMetrics& leg : e.metrics.legs) {
    legs.push_back(
        {{"length_m", leg.length_m},
         {"coverage_reliability", leg.coverageReliability()},
         {"serving_site", leg.serving_site >= 0
                              ? e.scenario.sites[static_cast<std::size_t>(leg.serving_site)].name
                              : ""},
         {"min_rsrp_dbm", leg.min_rsrp_dbm},
         {"min_sinr_db", leg.min_sinr_db},
         {"crosses_no_fly", leg.crosses_no_fly},
         {"handovers", leg.handovers},
         {"handover_failures", leg.handover_failures},
         {"radio_link_failures", leg.radio_link_failures}});
  }
  nlohmann::ordered_json json = {{"mission", e.plan.source},
                                 {"format", e.plan.format},
                                 {"scenario", e.scenario.name},
                                 {"channel_model", e.channel_model},
                                 {"altitude_m", e.scenario.altitude_m},
                                 {"speed_mps", e.speed_mps},
                                 {"route", metrics(e.metrics, e.cost)},
                                 {"no_fly_legs", e.no_fly_legs},
                                 {"legs", legs},
                                 {"skipped_items", e.plan.skipped},
                                 {"notes", e.notes}};
  if (e.way_back) json["return_to_launch"] = metrics(*e.way_back, e.way_back_cost);
  if (e.optimum) json["optimum"] = metrics(e.optimum_metrics, e.optimum_cost);
  return json;
}

std::string evaluationText(const Evaluation& e) {
  const auto line = [&](const std::string& what, const RouteMetrics& r, const FlightCost& c) {
    std::string text = what + ": " + formatted("%.3f km", r.length_m / 1000.0) + ", " +
                       formatted("%.1f %% in reliable coverage", 100.0 * r.coverageReliability()) +
                       ", " + mobilityText(r.mobility) + ", longest stretch outside " +
                       formatted("%.0f m", r.longest_outside_m) + " (" +
                       formatted("%.1f s", r.longest_outside_m / e.speed_mps) +
                       formatted(" at %.1f m/s)", e.speed_mps) + "\n";
    text +=
        "  " + formatted("%.2f Wh", c.energy.wattHours()) +
        formatted(" (%.0f J/km)", c.energy.joulesPerKm()) +
        (c.over_battery ? ", over the battery's usable energy" : "") + "; C2 link out " +
        formatted("%.1f %% of the flight", 100.0 * c.outage.share) + " in " +
        std::to_string(c.outage.count) + " stretches, the longest " +
        formatted("%.0f m", c.outage.longest_m) + formatted(" (%.1f s)", c.outage.longest_s) +
        (c.outage.expected_share ? formatted("; expected %.1f %%", 100.0 * *c.outage.expected_share)
                                 : "") +
        "\n";
    return text;
  };
  std::string text = e.plan.source + " (" + e.plan.format + ", " +
                     std::to_string(e.vertices.size()) + " positions) over " + e.scenario.name +
                     " (" + e.channel_model + formatted(", %.0f m)\n", e.scenario.altitude_m);
  text += line("mission", e.metrics, e.cost);
  if (e.way_back) text += line("then the return to launch", *e.way_back, e.way_back_cost);
  if (e.optimum) text += line("exact optimum between its ends", e.optimum_metrics, e.optimum_cost);
  if (!e.no_fly_legs.empty()) {
    text += "legs crossing no-fly cells:";
    for (int leg : e.no_fly_legs) text += " " + std::to_string(leg);
    text += "\n";
  }
  for (const std::string& s : e.plan.skipped) text += "skipped " + s + "\n";
  for (const std::string& n : e.notes) text += "note: " + n + "\n";
  return text;
}

}  // namespace skyroute
