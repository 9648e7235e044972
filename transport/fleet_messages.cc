#include "transport/fleet_messages.h"

#include <cmath>

#include "transport/message_checks.h"

namespace skyroute {
namespace {

std::size_t indexIn(std::int32_t value, std::size_t count, const char* field) {
  if (value < 0 || static_cast<std::size_t>(value) >= count)
    throw BadMessage(std::string(field) + " " + std::to_string(value) + " out of range");
  return static_cast<std::size_t>(value);
}

double finite(double value, const char* field) {
  if (!std::isfinite(value)) throw BadMessage(std::string(field) + " is not a finite number");
  return value;
}

}  // namespace

msg::FleetPlan toMsg(const std::string& run_id, const FleetFlight& flight) {
  msg::FleetPlan m;
  m.run_id(run_id);
  m.planner(flight.planner);
  m.sample_s(flight.sample_s);
  m.samples(flight.samples);
  m.first_step().push_back(0);
  for (const TimedRoute& r : flight.routes) {
    m.uav_id().push_back(r.id);
    m.departure_s().push_back(r.departure_s);
    m.arrived().push_back(r.arrived ? 1 : 0);
    for (const TimedCell& step : r.steps) {
      m.step_x().push_back(step.cell.x);
      m.step_y().push_back(step.cell.y);
      m.step_z().push_back(step.cell.z);
      m.step_time_s().push_back(step.time_s);
    }
    m.first_step().push_back(static_cast<std::uint32_t>(m.step_x().size()));
  }
  return m;
}

FleetFlight fromMsg(const msg::FleetPlan& m, const Grid& grid, int layers) {
  const std::size_t uavs = m.uav_id().size();
  if (uavs == 0 || uavs > kMaxFleetUavs) throw BadMessage("uav_id: no UAV, or too many");
  requireSize(m.departure_s().size(), uavs, "departure_s");
  requireSize(m.arrived().size(), uavs, "arrived");
  requireSize(m.first_step().size(), uavs + 1, "first_step");
  const std::size_t steps = m.step_x().size();
  requireSize(m.step_y().size(), steps, "step_y");
  requireSize(m.step_z().size(), steps, "step_z");
  requireSize(m.step_time_s().size(), steps, "step_time_s");
  requireFinite(m.departure_s(), "departure_s");
  requireFinite(m.step_time_s(), "step_time_s");
  if (!(m.sample_s() > 0.0 && m.sample_s() <= 3600.0)) throw BadMessage("sample_s out of range");
  if (m.samples() > kMaxFleetSamples) throw BadMessage("samples out of range");
  if (m.first_step().front() != 0 || m.first_step().back() != steps)
    throw BadMessage("first_step does not cover the steps");
  FleetFlight flight{m.planner(), m.sample_s(), m.samples(), {}};
  flight.routes.resize(uavs);
  for (std::size_t u = 0; u < uavs; ++u) {
    TimedRoute& r = flight.routes[u];
    r.id = m.uav_id()[u];
    r.departure_s = m.departure_s()[u];
    r.arrived = m.arrived()[u] != 0;
    const std::uint32_t begin = m.first_step()[u], end = m.first_step()[u + 1];
    if (begin > end) throw BadMessage("first_step is not in order");
    for (std::uint32_t i = begin; i < end; ++i) {
      const Cell c{m.step_x()[i], m.step_y()[i], m.step_z()[i]};
      if (!grid.contains(c) || c.z < 0 || c.z >= layers) throw BadMessage("a step off the map");
      if (i > begin && !(m.step_time_s()[i] >= m.step_time_s()[i - 1]))
        throw BadMessage("step times go back");
      r.steps.push_back({c, m.step_time_s()[i]});
    }
  }
  return flight;
}

msg::FleetState toMsg(const std::string& run_id, const FleetUavState& s) {
  msg::FleetState m;
  m.run_id(run_id);
  m.uav(s.uav);
  m.tick(s.tick);
  m.state(s.state);
  return m;
}

FleetUavState fromMsg(const msg::FleetState& m, std::size_t uavs, std::size_t states) {
  indexIn(m.uav(), uavs, "uav");
  if (m.state() != -1) indexIn(m.state(), states, "state");
  return {m.uav(), m.tick(), m.state()};
}

msg::FleetStatesSent toMsg(const std::string& run_id, const FleetStatesSent& s) {
  msg::FleetStatesSent m;
  m.run_id(run_id);
  m.world(s.world);
  m.tick(s.tick);
  m.changed(s.changed);
  return m;
}

std::size_t uavsOfWorld(std::size_t world, std::size_t worlds, std::size_t uavs) {
  return world < uavs ? (uavs - world + worlds - 1) / worlds : 0;
}

FleetStatesSent fromMsg(const msg::FleetStatesSent& m, std::size_t worlds, std::size_t uavs) {
  indexIn(m.world(), worlds, "world");
  if (m.changed() > uavsOfWorld(static_cast<std::size_t>(m.world()), worlds, uavs))
    throw BadMessage("more states changed than the world has UAVs");
  return {m.world(), m.tick(), m.changed()};
}

msg::FleetLink toMsg(const std::string& run_id, const FleetUavLink& link) {
  msg::FleetLink m;
  m.run_id(run_id);
  m.uav(link.uav);
  m.tick(link.tick);
  m.serving_site(link.serving_site);
  m.sinr_db(link.sinr_db);
  m.share(link.share);
  m.rate_kbps(link.rate_kbps);
  m.outage(link.outage ? 1 : 0);
  m.rb_power_dbm(link.rb_power_dbm);
  return m;
}

FleetUavLink fromMsg(const msg::FleetLink& m, std::size_t uavs, std::size_t sites) {
  indexIn(m.uav(), uavs, "uav");
  indexIn(m.serving_site(), sites, "serving_site");
  if (!(m.share() >= 0.0 && m.share() <= 1.0)) throw BadMessage("share outside [0, 1]");
  if (!(m.rate_kbps() >= 0.0)) throw BadMessage("rate_kbps negative or not a number");
  if (m.outage() > 1) throw BadMessage("outage is neither 0 nor 1");
  return {m.uav(),          m.tick(),
          m.serving_site(), finite(m.sinr_db(), "sinr_db"),
          m.share(),        finite(m.rate_kbps(), "rate_kbps"),
          m.outage() == 1,  finite(m.rb_power_dbm(), "rb_power_dbm")};
}

msg::FleetSites toMsg(const std::string& run_id, const FleetSiteSample& sites) {
  msg::FleetSites m;
  m.run_id(run_id);
  m.tick(sites.tick);
  m.load(sites.load);
  m.rise_db(sites.rise_db);
  return m;
}

FleetSiteSample fromMsg(const msg::FleetSites& m, std::size_t sites) {
  requireSize(m.load().size(), sites, "load");
  requireSize(m.rise_db().size(), sites, "rise_db");
  for (double load : m.load())
    if (!(load >= 0.0 && load <= 1.0)) throw BadMessage("load outside [0, 1]");
  for (double rise : m.rise_db())
    if (!(rise >= 0.0 && std::isfinite(rise))) throw BadMessage("rise_db negative or not finite");
  return {m.tick(), m.load(), m.rise_db()};
}

}  // namespace skyroute
