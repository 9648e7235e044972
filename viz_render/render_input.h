// What the renderer draws, as plain data: the scenario's map, the coverage field, the
// greedy paths and the learning curves. Built from a run file or a live run by the app
// layer, so this library depends on neither DDS nor SQLite.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/coverage_field.h"
#include "common/scenario.h"

namespace skyroute {

// The C2 link along a path, sampled (cellular_channel/link_profile.h): what the link
// profile figure draws. Empty when the path was not measured.
struct LinkTrace {
  std::vector<double> flown_m;  // distance along the path of each sample
  std::vector<double> rsrp_dbm;
  std::vector<double> sinr_db;
  std::vector<std::pair<double, double>> reliable;  // stretches in the reliable zone, flown m
  std::vector<double> handovers_m;                  // where the serving cell changes
  std::vector<double> failures_m;  // where a radio link or a handover failed (mobility.h)
};

// One algorithm's greedy path: the one most seeds share, and the other seeds' distinct
// paths, drawn faint.
struct PathToDraw {
  std::string label;        // "Q-learning"
  int colour_index = 0;     // into the line palette; -1 for black (the exact optimum)
  std::vector<Cell> cells;  // take-off first
  // When given, the path is drawn through these (metres on the map) instead of the
  // cells' centres: a mission's waypoints.
  std::vector<Point> points;
  double length_km = 0.0;
  double coverage_reliability = 0.0;  // 0..1, eq. 4
  bool reached_goal = false;
  int handovers = -1;     // serving-cell changes along `cells`; -1: not counted
  int seeds_sharing = 1;  // seeds whose greedy path is `cells`
  int seeds_total = 1;
  std::vector<std::vector<Cell>> other_paths;
  LinkTrace link;
};

// Return per episode of one algorithm, one vector per seed (episode order).
struct CurvesToDraw {
  std::string label;
  int colour_index = 0;
  std::vector<std::vector<double>> returns_by_seed;
};

struct RenderInput {
  Scenario scenario;
  std::string channel_model;
  CoverageField coverage;
  std::vector<PathToDraw> paths;  // the exact optimum among them, if known
  std::vector<CurvesToDraw> curves;
  std::optional<double> optimal_return;
};

struct RenderOptions {
  int width_px = 1600;  // every image's width; layout, text and lines scale with it
  double scale = 1.0;   // text and line size on top of that (like a dpi setting)
};

}  // namespace skyroute
