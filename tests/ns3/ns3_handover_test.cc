// The UE state machine (cellular_channel/mobility.h) against ns-3 3.37's LTE model on
// the same flights past the same sites, the path loss the scenario's model gives
// through tests/ns3/ns3_lte_flight.h: the serving cells in the same order, each
// handover within one measurement period plus the time-to-trigger of ns-3's, the same
// number of radio link failures. Routes: from each site to its nearest neighbour (100 m
// aside), on scenarios/paper.yaml, scenarios/tower_list.yaml and
// scenarios/tr36777_uma_av.yaml, the first that hand over or fail; ns-3 and ours both see
// the 6 sites nearest the route's middle. Interference at full load on both sides (ns-3's
// control channel, which its radio link monitoring measures, is always sent). Skipped,
// saying why, where ns-3 is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#ifdef SKYROUTE_HAVE_NS3
#include "cellular_channel/handover.h"
#include "tests/ns3/ns3_lte_flight.h"
#endif

namespace skyroute {
namespace {

#ifdef SKYROUTE_HAVE_NS3

// A scenario with only the `count` sites nearest `p`, and what both sides need.
Scenario nearestSites(const Scenario& full, Point p, std::size_t count) {
  Scenario s = full;
  std::stable_sort(s.sites.begin(), s.sites.end(), [&](const Site& a, const Site& b) {
    return distance(a.position, p) < distance(b.position, p);
  });
  if (s.sites.size() > count) s.sites.resize(count);
  s.channel.interference.load = 1.0;
  s.channel.interference.exact_within_m.reset();
  s.channel.mobility.measured_cells = 64;  // ns-3's UE measures every cell it hears
  return s;
}

struct Route {
  std::string name;
  Scenario scenario;
  std::vector<Point> points;
};

std::vector<Route> routesOf(const std::string& file, std::size_t wanted) {
  const Scenario full = loadScenario(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios/" + file);
  std::vector<Route> routes;
  for (std::size_t i = 0; i < full.sites.size() && routes.size() < wanted; ++i) {
    const Point a = full.sites[i].position;
    std::size_t nearest = i;
    for (std::size_t j = 0; j < full.sites.size(); ++j) {
      if (j != i && (nearest == i || distance(full.sites[j].position, a) <
                                         distance(full.sites[nearest].position, a)))
        nearest = j;
    }
    const Point b = full.sites[nearest].position;
    const double length = distance(a, b);
    if (nearest == i || length > 2500.0) continue;
    const Point from{a.x + 100.0 * (a.x - b.x) / length, a.y + 100.0 * (a.y - b.y) / length};
    const Point to{b.x - 100.0 * (a.x - b.x) / length, b.y - 100.0 * (a.y - b.y) / length};
    Route r{file + " " + full.sites[i].name + " to " + full.sites[nearest].name,
            nearestSites(full, {(from.x + to.x) / 2, (from.y + to.y) / 2}, 6),
            {from, to}};
    const auto model = makeChannelModel(r.scenario);
    const MobilityTrace ours = flyAlong(r.scenario, *model, r.points);
    if (ours.events.empty()) continue;
    routes.push_back(std::move(r));
  }
  return routes;
}

TEST(Ns3Handover, ServingCellsHandoverTimesAndLinkFailuresAgree) {
  std::vector<Route> routes = routesOf("paper.yaml", 8);
  for (auto* more : {"tower_list.yaml", "tr36777_uma_av.yaml"}) {
    for (Route& r : routesOf(more, 6)) routes.push_back(std::move(r));
  }
  const double tolerance_s = 0.2 + 0.256;  // a measurement period and ns-3's TTT
  int agreeing = 0;
  double flown_s = 0.0, wall_s = 0.0;
  for (const Route& r : routes) {
    const auto model = makeChannelModel(r.scenario);
    const MobilityTrace ours = flyAlong(r.scenario, *model, r.points);
    const auto started = std::chrono::steady_clock::now();
    const Ns3Flight theirs = flyInNs3(r.scenario, *model, r.points, 0.5);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    flown_s += ours.metrics.flown_m / r.scenario.speed_mps;
    // The serving cells in order, with the time each began.
    std::vector<std::pair<double, int>> our_cells{
        {0.0, ours.serving.empty() ? -1 : ours.serving[0]}};
    for (const MobilityEvent& e : ours.events)
      if (e.to >= 0) our_cells.push_back({e.time_s, e.to});
    std::vector<std::pair<double, int>> their_cells;
    for (const auto& c : theirs.connections) their_cells.push_back({c.time_s, c.site});
    for (const auto& c : theirs.handovers) their_cells.push_back({c.time_s, c.site});
    std::sort(their_cells.begin(), their_cells.end());
    std::string ours_text, theirs_text;
    for (const auto& [t, site] : our_cells)
      ours_text += " " + std::to_string(site) + "@" + std::to_string(t).substr(0, 6);
    for (const auto& [t, site] : their_cells)
      theirs_text += " " + std::to_string(site) + "@" + std::to_string(t).substr(0, 6);
    bool same = our_cells.size() == their_cells.size() &&
                static_cast<std::size_t>(ours.metrics.radio_link_failures) ==
                    theirs.radio_link_failures_s.size();
    for (std::size_t k = 0; same && k < our_cells.size(); ++k) {
      same = our_cells[k].second == their_cells[k].second &&
             (k == 0 || std::fabs(our_cells[k].first - their_cells[k].first) <= tolerance_s);
    }
    agreeing += same ? 1 : 0;
    std::printf("%s %s: ours%s | ns-3%s | RLF %d vs %zu\n", same ? "SAME" : "DIFF", r.name.c_str(),
                ours_text.c_str(), theirs_text.c_str(), ours.metrics.radio_link_failures,
                theirs.radio_link_failures_s.size());
  }
  std::printf("%d of %zu routes agree; ns-3 took %.1f s for %.1f s of flight\n", agreeing,
              routes.size(), wall_s, flown_s);
  EXPECT_GE(routes.size(), 20u);
  EXPECT_EQ(agreeing, static_cast<int>(routes.size()));
}

#else

TEST(Ns3Handover, ServingCellsHandoverTimesAndLinkFailuresAgree) {
  GTEST_SKIP() << "ns-3 is not installed (Debian's libns3-dev; scripts/install-deps.sh "
                  "installs it): nothing to compare with";
}

#endif

}  // namespace
}  // namespace skyroute
