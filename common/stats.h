// Summary statistics across seeds: mean and the half-width of a 95% confidence
// interval from Student's t distribution, as the results tables report them.
#pragma once

#include <vector>

namespace skyroute {

struct MeanInterval {
  double mean = 0.0;
  double half_width = 0.0;  // 0 for a single sample
  int count = 0;
};

MeanInterval meanInterval95(const std::vector<double>& values);

// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom.
double studentT975(int dof);

}  // namespace skyroute
