#include "apps/cli_checks.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace skyroute {

CLI::Validator finiteRange(double lo, double hi) {
  char range[64];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  const std::string text = range;
  return CLI::Validator(
      [lo, hi, text](std::string& input) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(input.c_str(), &end);
        if (end == input.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number in " + text + ", got " + quotedExcerpt(input);
        return "";
      },
      "NUMBER in " + text);
}

}  // namespace skyroute
