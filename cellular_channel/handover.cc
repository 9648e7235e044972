#include "cellular_channel/handover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <thread>

#include "cellular_channel/interference.h"
#include "cellular_channel/leg_bounds.h"
#include "cellular_channel/site_search.h"

namespace skyroute {

std::vector<Point> samplesAlong(const std::vector<Point>& vertices, double sample_m) {
  std::vector<Point> points;
  if (vertices.empty()) return points;
  points.push_back(vertices.front());
  double next_m = sample_m;  // distance from take-off of the next sample
  double leg_start_m = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const Point a = vertices[i - 1], b = vertices[i];
    const double length = distance(a, b);
    // A sample closer than a millimetre to the leg's end is the end itself, so that a
    // straight run flown as one leg or as many gives the same samples.
    for (; next_m < leg_start_m + length - 1e-3; next_m += sample_m) {
      const double t = (next_m - leg_start_m) / length;
      points.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
    }
    leg_start_m += length;
  }
  if (vertices.size() > 1) points.push_back(vertices.back());
  return points;
}

AltitudeSearches::Layer::Layer(const Scenario& s, double altitude, const ChannelModel& model)
    : scenario(atAltitude(s, altitude)), search(scenario, model) {}

Scenario AltitudeSearches::Layer::atAltitude(Scenario s, double altitude) {
  s.altitude_m = altitude;
  return s;
}

const AltitudeSearches::Layer& AltitudeSearches::at(double altitude_m) {
  for (const auto& layer : layers_)
    if (layer->scenario.altitude_m == altitude_m) return *layer;
  layers_.push_back(std::make_unique<Layer>(scenario_, altitude_m, model_));
  return *layers_.back();
}

namespace {

// The flight as mobility.h sees it: position by time along the legs, links from the
// channel model, the last instant's links kept (a frame asks for them several times).
class PathRadioView : public RadioView {
 public:
  PathRadioView(AltitudeSearches& searches, const std::vector<Point>& vertices,
                const std::vector<double>& altitudes_m)
      : scenario_(searches.scenario()), model_(searches.model()), vertices_(vertices) {
    starts_m_.push_back(0.0);
    for (std::size_t i = 1; i < vertices_.size(); ++i)
      starts_m_.push_back(starts_m_.back() + distance(vertices_[i - 1], vertices_[i]));
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const double altitude = i < altitudes_m.size() ? altitudes_m[i] : scenario_.altitude_m;
      leg_layer_.push_back(&searches.at(altitude));
    }
  }
  double lengthM() const { return starts_m_.back(); }

  void measure(double t_s, int serving, std::vector<CellSample>& out) override {
    linksAt(t_s);
    if (at_m_ == measured_at_m_ && serving == measured_serving_) {
      out = measured_;  // the same links and serving cell as the last frame
      return;
    }
    measureAnew(serving, out);
    measured_ = out, measured_at_m_ = at_m_, measured_serving_ = serving;
  }

  void measureAnew(int serving, std::vector<CellSample>& out) {
    out.clear();
    const int strongest = strongestIndex();
    std::vector<int> order(near_.links.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return near_.links[static_cast<std::size_t>(a)].distance_m <
             near_.links[static_cast<std::size_t>(b)].distance_m;
    });
    const std::size_t nearest =
        std::min(order.size(), static_cast<std::size_t>(scenario_.channel.mobility.measured_cells));
    std::vector<char> measured(near_.links.size(), 0);
    for (std::size_t k = 0; k < nearest; ++k) measured[static_cast<std::size_t>(order[k])] = 1;
    measured[static_cast<std::size_t>(strongest)] = 1;
    bool serving_measured = false;
    for (std::size_t i = 0; i < near_.links.size(); ++i) {
      const LinkMeasurement& l = near_.links[i];
      if (l.site == serving) measured[i] = 1, serving_measured = true;
      if (measured[i]) out.push_back({l.site, l.rsrp_dbm, l.rsrq_db});
    }
    if (!serving_measured && serving >= 0) {  // a far serving site, summed in aggregate
      const LinkMeasurement l = farLink(serving);
      out.push_back({serving, l.rsrp_dbm, l.rsrq_db});
    }
  }

  double sinrDb(double t_s, int site) override {
    linksAt(t_s);
    if (at_m_ != sinr_at_m_ || site != sinr_site_) {
      sinr_db_ = sinrAnew(site), sinr_at_m_ = at_m_, sinr_site_ = site;
    }
    return sinr_db_;
  }

  double sinrAnew(int site) const {
    for (std::size_t i = 0; i < near_.links.size(); ++i)
      if (near_.links[i].site == site)
        return skyroute::sinrDb(near_, static_cast<int>(i), scenario_.channel.interference);
    const InterferenceSpec& spec = scenario_.channel.interference;
    double summed_mw = near_.far_mid_mw;
    for (std::size_t i = 0; i < near_.links.size(); ++i)
      if (near_.summed[i]) summed_mw += milliwatts(near_.rsrp_dbm[i]);
    return farLink(site).rsrp_dbm -
           10.0 * std::log10(milliwatts(spec.noisePerResourceElementDbm()) + spec.load * summed_mw);
  }

  int strongest(double t_s) override {
    linksAt(t_s);
    return near_.links[static_cast<std::size_t>(strongestIndex())].site;
  }
  double altitudeM(double t_s) override { return linksAt(t_s), altitudeNow(); }

  // Whether a flight of `duration_s` from `serving`, filters and timers fresh, can have
  // no event at all under A3, so the state machine need not run (LegFlier::fly). Radio
  // link monitoring compares each frame's SINR with Qout, and the frames' SINR is that
  // of the points where the links are taken: at least Qout at every point, no frame is
  // out of sync. Layer 1 and layer 3 average in dB (mobility.cc), so a filtered RSRP is
  // a weighted mean of its cell's values at those points: when the serving cell's least
  // value leads every other site's greatest by more than hysteresis plus offset (less a
  // margin far above rounding), no neighbour can enter A3.
  bool quietFrom(int serving, double duration_s, const MobilitySpec& spec) {
    constexpr double kMarginDb = 1e-6;
    double least_serving_dbm = std::numeric_limits<double>::infinity();
    double greatest_other_dbm = -std::numeric_limits<double>::infinity();
    const long long last = lastRadioFrame(duration_s);
    for (long long frame = 0; frame <= last; ++frame) {
      const double before_m = at_m_;
      const std::size_t before_leg = at_leg_;
      linksAt(static_cast<double>(frame) * kRadioFrameS);
      if (frame > 0 && at_m_ == before_m && at_leg_ == before_leg) continue;  // same links
      if (sinrDb(static_cast<double>(frame) * kRadioFrameS, serving) < spec.qout_db) return false;
      bool serving_near = false;
      for (const LinkMeasurement& l : near_.links) {
        if (l.site == serving) {
          least_serving_dbm = std::min(least_serving_dbm, l.rsrp_dbm), serving_near = true;
        } else {
          greatest_other_dbm = std::max(greatest_other_dbm, l.rsrp_dbm);
        }
      }
      if (!serving_near) least_serving_dbm = std::min(least_serving_dbm, farLink(serving).rsrp_dbm);
      const A3Spec& a3 = spec.a3At(altitudeNow());
      if (greatest_other_dbm - least_serving_dbm >= a3.hysteresis_db + a3.offset_db - kMarginDb)
        return false;
    }
    return true;
  }
  double flownM(double t_s) override { return std::min(t_s * scenario_.speed_mps, lengthM()); }

 private:
  // The links where the UAV is at t, taken every link_step_m of flown distance (the
  // nearest such point; every frame's own point with 0) and kept while it stays there.
  void linksAt(double t_s) {
    if (t_s == linked_t_s_) return;  // a frame asks several times
    linked_t_s_ = t_s;
    const double step = scenario_.channel.mobility.link_step_m;
    const double flown =
        step > 0.0 ? std::min(std::round(flownM(t_s) / step) * step, lengthM()) : flownM(t_s);
    const Point p = positionAt(flown);  // also sets leg_ to the leg flown there
    if (flown == at_m_ && leg_ == at_leg_) return;
    at_m_ = flown, at_leg_ = leg_;
    leg_layer_[leg_]->search.linksAt(p, 1, /*need_power=*/true, near_);
    measured_at_m_ = sinr_at_m_ = -1.0;  // new links: the answers kept are stale
  }
  std::size_t lastLeg() const {
    for (std::size_t k = vertices_.size() - 1; k-- > 0;)
      if (starts_m_[k + 1] > starts_m_[k]) return k;
    return 0;
  }

  double altitudeNow() const { return leg_layer_[leg_]->scenario.altitude_m; }
  int strongestIndex() const { return strongestSite(near_.rsrp_dbm); }
  LinkMeasurement farLink(int site) const {
    LinkMeasurement l = model_.link(scenario_.sites, site, position_, altitudeNow());
    if (model_.rsrqFromInterference())
      l.rsrq_db = l.rsrp_dbm - rsrqDenominatorDb(near_, scenario_.channel.interference);
    return l;
  }
  // The point `flown_m` along the legs; leg_ becomes the index of the vertex the leg
  // there starts from (a climb, of no length, is never the leg at a distance).
  Point positionAt(double flown_m) {
    const auto leg = std::upper_bound(starts_m_.begin(), starts_m_.end(), flown_m);
    const std::size_t i = static_cast<std::size_t>(leg - starts_m_.begin());
    leg_ = i >= vertices_.size() ? lastLeg() : i - 1;
    if (i >= vertices_.size()) return position_ = vertices_.back();
    const Point a = vertices_[i - 1], b = vertices_[i];
    const double t = (flown_m - starts_m_[i - 1]) / (starts_m_[i] - starts_m_[i - 1]);
    return position_ = {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
  }

  const Scenario& scenario_;
  const ChannelModel& model_;
  const std::vector<Point>& vertices_;
  std::vector<const AltitudeSearches::Layer*> leg_layer_;  // per vertex: its leg's search
  std::size_t leg_ = 0, at_leg_ = 0;
  std::vector<double> starts_m_;      // flown distance at each vertex
  double at_m_ = -1.0;                // the flown distance of near_ (on at_leg_)
  double linked_t_s_ = -1.0;          // the last time linksAt was asked for
  std::vector<CellSample> measured_;  // measure()'s answer at measured_at_m_
  double measured_at_m_ = -1.0;
  int measured_serving_ = -2;
  double sinr_db_ = 0.0;  // sinrDb()'s answer for sinr_site_ at sinr_at_m_
  double sinr_at_m_ = -1.0;
  int sinr_site_ = -2;
  Point position_;
  NearbyLinks near_;
};

}  // namespace

MobilityTrace flyAlong(const Scenario& scenario, const ChannelModel& model,
                       const std::vector<Point>& vertices, const std::vector<double>& altitudes_m) {
  if (vertices.empty() || scenario.sites.empty()) return {};
  AltitudeSearches searches(scenario, model);
  PathRadioView view(searches, vertices, altitudes_m);
  return flyMobility(view, view.lengthM() / scenario.speed_mps, scenario.channel.mobility);
}

LegFlier::LegFlier(const Scenario& scenario, const ChannelModel& model)
    : searches_(scenario, model) {
  searches_.at(scenario.altitude_m);
  for (double altitude : scenario.altitudes_m) searches_.at(altitude);
}

namespace {
// Whether the leg of `view` is quiet (LegFlier::fly): by the bounds where the model
// allows them and every site is summed, else by the samples. A leg the bounds do not
// show quiet is not sampled: it almost never is (8 of the paper's 3,353 legs), and the
// state machine gives the same outcome either way.
LegQuiet quietness(AltitudeSearches& searches, PathRadioView& view, Point from, Point to,
                   double altitude_m, int serving, double duration_s) {
  const MobilitySpec& spec = searches.scenario().channel.mobility;
  if (serving < 0 || spec.algorithm != HandoverAlgorithm::kA3Rsrp || spec.triggering_cells < 1)
    return LegQuiet::kNo;
  const AltitudeSearches::Layer& layer = searches.at(altitude_m);
  if (!layer.search.aggregates() && searches.model().rsrpFallsWithDistance()) {
    return quietByBounds(layer.scenario, searches.model(), from, to, serving, spec)
               ? LegQuiet::kByBounds
               : LegQuiet::kNo;
  }
  return view.quietFrom(serving, duration_s, spec) ? LegQuiet::kBySamples : LegQuiet::kNo;
}
}  // namespace

MobilityTrace LegFlier::fly(Point from, Point to, double altitude_m, int first_serving,
                            LegQuiet* quiet) const {
  const std::vector<Point> vertices{from, to};
  PathRadioView view(searches_, vertices, {altitude_m, altitude_m});
  const double duration_s = view.lengthM() / searches_.scenario().speed_mps;
  const MobilitySpec& spec = searches_.scenario().channel.mobility;
  if (quiet) *quiet = quietness(searches_, view, from, to, altitude_m, first_serving, duration_s);
  if (!quiet || *quiet == LegQuiet::kNo) return flyMobility(view, duration_s, spec, first_serving);
  // What the state machine gives for such a flight: the serving cell at every report.
  MobilityTrace trace;
  trace.serving.assign(
      static_cast<std::size_t>(lastRadioFrame(duration_s) / framesPerMeasurement(spec) + 1),
      first_serving);
  trace.metrics.flown_m = view.flownM(duration_s);
  trace.final_serving = first_serving;
  return trace;
}

int LegFlier::strongestAt(Point p, double altitude_m) const {
  const std::vector<Point> vertices{p};
  PathRadioView view(searches_, vertices, {altitude_m});
  return view.strongest(0.0);
}

MobilityTrace flyPath(const Scenario& scenario, const ChannelModel& model,
                      const std::vector<Cell>& path) {
  std::vector<Point> vertices;
  std::vector<double> altitudes_m;
  for (Cell c : path) {
    vertices.push_back(scenario.grid.center(c));
    const std::size_t layer = static_cast<std::size_t>(c.z);
    altitudes_m.push_back(layer < scenario.altitudes_m.size() ? scenario.altitudes_m[layer]
                                                              : scenario.altitude_m);
  }
  return flyAlong(scenario, model, vertices, altitudes_m);
}

const MobilityMetrics& HandoverCounter::metrics(const std::vector<Cell>& path) {
  const auto it = flown_.find(path);
  if (it != flown_.end()) return it->second;
  return flown_.emplace(path, flyPath(scenario_, model_, path).metrics).first->second;
}

void HandoverCounter::flyAll(const std::vector<const std::vector<Cell>*>& paths) {
  std::vector<const std::vector<Cell>*> todo;
  std::set<std::vector<Cell>> seen;
  for (const std::vector<Cell>* path : paths)
    if (!flown_.count(*path) && seen.insert(*path).second) todo.push_back(path);
  std::vector<MobilityMetrics> metrics(todo.size());
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1,
                                                      std::max<std::size_t>(1, todo.size()));
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < threads; ++w) {
    workers.emplace_back([&, w] {
      for (std::size_t i = w; i < todo.size(); i += threads)
        metrics[i] = flyPath(scenario_, model_, *todo[i]).metrics;
    });
  }
  for (std::thread& worker : workers) worker.join();
  for (std::size_t i = 0; i < todo.size(); ++i) flown_.emplace(*todo[i], metrics[i]);
}

}  // namespace skyroute
