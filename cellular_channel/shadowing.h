// Spatially correlated log-normal shadowing (Gudmundson 1991): a zero-mean, unit-variance
// Gaussian field per site whose correlation falls as exp(-distance / decorrelation_m),
// scaled by a sigma in dB. The field is a sum of random plane waves with wave numbers
// drawn from the spectrum of that correlation (in 2-D, p(k) ~ k (1 + k^2 d^2)^-3/2), so
// it is defined everywhere, seeded, and the same for every UAV at the same place.
//
// Parameters (`channel.parameters.shadowing`, all optional). Without a `shadowing:`
// block there is none; a `shadowing:` block turns it on unless it says `enabled: false`.
//   enabled: true (when the block is given)    decorrelation_m: 50 (m)    seed: 1
//   sigma_db: model default (dB; the TR 36.777 models use their table's sigma by height)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/scenario.h"

namespace skyroute {

class ConfigNode;

struct ShadowingSpec {
  bool enabled = false;
  double decorrelation_m = 50.0;
  std::uint64_t seed = 1;
  std::optional<double> sigma_db;  // unset: the model's own
};

// Reads `shadowing` under the model's parameters (absent: disabled).
ShadowingSpec readShadowing(const ConfigNode* parameters);

class ShadowingField {
 public:
  static constexpr int kWaves = 48;
  // The largest |at()| can be: kWaves cosines of amplitude sqrt(2 / kWaves).
  static constexpr double kMaxMagnitude = 9.797958971132712;  // sqrt(2 kWaves)

  ShadowingField() = default;
  // One field per site, from stream "shadowing/<site name>" of `spec.seed`.
  ShadowingField(const ShadowingSpec& spec, const std::vector<Site>& sites);

  bool enabled() const { return enabled_; }
  // The unit-variance field of `site` at `p` (0 when disabled).
  double at(int site, Point p) const;

 private:
  struct Wave {
    double kx, ky, phase;
  };
  bool enabled_ = false;
  std::vector<std::array<Wave, kWaves>> waves_;  // per site
};

}  // namespace skyroute
