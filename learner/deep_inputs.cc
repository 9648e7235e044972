#include "learner/deep_inputs.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyroute {
namespace {

constexpr float kRsrpFloorDbm = -140.0f;
constexpr float kRsrqFloorDb = -19.5f;

float rsrpInput(double dbm) {
  return static_cast<float>((dbm + 100.0) / 40.0);
}
float rsrqInput(double db) {
  return static_cast<float>((db + 12.0) / 7.5);
}
float centred(int i, int n) {
  return static_cast<float>(2.0 * (i + 0.5) / n - 1.0);
}

}  // namespace

double deepRewardScale(const RewardTable& rewards) {
  const double largest = std::max({std::abs(rewards.goal), std::abs(rewards.move),
                                   std::abs(rewards.reliable_move), std::abs(rewards.invalid)});
  return largest > 0.0 ? largest : 1.0;
}

DeepInputs::DeepInputs(const Scenario& scenario, int world_states, int actions)
    : grid_(scenario.grid),
      layers_(static_cast<int>(scenario.altitudes_m.size())),
      goal_(scenario.goal),
      neighbours_(std::min(scenario.channel.neighbours, static_cast<int>(scenario.sites.size()))),
      world_states_(world_states),
      headings_(scenario.learning.state == StateEncoding::kCellHeading ? actions + 1 : 0),
      size_(positionFeatures() + 1 + 2 * neighbours_ + headings_) {}

void DeepInputs::encodePosition(Cell c, Cell goal, float* out) const {
  out[0] = centred(c.x, grid_.cols());
  out[1] = centred(c.y, grid_.rows());
  out[2] = layers_ > 1 ? static_cast<float>(2.0 * c.z / (layers_ - 1) - 1.0) : 0.0f;
  int i = 3;
  for (const double u : {0.5 * (out[0] + 1.0), 0.5 * (out[1] + 1.0)}) {
    for (int k = 0; k < kFrequencies; ++k) {
      const double angle = std::ldexp(M_PI, k) * u;
      out[i++] = static_cast<float>(std::sin(angle));
      out[i++] = static_cast<float>(std::cos(angle));
    }
  }
  const double side = std::max(grid_.cols(), grid_.rows());
  out[i++] = static_cast<float>((goal.x - c.x) / side);
  out[i++] = static_cast<float>((goal.y - c.y) / side);
}

void DeepInputs::encodeUnseenRadio(float* radio) const {
  radio[0] = -1.0f;
  for (int k = 0; k < neighbours_; ++k) {
    radio[1 + 2 * k] = rsrpInput(kRsrpFloorDbm);
    radio[2 + 2 * k] = rsrqInput(kRsrqFloorDb);
  }
}

void DeepInputs::encodeRadio(const Observation& o, float* radio) const {
  radio[0] = o.reliable ? 1.0f : -1.0f;
  for (int k = 0; k < neighbours_; ++k) {
    const bool has = k < o.link_count;
    radio[1 + 2 * k] = rsrpInput(has ? o.links[k].rsrp_dbm : kRsrpFloorDbm);
    radio[2 + 2 * k] = rsrqInput(has ? o.links[k].rsrq_db : kRsrqFloorDb);
  }
}

void DeepInputs::encode(const Observation& o, float* out) const {
  encodePosition(o.position, o.goal, out);
  float* radio = out + positionFeatures();
  encodeRadio(o, radio);
  float* heading = radio + 1 + 2 * neighbours_;
  for (int h = 0; h < headings_; ++h) heading[h] = 0.0f;
  if (headings_ > 0) heading[o.heading < 0 ? headings_ - 1 : o.heading] = 1.0f;
}

void DeepInputs::bounds(float* low, float* high) const {
  const int radio = positionFeatures() + 1;  // after the positions and the reliable flag
  for (int i = 0; i < size_; ++i) {
    const bool link = i >= radio && i < radio + 2 * neighbours_;
    const bool heading = i >= radio + 2 * neighbours_;
    low[i] = heading ? 0.0f : -1.0f;
    high[i] = link ? std::numeric_limits<float>::infinity() : 1.0f;
  }
}

void DeepInputs::remember(const Observation& o) {
  if (o.cell < 0 || o.cell >= world_states_) return;
  const int radio_size = 1 + 2 * neighbours_;
  if (seen_.empty()) {
    seen_.resize(static_cast<std::size_t>(world_states_) * radio_size);
    for (int s = 0; s < world_states_; ++s)
      encodeUnseenRadio(&seen_[static_cast<std::size_t>(s) * radio_size]);
  }
  encodeRadio(o, &seen_[static_cast<std::size_t>(o.cell) * radio_size]);
}

void DeepInputs::encodeState(int state, float* out) const {
  const int cells = grid_.cellCount();
  Cell c = grid_.cellAt(state % cells);
  c.z = state / cells;
  encodePosition(c, goal_, out);
  float* radio = out + positionFeatures();
  const int radio_size = 1 + 2 * neighbours_;
  if (seen_.empty()) {
    encodeUnseenRadio(radio);
  } else {
    const float* row = &seen_[static_cast<std::size_t>(state) * radio_size];
    std::copy(row, row + radio_size, radio);
  }
  float* heading = radio + radio_size;
  for (int h = 0; h < headings_; ++h) heading[h] = 0.0f;
  if (headings_ > 0) heading[headings_ - 1] = 1.0f;
}

}  // namespace skyroute
