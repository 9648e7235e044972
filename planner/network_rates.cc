#include "planner/network_rates.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

#include "common/parallel.h"

namespace skyroute {

double ratePerSecond(const FleetInterferenceSpec& prices, const AddedUav& added) {
  return -prices.outage_per_s * (added.outage ? 1.0 : 0.0) - prices.rise_per_db_s * added.rise_db;
}

RatesBeside::RatesBeside(const NetworkMap& map, const PricingInstant& instant,
                         const FleetInterferenceSpec& prices)
    : prices_(prices),
      free_(prices.outage_per_s == 0.0 && prices.rise_per_db_s == 0.0),
      beside_(map, instant),
      rate_(static_cast<std::size_t>(map.states), 0.0),
      known_(new std::atomic<unsigned char>[rate_.size()]) {
  for (std::size_t at = 0; at < rate_.size(); ++at) known_[at] = free_ ? kKnown : kUnknown;
}

double RatesBeside::operator()(int state) const {
  std::atomic<unsigned char>& known = known_[static_cast<std::size_t>(state)];
  unsigned char seen = known.load(std::memory_order_acquire);
  if (seen == kUnknown && known.compare_exchange_strong(seen, kPricing)) return price(state);
  while (known.load(std::memory_order_acquire) != kKnown) std::this_thread::yield();
  return rate_[static_cast<std::size_t>(state)];
}

void RatesBeside::priceAhead(const std::vector<int>& order, const std::atomic<bool>& stop) const {
  for (const int state : order) {
    if (stop.load(std::memory_order_relaxed)) return;
    unsigned char unknown = kUnknown;
    if (known_[static_cast<std::size_t>(state)].compare_exchange_strong(unknown, kPricing))
      price(state);
  }
}

std::vector<double> RatesBeside::all() const {
  if (free_) return rate_;
  std::vector<double> rates(rate_.size());
  parallelBlocks(static_cast<int>(rates.size()), [&](int begin, int end) {
    for (int state = begin; state < end; ++state)
      rates[static_cast<std::size_t>(state)] = ratePerSecond(prices_, beside_.at(state));
  });
  return rates;
}

double RatesBeside::price(int state) const {
  const std::size_t at = static_cast<std::size_t>(state);
  rate_[at] = ratePerSecond(prices_, beside_.at(state));
  known_[at].store(kKnown, std::memory_order_release);
  return rate_[at];
}

std::vector<int> wayOrder(const Scenario& scenario, const Mission& m, int states) {
  const Grid& grid = scenario.grid;
  const auto away = [&](int state) {
    const Cell c = grid.cellAt(state % grid.cellCount());
    return std::hypot(c.x - m.start.x, c.y - m.start.y) +
           std::hypot(c.x - m.goal.x, c.y - m.goal.y);
  };
  std::vector<std::pair<double, int>> keyed(static_cast<std::size_t>(states));
  for (int state = 0; state < states; ++state)
    keyed[static_cast<std::size_t>(state)] = {away(state), state};
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order;
  order.reserve(keyed.size());
  for (const auto& [key, state] : keyed) order.push_back(state);
  return order;
}

}  // namespace skyroute
