#include "planner/network_instants.h"

#include <utility>

#include "planner/fleet_network.h"

namespace skyroute {

const PricingInstant* SampleInstants::find(long long k, const std::vector<int>& states) const {
  if (k < 0 || static_cast<std::size_t>(k) >= slots_.size()) return nullptr;
  const Slot& slot = slots_[static_cast<std::size_t>(k)];
  return slot.solved && slot.states == states ? &slot.instant : nullptr;
}

const PricingInstant& SampleInstants::store(long long k, std::vector<int> states,
                                            PricingInstant instant) {
  if (static_cast<std::size_t>(k) >= slots_.size()) slots_.resize(static_cast<std::size_t>(k) + 1);
  Slot& slot = slots_[static_cast<std::size_t>(k)];
  slot.solved = true;
  slot.states = std::move(states);
  slot.instant = std::move(instant);
  return slot.instant;
}

SampledStates::SampledStates(const Scenario& scenario, const std::vector<TimedRoute>& routes)
    : scenario_(scenario), rows_(routes.size()) {
  for (std::size_t u = 0; u < routes.size(); ++u) update(u, routes[u]);
}

void SampledStates::update(std::size_t uav, const TimedRoute& route) {
  const double sample_s = scenario_.fleet.network.sample_s;
  std::vector<int>& row = rows_[uav];
  row.clear();
  // Past its flight's end stateAt is -1 (at() beyond the row).
  const std::uint32_t samples = flightSamples(sample_s, flightEnd(scenario_, {route}));
  for (std::uint32_t k = 0; k < samples; ++k)
    row.push_back(stateAt(route, scenario_, static_cast<double>(k) * sample_s));
}

std::vector<int> SampledStates::airborneAt(long long k, int skip) const {
  std::vector<int> states;
  for (std::size_t u = 0; u < rows_.size(); ++u) {
    if (static_cast<int>(u) == skip) continue;
    const int state = at(u, k);
    if (state >= 0) states.push_back(state);
  }
  return states;
}

OnTheOtherCore::OnTheOtherCore(Work work)
    : thread_([this, work = std::move(work)] { work(stop_); }) {}

OnTheOtherCore::~OnTheOtherCore() {
  stop_ = true;
  thread_.join();
}

void solveAhead(const NetworkMap& map, const SampledStates& sampled, SampleInstants& own,
                std::size_t uav, const std::atomic<bool>& stop) {
  for (long long k = 0; k < sampled.samples(uav) && !stop.load(); ++k) {
    if (sampled.at(uav, k) < 0) continue;
    std::vector<int> states = sampled.airborneAt(k, static_cast<int>(uav));
    if (own.find(k, states)) continue;
    own.store(k, states, PricingInstant(shareNetwork(map, states, InstantParts::kForPricing)));
  }
}

}  // namespace skyroute
