#include "transport/messages.h"

#include <algorithm>
#include <cmath>

#include "common/scenario.h"
#include "transport/message_checks.h"

namespace skyroute {
namespace {

// An optional per-slot or per-cell probability: empty, or `expected` values in [0, 1].
std::vector<double> requireProbabilities(const std::vector<double>& values, std::size_t expected,
                                         const char* field) {
  if (values.empty()) return values;
  requireSize(values.size(), expected, field);
  for (double v : values) {
    if (!(v >= 0.0 && v <= 1.0))
      throw BadMessage(std::string(field) + " holds a value outside [0, 1]");
  }
  return values;
}

// The generated accessors are calls into another translation unit: each column is taken
// once, not per element (they were a third of a batch's decoding).
template <class M>
void packLinks(const std::vector<LinkMeasurement>& links, M& m) {
  const std::size_t n = links.size();
  std::vector<std::int32_t>& site = m.link_site();
  std::vector<double>& rsrp = m.link_rsrp_dbm();
  std::vector<double>& rsrq = m.link_rsrq_db();
  std::vector<double>& distance = m.link_distance_m();
  site.resize(n);
  rsrp.resize(n);
  rsrq.resize(n);
  distance.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    site[i] = links[i].site;
    rsrp[i] = links[i].rsrp_dbm;
    rsrq[i] = links[i].rsrq_db;
    distance[i] = links[i].distance_m;
  }
}

template <class M>
std::vector<LinkMeasurement> unpackLinks(const M& m, std::size_t expected) {
  const std::vector<std::int32_t>& site = m.link_site();
  const std::vector<double>& rsrp = m.link_rsrp_dbm();
  const std::vector<double>& rsrq = m.link_rsrq_db();
  const std::vector<double>& distance = m.link_distance_m();
  requireSize(site.size(), expected, "link_site");
  requireSize(rsrp.size(), expected, "link_rsrp_dbm");
  requireSize(rsrq.size(), expected, "link_rsrq_db");
  requireSize(distance.size(), expected, "link_distance_m");
  requireFinite(rsrp, "link_rsrp_dbm");
  requireFinite(rsrq, "link_rsrq_db");
  requireFinite(distance, "link_distance_m");
  std::vector<LinkMeasurement> links(expected);
  for (std::size_t i = 0; i < expected; ++i) links[i] = {site[i], rsrp[i], rsrq[i], distance[i]};
  return links;
}

std::size_t neighboursOf(std::int32_t neighbours) {
  if (neighbours < 0 || neighbours > 64) throw BadMessage("neighbours out of range");
  return static_cast<std::size_t>(neighbours);
}

}  // namespace

msg::ActionBatch toMsg(const std::string& run_id, const ActionBatch& batch) {
  msg::ActionBatch m;
  m.run_id(run_id);
  m.tick(batch.tick);
  m.actions(batch.actions);
  return m;
}

ActionBatch fromMsg(const msg::ActionBatch& m) {
  return {m.tick(), m.actions()};
}

msg::LinkQuery toMsg(const std::string& run_id, const LinkQuery& query) {
  msg::LinkQuery m;
  m.run_id(run_id);
  m.tick(query.tick);
  m.cells(query.cells);
  return m;
}

LinkQuery fromMsg(const msg::LinkQuery& m) {
  return {m.tick(), m.cells()};
}

msg::LinkReport toMsg(const std::string& run_id, const LinkReport& report) {
  msg::LinkReport m;
  m.run_id(run_id);
  m.tick(report.tick);
  m.neighbours(report.neighbours);
  m.serving_site(report.serving_site);
  m.reliable(report.reliable);
  packLinks(report.links, m);
  m.outage_probability(report.outage_probability);
  return m;
}

LinkReport fromMsg(const msg::LinkReport& m) {
  LinkReport report;
  report.tick = m.tick();
  report.neighbours = m.neighbours();
  const std::size_t slots = m.serving_site().size();
  requireSize(m.reliable().size(), slots, "reliable");
  report.serving_site = m.serving_site();
  report.reliable = m.reliable();
  report.links = unpackLinks(m, slots * neighboursOf(m.neighbours()));
  report.outage_probability =
      requireProbabilities(m.outage_probability(), slots, "outage_probability");
  return report;
}

msg::ObservationBatch toMsg(const std::string& run_id, const ObservationBatch& b) {
  return toMsg(run_id, ObservationBatch(b));
}

msg::ObservationBatch toMsg(const std::string& run_id, ObservationBatch&& b) {
  msg::ObservationBatch m;
  m.run_id(run_id);
  m.tick(b.tick);
  m.neighbours(b.neighbours);
  m.cell(std::move(b.cell));
  m.heading(std::move(b.heading));
  m.speed_mps(std::move(b.speed_mps));
  m.reward(std::move(b.reward));
  m.length_m(std::move(b.length_m));
  m.reliable_length_m(std::move(b.reliable_length_m));
  m.flags(std::move(b.flags));
  m.serving_site(std::move(b.serving_site));
  packLinks(b.links, m);
  return m;
}

ObservationBatch fromMsg(const msg::ObservationBatch& m) {
  return fromMsg(msg::ObservationBatch(m));
}

ObservationBatch fromMsg(msg::ObservationBatch&& m) {
  const std::size_t slots = m.cell().size();
  requireSize(m.heading().size(), slots, "heading");
  requireSize(m.speed_mps().size(), slots, "speed_mps");
  requireSize(m.reward().size(), slots, "reward");
  requireSize(m.length_m().size(), slots, "length_m");
  requireSize(m.reliable_length_m().size(), slots, "reliable_length_m");
  requireSize(m.flags().size(), slots, "flags");
  requireSize(m.serving_site().size(), slots, "serving_site");
  requireFinite(m.speed_mps(), "speed_mps");
  requireFinite(m.reward(), "reward");
  requireFinite(m.length_m(), "length_m");
  requireFinite(m.reliable_length_m(), "reliable_length_m");
  ObservationBatch b;
  b.tick = m.tick();
  b.neighbours = m.neighbours();
  b.links = unpackLinks(m, slots * neighboursOf(m.neighbours()));
  b.cell = std::move(m.cell());
  b.heading = std::move(m.heading());
  b.speed_mps = std::move(m.speed_mps());
  b.reward = std::move(m.reward());
  b.length_m = std::move(m.length_m());
  b.reliable_length_m = std::move(m.reliable_length_m());
  b.flags = std::move(m.flags());
  b.serving_site = std::move(m.serving_site());
  return b;
}

msg::RadioMap toMsg(const std::string& run_id, const std::string& model, const RadioMap& radio) {
  msg::RadioMap m;
  m.run_id(run_id);
  m.model(model);
  m.cols(radio.grid.cols());
  m.rows(radio.grid.rows());
  m.cell_size_m(radio.grid.cellSize());
  m.neighbours(radio.neighbours);
  m.layers(radio.layers);
  for (int layer = 0; layer < radio.layers; ++layer) {
    for (const Disc& d : radio.zoneOf(layer)) {
      m.zone_x().push_back(d.center.x);
      m.zone_y().push_back(d.center.y);
      m.zone_radius().push_back(d.radius_m);
      m.zone_layer().push_back(layer);
    }
  }
  m.serving_site(radio.serving_site);
  m.reliable(std::vector<std::uint8_t>(radio.reliable.begin(), radio.reliable.end()));
  packLinks(radio.links, m);
  m.outage_probability(radio.outage_probability);
  const MobilityLegs& legs = radio.legs;
  m.leg_actions(legs.actions);
  m.leg_state(legs.state);
  m.leg_serving(legs.serving);
  m.leg_next(legs.next);
  m.leg_handovers(legs.handovers);
  m.leg_failures(legs.failures);
  return m;
}

namespace {

// The legs' columns of consistent lengths and every index in range; that they are this
// world's legs GridWorld checks.
MobilityLegs legsOf(const msg::RadioMap& m, std::size_t states) {
  MobilityLegs legs;
  if (m.leg_state().empty() && m.leg_next().empty()) return legs;
  if (m.leg_actions() < 1 || m.leg_actions() > 10)
    throw BadMessage("leg_actions " + std::to_string(m.leg_actions()) + " (1 to 10)");
  const std::size_t entries = m.leg_state().size();
  const std::size_t leg_count = entries * static_cast<std::size_t>(m.leg_actions());
  requireSize(m.leg_serving().size(), entries, "leg_serving");
  requireSize(m.leg_next().size(), leg_count, "leg_next");
  requireSize(m.leg_handovers().size(), leg_count, "leg_handovers");
  requireSize(m.leg_failures().size(), leg_count, "leg_failures");
  for (int state : m.leg_state())
    if (state < 0 || static_cast<std::size_t>(state) >= states)
      throw BadMessage("leg_state holds a state outside the map");
  for (int next : m.leg_next())
    if (next < 0 || static_cast<std::size_t>(next) >= entries)
      throw BadMessage("leg_next holds an entry outside the legs");
  legs.actions = m.leg_actions();
  legs.state = m.leg_state();
  legs.serving = m.leg_serving();
  legs.next = m.leg_next();
  legs.handovers = m.leg_handovers();
  legs.failures = m.leg_failures();
  return legs;
}

}  // namespace

RadioMap fromMsg(const msg::RadioMap& m, const Grid& grid) {
  if (m.cols() != grid.cols() || m.rows() != grid.rows() || m.cell_size_m() != grid.cellSize()) {
    throw BadMessage("radio map for a " + std::to_string(m.cols()) + "x" +
                     std::to_string(m.rows()) + " grid, expected " + std::to_string(grid.cols()) +
                     "x" + std::to_string(grid.rows()));
  }
  if (m.layers() < 1 || m.layers() > kMaxLayers) {
    throw BadMessage("radio map of " + std::to_string(m.layers()) + " altitude layers (1 to " +
                     std::to_string(kMaxLayers) + ")");
  }
  const auto cells =
      static_cast<std::size_t>(grid.cellCount()) * static_cast<std::size_t>(m.layers());
  requireSize(m.serving_site().size(), cells, "serving_site");
  requireSize(m.reliable().size(), cells, "reliable");
  requireSize(m.zone_y().size(), m.zone_x().size(), "zone_y");
  requireSize(m.zone_radius().size(), m.zone_x().size(), "zone_radius");
  requireSize(m.zone_layer().size(), m.zone_x().size(), "zone_layer");
  requireFinite(m.zone_x(), "zone_x");
  requireFinite(m.zone_y(), "zone_y");
  requireFinite(m.zone_radius(), "zone_radius");
  RadioMap radio;
  radio.grid = grid;
  radio.neighbours = m.neighbours();
  radio.layers = m.layers();
  radio.higher_zones.resize(static_cast<std::size_t>(m.layers() - 1));
  radio.links = unpackLinks(m, cells * neighboursOf(m.neighbours()));
  radio.serving_site = m.serving_site();
  radio.reliable.assign(m.reliable().begin(), m.reliable().end());
  radio.outage_probability =
      requireProbabilities(m.outage_probability(), cells, "outage_probability");
  radio.legs = legsOf(m, cells);
  for (std::size_t i = 0; i < m.zone_x().size(); ++i) {
    const int layer = m.zone_layer()[i];
    if (layer < 0 || layer >= m.layers()) {
      throw BadMessage("zone_layer " + std::to_string(layer) + " outside the map's layers");
    }
    auto& zone =
        layer == 0 ? radio.reliable_zone : radio.higher_zones[static_cast<std::size_t>(layer - 1)];
    zone.push_back({{m.zone_x()[i], m.zone_y()[i]}, m.zone_radius()[i]});
  }
  return radio;
}

msg::ScenarioText toMsg(const RunAnnouncement& a) {
  msg::ScenarioText m;
  m.run_id(a.run_id);
  m.source_file(a.source_file);
  m.yaml(a.yaml);
  m.algorithms(a.algorithms);
  m.seeds(a.seeds);
  m.parallel_envs(a.parallel_envs);
  return m;
}

RunAnnouncement fromMsg(const msg::ScenarioText& m) {
  return {m.run_id(), m.source_file(), m.yaml(), m.algorithms(), m.seeds(), m.parallel_envs()};
}

msg::EpisodeStats toMsg(const std::string& run_id, std::uint32_t tick,
                        const std::vector<FinishedEpisode>& finished) {
  msg::EpisodeStats m;
  m.run_id(run_id);
  m.tick(tick);
  for (const FinishedEpisode& f : finished) {
    m.algorithm().push_back(f.learner.algorithm);
    m.seed().push_back(f.learner.seed);
    m.episode().push_back(f.record.episode);
    m.episode_return().push_back(f.record.episode_return);
    m.steps().push_back(f.record.steps);
    m.coverage_reliability().push_back(f.record.coverage_reliability);
    m.epsilon().push_back(f.record.epsilon);
    m.reached_goal().push_back(f.record.reached_goal ? 1 : 0);
  }
  return m;
}

msg::Policy toPolicyMsg(const std::string& run_id, const RunResult& run) {
  msg::Policy m;
  m.run_id(run_id);
  m.algorithm(run.algorithm);
  m.seed(run.seed);
  if (!run.state_values.empty()) {
    m.states(static_cast<std::int32_t>(run.state_values.size()));
    m.actions(1);
    m.q_values(run.state_values);
  }
  for (const EpisodeRecord& e : run.curve) {
    m.curve_episode().push_back(e.episode);
    m.curve_return().push_back(e.episode_return);
    m.curve_steps().push_back(e.steps);
    m.curve_coverage().push_back(e.coverage_reliability);
    m.curve_epsilon().push_back(e.epsilon);
    m.curve_reached().push_back(e.reached_goal ? 1 : 0);
  }
  for (Cell c : run.greedy.path) {
    m.path_x().push_back(c.x);
    m.path_y().push_back(c.y);
    m.path_layer().push_back(c.z);
  }
  const EpisodeStats& s = run.greedy.stats;
  m.path_steps(s.steps);
  m.path_return(s.episode_return);
  m.path_length_m(s.length_m);
  m.path_reliable_length_m(s.reliable_length_m);
  m.path_reached_goal(s.reached_goal);
  m.weights(std::vector<std::uint8_t>(run.weights.begin(), run.weights.end()));
  return m;
}

RunResult fromPolicyMsg(const msg::Policy& m) {
  const std::size_t episodes = m.curve_episode().size();
  requireSize(m.curve_return().size(), episodes, "curve_return");
  requireSize(m.curve_steps().size(), episodes, "curve_steps");
  requireSize(m.curve_coverage().size(), episodes, "curve_coverage");
  requireSize(m.curve_epsilon().size(), episodes, "curve_epsilon");
  requireSize(m.curve_reached().size(), episodes, "curve_reached");
  requireSize(m.path_y().size(), m.path_x().size(), "path_y");
  requireSize(m.path_layer().size(), m.path_x().size(), "path_layer");
  RunResult run;
  run.algorithm = m.algorithm();
  run.seed = m.seed();
  if (m.states() > 0 && m.actions() > 0) {
    requireSize(m.q_values().size(),
                static_cast<std::size_t>(m.states()) * static_cast<std::size_t>(m.actions()),
                "q_values");
    // One value per state; files recorded before state values hold whole Q-tables,
    // whose rows give V(s) = max_a Q(s, a).
    const auto actions = static_cast<std::size_t>(m.actions());
    for (std::size_t s = 0; s < static_cast<std::size_t>(m.states()); ++s) {
      const auto row = m.q_values().begin() + static_cast<long>(s * actions);
      run.state_values.push_back(*std::max_element(row, row + static_cast<long>(actions)));
    }
  }
  for (std::size_t e = 0; e < episodes; ++e) {
    run.curve.push_back({m.curve_episode()[e], m.curve_return()[e], m.curve_steps()[e],
                         m.curve_coverage()[e], m.curve_epsilon()[e], m.curve_reached()[e] != 0});
  }
  for (std::size_t i = 0; i < m.path_x().size(); ++i)
    run.greedy.path.push_back({m.path_x()[i], m.path_y()[i], m.path_layer()[i]});
  run.greedy.stats.steps = m.path_steps();
  run.greedy.stats.episode_return = m.path_return();
  run.greedy.stats.length_m = m.path_length_m();
  run.greedy.stats.reliable_length_m = m.path_reliable_length_m();
  run.greedy.stats.reached_goal = m.path_reached_goal();
  run.weights.assign(m.weights().begin(), m.weights().end());
  return run;
}

}  // namespace skyroute
