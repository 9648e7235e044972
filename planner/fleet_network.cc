#include "planner/fleet_network.h"

#include <algorithm>
#include <cmath>

#include "common/state_moves.h"

namespace skyroute {

int stateAt(const TimedRoute& route, const Scenario& scenario, double time_s) {
  if (route.steps.empty() || time_s < route.departure_s) return -1;
  const auto state = [&](std::size_t i) { return worldState(scenario.grid, route.steps[i].cell); };
  const auto later = std::upper_bound(route.steps.begin(), route.steps.end(), time_s,
                                      [](double t, const TimedCell& c) { return t < c.time_s; });
  if (later == route.steps.begin()) return state(0);  // climbing over the take-off
  const std::size_t i = static_cast<std::size_t>(later - route.steps.begin());
  if (i == route.steps.size()) {
    if (!route.arrived) return -1;
    const Motion landing =
        landingMotion(scenario, route.steps.back().cell, route.steps.back().time_s);
    return time_s < landing.t1 ? state(i - 1) : -1;
  }
  return stateDuring({state(i - 1), state(i), route.steps[i - 1].time_s}, route.steps[i].time_s,
                     time_s);
}

int stateDuring(const MotionStep& step, double t1, double time_s) {
  if (step.from == kOnTheGround) return step.to;
  if (step.to == kLanded) return step.from;
  return time_s < 0.5 * (step.t0 + t1) ? step.from : step.to;
}

long long firstSampleAt(double time_s, double sample_s) {
  return static_cast<long long>(std::ceil(time_s / sample_s - 1e-9));
}

std::vector<int> airborneStates(const std::vector<TimedRoute>& routes, const Scenario& scenario,
                                double time_s, int skip) {
  std::vector<int> states;
  for (std::size_t u = 0; u < routes.size(); ++u) {
    if (static_cast<int>(u) == skip) continue;
    const int state = stateAt(routes[u], scenario, time_s);
    if (state >= 0) states.push_back(state);
  }
  return states;
}

namespace {

double endOf(const TimedRoute& r, const Scenario& scenario) {
  if (r.steps.empty()) return r.departure_s;
  const double last = r.steps.back().time_s;
  return r.arrived ? landingMotion(scenario, r.steps.back().cell, last).t1 : last;
}

void summarise(FleetNetworkTimeline& t, std::size_t sites) {
  t.site_mean_rise_db.assign(sites, 0.0);
  t.site_worst_rise_db.assign(sites, 0.0);
  for (const std::vector<double>& rise : t.rise_db) {
    for (std::size_t j = 0; j < sites; ++j) {
      t.site_mean_rise_db[j] += rise[j];
      t.site_worst_rise_db[j] = std::max(t.site_worst_rise_db[j], rise[j]);
    }
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < sites; ++j) {
    if (!t.rise_db.empty()) t.site_mean_rise_db[j] /= static_cast<double>(t.rise_db.size());
    sum += t.site_mean_rise_db[j];
    t.worst_rise_db = std::max(t.worst_rise_db, t.site_worst_rise_db[j]);
  }
  t.mean_rise_db = sites == 0 ? 0.0 : sum / static_cast<double>(sites);
  for (UavNetworkStats& u : t.uavs) {
    const double samples = u.airborne_s / t.sample_s;
    if (samples > 0) {
      u.mean_rate_kbps /= samples;
      u.mean_sinr_db /= samples;
    }
  }
}

}  // namespace

double flightEnd(const Scenario& scenario, const std::vector<TimedRoute>& routes) {
  double end = 0.0;
  for (const TimedRoute& r : routes) end = std::max(end, endOf(r, scenario));
  return end;
}

std::uint32_t flightSamples(double sample_s, double end_s) {
  std::uint32_t k = 0;
  while (static_cast<double>(k) * sample_s < end_s) ++k;
  return k;
}

FleetNetworkTimeline networkOver(const Scenario& scenario, const NetworkMap& map,
                                 const std::vector<TimedRoute>& routes) {
  return networkOver(map, scenario.fleet.network.sample_s, flightEnd(scenario, routes),
                     routes.size(),
                     [&](std::size_t u, double t) { return stateAt(routes[u], scenario, t); });
}

NetworkTimelineBuilder::NetworkTimelineBuilder(double sample_s, std::size_t uavs) {
  t_.sample_s = sample_s;
  t_.uavs.resize(uavs);
  for (UavNetworkStats& u : t_.uavs) u.worst_sinr_db = std::numeric_limits<double>::infinity();
}

void NetworkTimelineBuilder::add(double time_s, const std::vector<int>& who,
                                 const NetworkInstant& n) {
  for (std::size_t i = 0; i < who.size(); ++i) {
    UavNetworkStats& u = t_.uavs[static_cast<std::size_t>(who[i])];
    u.airborne_s += t_.sample_s;
    if (n.outage[i]) u.outage_s += t_.sample_s;
    u.mean_rate_kbps += n.rate_kbps[i];
    u.mean_sinr_db += n.sinr_db[i];
    u.worst_sinr_db = std::min(u.worst_sinr_db, n.sinr_db[i]);
  }
  t_.times_s.push_back(time_s);
  t_.site_load.push_back(n.site_load);
  t_.rise_db.push_back(n.rise_db);
}

FleetNetworkTimeline NetworkTimelineBuilder::finish(int sites) && {
  for (UavNetworkStats& u : t_.uavs)
    if (u.airborne_s == 0.0) u.worst_sinr_db = 0.0;
  summarise(t_, static_cast<std::size_t>(sites));
  return std::move(t_);
}

FleetNetworkTimeline networkOver(const NetworkMap& map, double sample_s, double end_s,
                                 std::size_t uavs,
                                 const std::function<int(std::size_t, double)>& stateOf) {
  NetworkTimelineBuilder builder(sample_s, uavs);
  for (std::uint32_t k = 0, samples = flightSamples(sample_s, end_s); k < samples; ++k) {
    const double time = static_cast<double>(k) * sample_s;
    std::vector<int> states, who;
    for (std::size_t u = 0; u < uavs; ++u) {
      const int state = stateOf(u, time);
      if (state < 0) continue;
      states.push_back(state);
      who.push_back(static_cast<int>(u));
    }
    builder.add(time, who, shareNetwork(map, states));
  }
  return std::move(builder).finish(map.sites);
}

}  // namespace skyroute
