// What the interference-aware planner (planner/fleet_interference.h) charges a second in
// the air at each state: a UAV added there beside an instant of the others' network
// (cellular_channel/shared_network.h's AddedUavs), at fleet.interference's prices,
//
//   rate = -outage_per_s [in outage] - rise_per_db_s rise_dB   (>= 0: both prices <= 0),
//
// each state's computed when first asked, by whichever thread asks first (the search, or
// ahead of it the core the search leaves idle: the same value either way), or every
// state's at once on every core (the same bits).
#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "cellular_channel/shared_network.h"
#include "common/scenario.h"

namespace skyroute {

double ratePerSecond(const FleetInterferenceSpec& prices, const AddedUav& added);

class RatesBeside {
 public:
  RatesBeside(const NetworkMap& map, const PricingInstant& instant,
              const FleetInterferenceSpec& prices);
  double operator()(int state) const;
  // Those of `order` not asked yet, in that order, until `stop`.
  void priceAhead(const std::vector<int>& order, const std::atomic<bool>& stop) const;
  std::vector<double> all() const;

 private:
  enum : unsigned char { kUnknown, kPricing, kKnown };
  double price(int state) const;
  const FleetInterferenceSpec& prices_;
  const bool free_;
  const AddedUavs beside_;
  mutable std::vector<double> rate_;
  std::unique_ptr<std::atomic<unsigned char>[]> known_;
};

// A mission's states by how far out of its way they lie (the distances from the take-off
// and to the destination summed, in cells; ties in state order), nearest first: about
// the order in which its priced values' search (planner/priced_values.h) reaches them.
std::vector<int> wayOrder(const Scenario& scenario, const Mission& m, int states);

}  // namespace skyroute
