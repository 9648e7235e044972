// The shared network's instants (cellular_channel/shared_network.h) kept across the
// interference-aware planner's best responses and rounds (planner/fleet_interference.h):
// an instant is a load fixed point over some 70 UAVs, the most of what a response costs,
// and many are asked again unchanged (the others' states at a sample the same as when
// they were last solved: the rounds' pricing and the next round's responses ask much of
// what the last asked). Each sample keeps the last instant solved there with the exact
// states it was solved for, so a route changed since only misses; kept as the pricing
// reads it (PricingInstant).
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <thread>
#include <vector>

#include "cellular_channel/shared_network.h"
#include "common/timed_route.h"

namespace skyroute {

// Per sample k (k x sample_s), the last instant solved there and its states.
class SampleInstants {
 public:
  // Sample k's instant if it was solved for exactly `states`, else null.
  const PricingInstant* find(long long k, const std::vector<int>& states) const;
  // Kept until sample k is stored again (the deque moves no slot as it grows).
  const PricingInstant& store(long long k, std::vector<int> states, PricingInstant instant);

 private:
  struct Slot {
    bool solved = false;
    std::vector<int> states;
    PricingInstant instant;
  };
  std::deque<Slot> slots_;
};

// Every route's state at each sample, stateAt's (planner/fleet_network.h) at k x
// sample_s, -1 when not in the air: what the pricing asks of the others at every sample,
// kept as the routes change instead of searched in every route again.
class SampledStates {
 public:
  SampledStates(const Scenario& scenario, const std::vector<TimedRoute>& routes);
  void update(std::size_t uav, const TimedRoute& route);
  int at(std::size_t uav, long long k) const {
    const std::vector<int>& row = rows_[uav];
    return static_cast<std::size_t>(k) < row.size() ? row[static_cast<std::size_t>(k)] : -1;
  }
  // The samples until `uav` lands (at() is -1 from there on).
  long long samples(std::size_t uav) const { return static_cast<long long>(rows_[uav].size()); }
  // airborneStates' at sample k: the states of the UAVs but `skip` in the air, in order.
  std::vector<int> airborneAt(long long k, int skip) const;

 private:
  const Scenario& scenario_;
  std::vector<std::vector<int>> rows_;  // per UAV, until it lands
};

// What a fleet's pricing keeps: the routes' states, and the instants it asks for: at a
// sample where UAV u is in the air, the others' (own[u], as only u asks them); else the
// whole fleet's, the same for every UAV not in the air then.
struct FleetInstants {
  FleetInstants(const Scenario& scenario, const std::vector<TimedRoute>& routes)
      : sampled(scenario, routes), own(routes.size()) {}
  SampledStates sampled;
  SampleInstants fleet;
  std::vector<SampleInstants> own;
};

// Work on a thread of its own until it ends or is stopped: what a best response's one-core
// part (its heuristic's search and its A*) leaves the other core to do.
class OnTheOtherCore {
 public:
  using Work = std::function<void(const std::atomic<bool>& stop)>;
  explicit OnTheOtherCore(Work work);
  ~OnTheOtherCore();  // stops the work (at its next look at `stop`) and waits for it
  OnTheOtherCore(const OnTheOtherCore&) = delete;
  OnTheOtherCore& operator=(const OnTheOtherCore&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Solves, until `stop`, the instants that UAV `uav`'s response will ask where it is in the
// air (the others' states there as `sampled` has them now), into `own`: the next
// response's work done while the current one runs. A store answers only for exactly the
// states an instant was solved for, so one that a route changed meanwhile made stale is
// never found, only solved again. Neither `sampled` nor `own` may be touched by anything
// else until it returns.
void solveAhead(const NetworkMap& map, const SampledStates& sampled, SampleInstants& own,
                std::size_t uav, const std::atomic<bool>& stop);

}  // namespace skyroute
