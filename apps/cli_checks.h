// Validators for numeric options that CLI11's Range lets through: NaN compares false
// with every bound, and a bound printed with std::to_string is 309 digits long.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace skyroute {

// A finite number in [lo, hi]; the message says so with short numbers.
CLI::Validator finiteRange(double lo, double hi);

}  // namespace skyroute
