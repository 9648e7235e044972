#include "cellular_channel/shadowing.h"

#include <cmath>

#include "common/rng.h"
#include "common/yaml_node.h"

namespace skyroute {

ShadowingSpec readShadowing(const ConfigNode* parameters) {
  ShadowingSpec spec;
  if (!parameters) return spec;
  const auto node = parameters->optionalChild("shadowing");
  if (!node) return spec;
  node->allowOnlyKeys({"enabled", "decorrelation_m", "seed", "sigma_db"});
  spec.enabled = node->has("enabled") ? node->child("enabled").asBool() : true;
  spec.decorrelation_m =
      node->number("decorrelation_m", spec.decorrelation_m, 0.0, 1e5, /*min_open=*/true);
  spec.seed = static_cast<std::uint64_t>(node->integer("seed", 1, 0, INT64_MAX));
  if (node->has("sigma_db")) spec.sigma_db = node->number("sigma_db", 0.0, 0.0, 30.0);
  return spec;
}

ShadowingField::ShadowingField(const ShadowingSpec& spec, const std::vector<Site>& sites)
    : enabled_(spec.enabled) {
  if (!enabled_) return;
  constexpr double kPi = 3.14159265358979323846;
  for (const Site& site : sites) {
    Rng rng(spec.seed, "shadowing/" + site.name);
    std::array<Wave, kWaves> waves{};
    for (Wave& w : waves) {
      // Inverse of F(k) = 1 - 1 / sqrt(1 + k^2 d^2), the radial spectrum's CDF.
      const double u = rng.uniform01();
      const double k = std::sqrt(1.0 / ((1.0 - u) * (1.0 - u)) - 1.0) / spec.decorrelation_m;
      const double direction = 2.0 * kPi * rng.uniform01();
      w = {k * std::cos(direction), k * std::sin(direction), 2.0 * kPi * rng.uniform01()};
    }
    waves_.push_back(waves);
  }
}

double ShadowingField::at(int site, Point p) const {
  if (!enabled_) return 0.0;
  double sum = 0.0;
  for (const Wave& w : waves_[static_cast<std::size_t>(site)]) {
    sum += std::cos(w.kx * p.x + w.ky * p.y + w.phase);
  }
  return sum * std::sqrt(2.0 / kWaves);
}

}  // namespace skyroute
