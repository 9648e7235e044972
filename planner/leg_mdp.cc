#include "planner/leg_mdp.h"

#include <stdexcept>

namespace skyroute {

LegMdp::LegMdp(const GridWorld& world)
    : actions_(world.actionCount()), max_steps_(world.maxSteps()) {
  const MobilityLegs& legs = world.radio().legs;
  if (legs.empty()) throw std::invalid_argument("LegMdp: the radio map has no mobility legs");
  state_ = legs.state;
  goal_.resize(state_.size());
  table_.resize(state_.size() * static_cast<std::size_t>(actions_));
  for (int e = 0; e < legs.entryCount(); ++e) {
    const int state = state_[static_cast<std::size_t>(e)];
    goal_[static_cast<std::size_t>(e)] = world.isGoal(state) ? 1 : 0;
    for (int a = 0; a < actions_; ++a) {
      Transition& t = table_[legs.leg(e, a)];
      t = world.transition(state, a);
      t.next = legs.next[legs.leg(e, a)];
      t.reward = t.reward + legs.reward(world.rewards(), e, a);
    }
  }
}

}  // namespace skyroute
