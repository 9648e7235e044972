#include "fleet_learning/shared_sky.h"

#include "common/state_moves.h"

namespace skyroute {

SharedSky::SharedSky(const Scenario& s, GridWorld& world, const Mission& m, const Airspace& others,
                     const std::vector<double>& rates)
    : s_(s),
      world_(world),
      m_(m),
      others_(others),
      rates_(rates),
      wait_s_(s.grid.cellSize() / s.speed_mps) {}

Observation SharedSky::begin(std::uint64_t seed) {
  const Observation first = world_.reset(seed);
  state_ = world_.startCell();
  route_ = TimedRoute{};
  route_.id = m_.id;
  motions_.clear();
  conflicted_ = false;
  refusals_ = 0;
  const Cell start = cellOfState(s_.grid, state_);
  // Held on the ground while the climb is blocked, within the episode's time.
  double departure = m_.departure_s;
  for (int holds = 0; holds <= world_.maxSteps(); ++holds, departure += wait_s_) {
    const MotionStep climb_step{kOnTheGround, state_, departure};
    if (!others_.blocked(climb_step, takeOffMotion(s_, start, departure))) break;
    route_.cost += groundHoldCost(s_);
  }
  route_.departure_s = departure;
  const Motion climb = takeOffMotion(s_, start, departure);
  motions_.push_back(climb);
  t_ = climb.t1;
  route_.steps.push_back({start, t_});
  return first;
}

void SharedSky::hover(int state) {
  const Cell cell = cellOfState(s_.grid, state);
  const MotionStep step{state, state, t_};
  motions_.push_back(cellMotion(s_, cell, cell, t_, t_ + wait_s_));
  if (others_.blocked(step, motions_.back())) conflicted_ = true;
  t_ += wait_s_;
  route_.cost += hoverCost(s_, world_.radio(), state);
  route_.steps.push_back({cell, t_});
}

void SharedSky::land() {
  // Hovers over the destination while the descent is blocked (within the episode's time).
  const Cell goal = cellOfState(s_.grid, state_);
  for (int waits = 0; waits <= world_.maxSteps(); ++waits) {
    if (!others_.blocked({state_, kLanded, t_}, landingMotion(s_, goal, t_))) {
      motions_.push_back(landingMotion(s_, goal, t_));
      route_.arrived = true;
      return;
    }
    hover(state_);
  }
}

StepResult SharedSky::step(int action) {
  const Transition& t = world_.transition(state_, action);
  const int from = state_;
  const double t1 = t_ + world_.flightSeconds(t);
  const Motion move =
      cellMotion(s_, cellOfState(s_.grid, from), cellOfState(s_.grid, t.next), t_, t1);
  const bool blocked = !t.invalid && others_.blocked({from, t.next, t_}, move);
  StepResult result;
  if (t.invalid || blocked) {
    refusals_ += blocked ? 1 : 0;
    result = blocked ? world_.refuse() : world_.step(action);
    result.reward -= rate(from) * wait_s_;
    hover(from);
    return result;
  }
  result = world_.step(action);
  result.reward -= 0.5 * (t1 - t_) * (rate(from) + rate(t.next));
  route_.cost += -t.reward;
  motions_.push_back(move);
  state_ = t.next;
  t_ = t1;
  route_.steps.push_back({cellOfState(s_.grid, state_), t_});
  if (result.terminated) land();
  return result;
}

}  // namespace skyroute
