#include "mission/fleet_evaluation.h"

#include <algorithm>
#include <filesystem>

#include "common/error.h"
#include "viz_render/canvas.h"

namespace skyroute {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> planFiles(const std::string& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".plan" && ext != ".waypoints")) continue;
    if (ext == ".waypoints" && fs::exists(fs::path(e.path()).replace_extension(".plan"))) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir + ": holds no .plan or .waypoints files");
  return files;
}

std::string pairName(const FleetEvaluation& f, const ClosestApproach& c) {
  return f.ids[static_cast<std::size_t>(c.a)] + " and " + f.ids[static_cast<std::size_t>(c.b)];
}

std::string latLon(const GeoPoint& p) {
  return formatted("%.6f", p.latitude_deg) + ", " + formatted("%.6f", p.longitude_deg);
}

}  // namespace

FleetEvaluation evaluateFleet(const Scenario& scenario, const std::string& dir,
                              const EvaluationOptions& options) {
  FleetEvaluation f;
  std::vector<FlightPlan> plans;
  for (const fs::path& file : planFiles(dir)) {
    plans.push_back(readFlightPlan(file.string()));
    f.ids.push_back(file.stem().string());
    f.evaluations.push_back(evaluateMission(scenario, plans.back(), options));
  }
  f.check = checkPlans(plans, scenario);
  f.separation_m = scenario.fleet.separation_m;
  f.vertical_separation_m = scenario.fleet.vertical_separation_m;
  const MapProjection projection = mapProjection(scenario, "a fleet's plans");
  for (const ClosestApproach& c : f.check.conflicts) {
    const auto where = [&](int k) {
      return projection.toGeo(positionAt(f.check.flights[static_cast<std::size_t>(k)], c.time_s));
    };
    f.conflict_positions.push_back({where(c.a), where(c.b)});
  }
  return f;
}

std::string fleetEvaluationText(const FleetEvaluation& f) {
  std::string text;
  for (std::size_t k = 0; k < f.evaluations.size(); ++k)
    text += "UAV " + f.ids[k] + ": " + evaluationText(f.evaluations[k]);
  text += "separation " + formatted("%g m", f.separation_m) + " (" +
          formatted("%g m", f.vertical_separation_m) + " in height), flown in time: ";
  const ClosestApproach& closest = f.check.closest;
  text += closest.a < 0 ? "no two in the air together"
                        : "closest approach " + formatted("%.1f m", closest.distance_m) + " (" +
                              pairName(f, closest) + formatted(" at %.1f s)", closest.time_s);
  text += f.check.conflicts.empty()
              ? ", no pair closer\n"
              : ", " + std::to_string(f.check.conflicts.size()) + " pairs closer:\n";
  for (std::size_t k = 0; k < f.check.conflicts.size(); ++k) {
    const ClosestApproach& c = f.check.conflicts[k];
    text += "  " + pairName(f, c) + ": " + formatted("%.1f m", c.distance_m) +
            formatted(" apart at %.1f s, ", c.time_s) + "over " +
            latLon(f.conflict_positions[k].first) + " and " +
            latLon(f.conflict_positions[k].second) + "\n";
  }
  text +=
      "note: each plan's coverage is its own; the load the others put on the network is "
      "not modelled\n";
  return text;
}

nlohmann::ordered_json fleetEvaluationJson(const FleetEvaluation& f) {
  using Json = nlohmann::ordered_json;
  Json plans = Json::array(), conflicts = Json::array();
  for (std::size_t k = 0; k < f.evaluations.size(); ++k) {
    Json e = evaluationJson(f.evaluations[k]);
    e["id"] = f.ids[k];
    plans.push_back(e);
  }
  for (std::size_t k = 0; k < f.check.conflicts.size(); ++k) {
    const ClosestApproach& c = f.check.conflicts[k];
    const auto at = [](const GeoPoint& p) {
      return Json{{"latitude_deg", p.latitude_deg}, {"longitude_deg", p.longitude_deg}};
    };
    conflicts.push_back({{"a", f.ids[static_cast<std::size_t>(c.a)]},
                         {"b", f.ids[static_cast<std::size_t>(c.b)]},
                         {"distance_m", c.distance_m},
                         {"time_s", c.time_s},
                         {"a_at", at(f.conflict_positions[k].first)},
                         {"b_at", at(f.conflict_positions[k].second)}});
  }
  const ClosestApproach& closest = f.check.closest;
  Json closest_json = nullptr;
  if (closest.a >= 0) {
    closest_json = {{"a", f.ids[static_cast<std::size_t>(closest.a)]},
                    {"b", f.ids[static_cast<std::size_t>(closest.b)]},
                    {"distance_m", closest.distance_m},
                    {"time_s", closest.time_s}};
  }
  return {{"plans", plans},
          {"separation_m", f.separation_m},
          {"vertical_separation_m", f.vertical_separation_m},
          {"closest_approach", closest_json},
          {"conflicts", conflicts}};
}

}  // namespace skyroute
