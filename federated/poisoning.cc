#include "federated/poisoning.h"

#include <cmath>
#include <cstring>

#include "common/error.h"
#include "common/little_endian.h"
#include "federated/model_update.h"

namespace skyroute {

Poison poisonNamed(const std::string& name) {
  if (name == "garbage") return Poison::kGarbage;
  if (name == "not_finite") return Poison::kNotFinite;
  if (name == "wrong_shape") return Poison::kWrongShape;
  throw UsageError("--poison '" + name + "': garbage, not_finite or wrong_shape");
}

void poisonUpdate(std::string& update, Poison poison, Rng& rng, double scale) {
  // The header's pairs field (model_update.h): what the honest table holds.
  const auto pairs = static_cast<std::uint32_t>(
      readLittleEndian(reinterpret_cast<const std::uint8_t*>(update.data()) + 24, 4));
  ModelUpdate lie = decodeUpdate(update, pairs);
  switch (poison) {
    case Poison::kGarbage:
      lie.network = false;  // values that are not floats, as a table's
      lie.changed_only = false;
      lie.index.clear();
      lie.values.resize(pairs);
      for (double& v : lie.values) v = scale * (2.0 * rng.uniform01() - 1.0);
      lie.visits.assign(pairs, 1000000);
      lie.steps = 1000000000;
      break;
    case Poison::kNotFinite:
      if (!lie.values.empty()) lie.values.front() = std::nan("");
      break;
    case Poison::kWrongShape:
      lie.network = false;
      lie.pairs = pairs - 1;
      lie.changed_only = false;
      lie.index.clear();
      lie.values.resize(lie.pairs);
      lie.visits.resize(lie.pairs);
      break;
  }
  update = encodeUpdate(lie);
}

}  // namespace skyroute
