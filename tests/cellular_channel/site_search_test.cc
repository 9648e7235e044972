// The radio map and the coverage field ask only the sites that can matter (site_search.h).
// Against the computation over every site, written out here as it was before the index:
// the same serving site, neighbours, links and reliable cells bit for bit on every shipped
// scenario and on random maps under every model; with exact_within_m, RSRQ and SINR
// within the bound the search states, and that bound not zero.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>
#include <string>

#include <gtest/gtest.h>

#include "cellular_channel/channel_model.h"
#include "cellular_channel/coverage_sampler.h"
#include "cellular_channel/handover.h"
#include "cellular_channel/interference.h"
#include "common/disc_index.h"
#include "common/error.h"
#include "common/rng.h"

namespace skyroute {
namespace {

RadioMap everySiteLayer(const Scenario& scenario, const ChannelModel& model);

// Every site from every cell, nearest-first neighbours by a stable sort over all; one
// layer after the other.
RadioMap everySiteRadioMap(const Scenario& scenario, const ChannelModel& model) {
  RadioMap map;
  for (std::size_t layer = 0; layer < scenario.altitudes_m.size(); ++layer) {
    Scenario at = scenario;
    at.altitude_m = scenario.altitudes_m[layer];
    RadioMap one = everySiteLayer(at, model);
    if (layer == 0) {
      map = one;
      continue;
    }
    ++map.layers;
    map.links.insert(map.links.end(), one.links.begin(), one.links.end());
    map.serving_site.insert(map.serving_site.end(), one.serving_site.begin(),
                            one.serving_site.end());
    map.reliable.insert(map.reliable.end(), one.reliable.begin(), one.reliable.end());
  }
  return map;
}

RadioMap everySiteLayer(const Scenario& scenario, const ChannelModel& model) {
  RadioMap map;
  map.grid = scenario.grid;
  map.neighbours = std::min(scenario.channel.neighbours, static_cast<int>(scenario.sites.size()));
  map.reliable_zone =
      model.reliableZone(scenario.sites, scenario.altitude_m, scenario.channel.reliable_zone);
  std::vector<LinkMeasurement> all;
  std::vector<double> rsrp;
  for (int cell = 0; cell < scenario.grid.cellCount(); ++cell) {
    const Point centre = scenario.grid.center(scenario.grid.cellAt(cell));
    linksAt(scenario, model, centre, all, rsrp);
    map.serving_site.push_back(strongestSite(rsrp));
    std::vector<int> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return all[static_cast<std::size_t>(a)].distance_m <
             all[static_cast<std::size_t>(b)].distance_m;
    });
    for (int k = 0; k < map.neighbours; ++k)
      map.links.push_back(all[static_cast<std::size_t>(order[k])]);
    map.reliable.push_back(insideAnyDisc(centre, map.reliable_zone) ? 1 : 0);
  }
  return map;
}

void expectSameMap(const RadioMap& expected, const RadioMap& actual, const std::string& what) {
  ASSERT_EQ(expected.links.size(), actual.links.size()) << what;
  EXPECT_EQ(expected.serving_site, actual.serving_site) << what;
  EXPECT_EQ(expected.reliable, actual.reliable) << what;
  int differing = 0;
  for (std::size_t i = 0; i < expected.links.size(); ++i) {
    const LinkMeasurement &e = expected.links[i], &a = actual.links[i];
    differing += e.site != a.site || e.rsrp_dbm != a.rsrp_dbm || e.rsrq_db != a.rsrq_db ||
                 e.distance_m != a.distance_m || e.known != a.known;
  }
  EXPECT_EQ(differing, 0) << what;
  EXPECT_EQ(actual.interference_error_db, 0.0) << what;
}

TEST(SiteSearch, EveryShippedScenarioGivesTheRadioMapOfEverySite) {
  int compared = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SKYROUTE_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    Scenario s;
    std::unique_ptr<ChannelModel> model;
    try {
      s = loadScenario(entry.path().string());
      model = makeChannelModel(s);
    } catch (const InputError&) {
      continue;  // a model whose data this machine lacks (measured_map)
    }
    expectSameMap(everySiteRadioMap(s, *model), buildRadioMap(s, *model), entry.path().string());
    ++compared;
  }
  EXPECT_GE(compared, 9);
}

// A random map: sites anywhere on it and up to a kilometre beyond, of mixed power,
// carrier and mast height, so that the nearest site is often not the strongest.
std::string randomScenario(Rng& rng, const std::string& model, bool shadowing) {
  const int cells = 8 + static_cast<int>(rng.uniform01() * 25);
  const double cell_m = std::round(50.0 + rng.uniform01() * 150.0), side = cells * cell_m;
  std::string yaml = "name: random\narea: {width_m: " + std::to_string(side) +
                     ", height_m: " + std::to_string(side) +
                     ", cell_size_m: " + std::to_string(cell_m) + "}\nsites:\n";
  const int sites = 1 + static_cast<int>(rng.uniform01() * 60);
  for (int i = 0; i < sites; ++i) {
    yaml += "  - {x_m: " + std::to_string(rng.uniform01() * (side + 2000.0) - 1000.0) +
            ", y_m: " + std::to_string(rng.uniform01() * (side + 2000.0) - 1000.0) +
            ", tx_power_dbm: " + std::to_string(30.0 + rng.uniform01() * 20.0) +
            ", frequency_mhz: " + (rng.uniform01() < 0.5 ? "800" : "2600") +
            ", antenna_height_m: " + std::to_string(10.0 + rng.uniform01() * 40.0) + "}\n";
  }
  yaml += "start: [0, 0]\ngoal: [" + std::to_string(cells - 1) + ", " + std::to_string(cells - 1) +
          "]\nflight: {altitude_m: " + std::to_string(20.0 + rng.uniform01() * 100.0) +
          "}\nchannel:\n  model: " + model +
          "\n  neighbours: " + std::to_string(1 + static_cast<int>(rng.uniform01() * 5)) + "\n";
  if (shadowing)
    yaml += "  parameters: {shadowing: {enabled: true, decorrelation_m: 80, seed: 3}}\n";
  return yaml;
}

TEST(SiteSearch, RandomMapsUnderEveryBoundedModelGiveTheRadioMapOfEverySite) {
  Rng rng(2026, "site_search_test");
  for (const std::string model : {"empirical", "empirical_disc", "empirical_fit", "ideal_disc",
                                  "tr36777_rma_av", "tr36777_uma_av", "tr36777_umi_av"}) {
    for (int map = 0; map < 12; ++map) {
      const bool shadowing =
          map % 2 == 1 && (model == "empirical_fit" || model.rfind("tr", 0) == 0);
      const Scenario s = parseScenario(randomScenario(rng, model, shadowing), "random.yaml");
      const auto channel = makeChannelModel(s);
      expectSameMap(everySiteRadioMap(s, *channel), buildRadioMap(s, *channel),
                    model + " map " + std::to_string(map));
    }
  }
}

// A hexagonal layout of sites 1.2 km apart over a 12 km map, summed exactly within 3 km.
Scenario hexagonalWithCutoff(const std::string& model) {
  std::string yaml =
      "name: hex\narea: {width_m: 12000, height_m: 12000, cell_size_m: 400}\nsites:\n";
  for (int row = 0; row * 1039.2 <= 12000.0; ++row) {
    for (double x = (row % 2) * 600.0; x <= 12000.0; x += 1200.0) {
      yaml += "  - {x_m: " + std::to_string(x) + ", y_m: " + std::to_string(row * 1039.2) + "}\n";
    }
  }
  yaml += "start: [0, 0]\ngoal: [29, 29]\nchannel:\n  model: " + model +
          "\n  interference: {exact_within_m: 3000}\n";
  return parseScenario(yaml, "hex.yaml");
}

TEST(SiteSearch, FarSitesInAggregateMoveRsrqByLessThanTheStatedBound) {
  for (const std::string model : {"tr36777_uma_av", "tr36777_rma_av"}) {
    const Scenario s = hexagonalWithCutoff(model);
    const auto channel = makeChannelModel(s);
    const RadioMap every = everySiteRadioMap(s, *channel), map = buildRadioMap(s, *channel);
    EXPECT_EQ(every.serving_site, map.serving_site) << model;
    EXPECT_GT(map.interference_error_db, 0.0) << model;
    EXPECT_LT(map.interference_error_db, 3.0) << model;
    double worst = 0.0;
    for (std::size_t i = 0; i < map.links.size(); ++i) {
      ASSERT_EQ(every.links[i].site, map.links[i].site);
      EXPECT_EQ(every.links[i].rsrp_dbm, map.links[i].rsrp_dbm);
      worst = std::max(worst, std::abs(every.links[i].rsrq_db - map.links[i].rsrq_db));
    }
    EXPECT_LE(worst, map.interference_error_db) << model;
    EXPECT_GT(worst, 0.0) << model << ": the aggregate was not used";
    std::printf("%s: RSRQ moved by at most %.4f dB, bound %.4f dB\n", model.c_str(), worst,
                map.interference_error_db);
  }
}

TEST(SiteSearch, FarSitesInAggregateMoveSinrByLessThanTheStatedBound) {
  for (const std::string model : {"empirical", "ideal_disc", "tr36777_uma_av"}) {
    const Scenario s = hexagonalWithCutoff(model);
    const auto channel = makeChannelModel(s);
    const CoverageField field = sampleCoverage(s, *channel, 200.0);
    EXPECT_GT(field.interference_error_db, 0.0) << model;
    std::vector<LinkMeasurement> links;
    std::vector<double> rsrp;
    double worst = 0.0;
    for (int row = 0; row < field.rows; ++row) {
      for (int col = 0; col < field.cols; ++col) {
        linksAt(s, *channel, field.at(col, row), links, rsrp);
        const int serving = strongestSite(rsrp);
        const std::size_t i = field.index(col, row);
        EXPECT_EQ(field.rsrp[i], static_cast<float>(rsrp[static_cast<std::size_t>(serving)]));
        const double sinr = sinrDb(rsrp, serving, s.channel.interference);
        // The field holds floats: a millionth of the value on top of the bound.
        worst = std::max(worst, std::abs(field.sinr[i] - sinr) - 1e-6 * std::abs(sinr));
      }
    }
    EXPECT_LE(worst, field.interference_error_db) << model;
    std::printf("%s: SINR moved by at most %.4f dB, bound %.4f dB\n", model.c_str(), worst,
                field.interference_error_db);
  }
}

// The flight of handover.h with every site asked at every instant: the measured cells
// are the serving and strongest ones and the measured_cells nearest, as there.
class EverySiteView : public RadioView {
 public:
  EverySiteView(const Scenario& s, const ChannelModel& model, std::vector<Point> route)
      : s_(s), model_(model), route_(std::move(route)) {}
  void measure(double t, int serving, std::vector<CellSample>& out) override {
    at(t);
    std::vector<int> order(links_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return links_[static_cast<std::size_t>(a)].distance_m <
             links_[static_cast<std::size_t>(b)].distance_m;
    });
    std::vector<char> measured(links_.size(), 0);
    for (std::size_t k = 0; k < order.size() && k < 8; ++k)
      measured[static_cast<std::size_t>(order[k])] = 1;
    measured[static_cast<std::size_t>(strongestSite(rsrp_))] = 1;
    if (serving >= 0) measured[static_cast<std::size_t>(serving)] = 1;
    out.clear();
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (measured[i]) out.push_back({static_cast<int>(i), links_[i].rsrp_dbm, links_[i].rsrq_db});
  }
  double sinrDb(double t, int site) override {
    at(t);
    return skyroute::sinrDb(rsrp_, site, s_.channel.interference);
  }
  int strongest(double t) override { return at(t), strongestSite(rsrp_); }
  double altitudeM(double) override { return s_.altitude_m; }
  double flownM(double t) override { return std::min(t * s_.speed_mps, length()); }
  double length() const {
    double m = 0.0;
    for (std::size_t i = 1; i < route_.size(); ++i) m += distance(route_[i - 1], route_[i]);
    return m;
  }

 private:
  void at(double t) {
    double left = flownM(t);
    Point p = route_.back();
    for (std::size_t i = 1; i < route_.size(); ++i) {
      const double leg = distance(route_[i - 1], route_[i]);
      if (left < leg) {
        const double f = left / leg;
        p = {route_[i - 1].x + (route_[i].x - route_[i - 1].x) * f,
             route_[i - 1].y + (route_[i].y - route_[i - 1].y) * f};
        break;
      }
      left -= leg;
    }
    linksAt(s_, model_, p, links_, rsrp_);
  }
  const Scenario& s_;
  const ChannelModel& model_;
  std::vector<Point> route_;
  std::vector<LinkMeasurement> links_;
  std::vector<double> rsrp_;
};

TEST(SiteSearch, MobilityAlongRandomRoutesIsThatOfEverySite) {
  Rng rng(11, "handover_search_test");
  int total = 0;
  for (const std::string model : {"empirical", "empirical_fit", "ideal_disc", "tr36777_uma_av"}) {
    for (int map = 0; map < 4; ++map) {
      const bool shadowing = map % 2 == 1 && model != "empirical" && model != "ideal_disc";
      Scenario s = parseScenario(randomScenario(rng, model, shadowing), "random.yaml");
      s.channel.mobility.link_step_m = 0.0;  // every frame's point, as EverySiteView
      const auto channel = makeChannelModel(s);
      const double side = s.grid.cols() * s.grid.cellSize();
      std::vector<Point> route;
      for (int v = 0; v < 3; ++v) route.push_back({rng.uniform01() * side, rng.uniform01() * side});
      EverySiteView every(s, *channel, route);
      const MobilityTrace expected =
          flyMobility(every, every.length() / s.speed_mps, s.channel.mobility);
      const MobilityTrace searched = flyAlong(s, *channel, route);
      ASSERT_EQ(searched.events.size(), expected.events.size()) << model << map;
      for (std::size_t i = 0; i < expected.events.size(); ++i) {
        EXPECT_EQ(searched.events[i].kind, expected.events[i].kind) << model << map << " " << i;
        EXPECT_EQ(searched.events[i].time_s, expected.events[i].time_s) << model << map;
        EXPECT_EQ(searched.events[i].to, expected.events[i].to) << model << map;
      }
      EXPECT_EQ(searched.serving, expected.serving) << model << map;
      total += expected.metrics.handovers;
    }
  }
  EXPECT_GT(total, 0);  // the routes do hand over
}

TEST(DiscIndex, AnswersAsTheDiscsDoOneByOne) {
  Rng rng(7, "disc_index_test");
  std::vector<Disc> discs;
  for (int i = 0; i < 300; ++i) {
    discs.push_back(
        {{rng.uniform01() * 5000.0, rng.uniform01() * 5000.0}, rng.uniform01() * 400.0});
  }
  const DiscIndex index(discs, 100.0, {0.0, 0.0}, {5000.0, 5000.0});
  for (int q = 0; q < 5000; ++q) {
    const Point a{rng.uniform01() * 5200.0 - 100.0, rng.uniform01() * 5200.0 - 100.0};
    const Point b{a.x + rng.uniform01() * 600.0 - 300.0, a.y + rng.uniform01() * 600.0 - 300.0};
    ASSERT_EQ(index.inside(a), insideAnyDisc(a, discs));
    ASSERT_EQ(index.lengthInside(a, b), lengthInsideDiscs(a, b, discs));
  }
}

}  // namespace
}  // namespace skyroute
