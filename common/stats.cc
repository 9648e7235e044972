#include "common/stats.h"

#include <array>
#include <cmath>

namespace skyroute {

double studentT975(int dof) {
  // Exact to three decimals for small samples, where the normal approximation is poor.
  static constexpr std::array<double, 30> kTable = {
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 0) return 0.0;
  if (dof <= 30) return kTable[static_cast<std::size_t>(dof - 1)];
  // Cornish-Fisher expansion around the normal quantile; error < 1e-4 for dof > 30.
  const double z = 1.959963984540054;
  const double n = dof;
  return z + (z * z * z + z) / (4.0 * n) +
         (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * n * n);
}

MeanInterval meanInterval95(const std::vector<double>& values) {
  MeanInterval result;
  result.count = static_cast<int>(values.size());
  if (values.empty()) return result;
  double sum = 0.0;
  for (double v : values) sum += v;
  result.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return result;
  double squares = 0.0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  const double stddev = std::sqrt(squares / static_cast<double>(values.size() - 1));
  result.half_width =
      studentT975(result.count - 1) * stddev / std::sqrt(static_cast<double>(values.size()));
  return result;
}

}  // namespace skyroute
