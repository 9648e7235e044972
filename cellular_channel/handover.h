// Handovers and link failures along a flown path: the UAV flies the path's cell centres
// (or a mission's waypoints) in straight legs at the scenario's speed and altitude, and
// the UE state machine of mobility.h runs on what it measures there, with the scenario's
// channel.mobility. The links come from the scenario's channel model: every site's
// RSRP and the serving cell's SINR against all of them (interference.h), with the
// measured cells the serving and strongest ones and the `measured_cells` nearest. The
// links are taken every `link_step_m` (1 m) of flown distance and held between: at
// 15 m/s one evaluation serves about 7 frames.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/mobility.h"
#include "cellular_channel/site_search.h"

namespace skyroute {

// A site search per altitude flown, each asking the model at its own scenario's altitude.
// at() adds a missing altitude; once every altitude is in, at() only reads, and threads
// may share it.
class AltitudeSearches {
 public:
  struct Layer {
    Layer(const Scenario& s, double altitude, const ChannelModel& model);
    static Scenario atAltitude(Scenario s, double altitude);
    Scenario scenario;
    SiteSearch search;
  };
  AltitudeSearches(const Scenario& scenario, const ChannelModel& model)
      : scenario_(scenario), model_(model) {}
  const Layer& at(double altitude_m);
  const Scenario& scenario() const { return scenario_; }
  const ChannelModel& model() const { return model_; }

 private:
  const Scenario& scenario_;
  const ChannelModel& model_;
  std::vector<std::unique_ptr<Layer>> layers_;
};

// The mobility of a flight along straight legs between `vertices` (metres on the map),
// the leg from vertex i - 1 to i at `altitudes_m[i - 1]` when given (one per vertex; a
// climb, of no horizontal length, takes no time here), else at the scenario's altitude.
MobilityTrace flyAlong(const Scenario& scenario, const ChannelModel& model,
                       const std::vector<Point>& vertices,
                       const std::vector<double>& altitudes_m = {});
// The same through the centres of `path`'s cells, each at its layer's altitude.
MobilityTrace flyPath(const Scenario& scenario, const ChannelModel& model,
                      const std::vector<Cell>& path);

// The points sampled: the first vertex, then every `sample_m` of flown distance, then the
// last vertex. Collinear vertices change nothing.
std::vector<Point> samplesAlong(const std::vector<Point>& vertices, double sample_m);

// Whether LegFlier::fly found a leg quiet, and how: from the model's values at a few of
// its points (leg_bounds.h) or at every point where the links are taken.
enum class LegQuiet { kNo, kByBounds, kBySamples };

// Single straight legs flown from a given serving cell, as the legs of the (cell, serving
// cell) MDP (common/mobility_legs.h) are: filters and timers fresh at the leg's start.
// The scenario's altitudes are searched at construction, so threads may share it.
class LegFlier {
 public:
  LegFlier(const Scenario& scenario, const ChannelModel& model);
  // With `quiet`, a leg on which nothing can happen (under A3: the serving cell's SINR
  // at least Qout throughout, its RSRP leading every other site's by more than
  // hysteresis plus offset) is not flown through the state machine; *quiet says whether
  // it was such a leg, and the trace is the machine's: the same serving cell, no event.
  MobilityTrace fly(Point from, Point to, double altitude_m, int first_serving,
                    LegQuiet* quiet = nullptr) const;
  // The strongest site at `p`: the take-off's first serving cell.
  int strongestAt(Point p, double altitude_m) const;

 private:
  // at() of an altitude already searched only reads (see AltitudeSearches).
  mutable AltitudeSearches searches_;
};

// flyPath's metrics for many paths of one scenario, each distinct path flown once (seeds
// often share a greedy path). Keeps references: the scenario and model must outlive it.
class HandoverCounter {
 public:
  HandoverCounter(const Scenario& scenario, const ChannelModel& model)
      : scenario_(scenario), model_(model) {}
  const MobilityMetrics& metrics(const std::vector<Cell>& path);
  // Flies the distinct paths not flown yet, on every hardware thread (each path alone, so
  // the metrics are those of flying them one by one).
  void flyAll(const std::vector<const std::vector<Cell>*>& paths);
  const MobilitySpec& spec() const { return scenario_.channel.mobility; }

 private:
  const Scenario& scenario_;
  const ChannelModel& model_;
  std::map<std::vector<Cell>, MobilityMetrics> flown_;
};

}  // namespace skyroute
