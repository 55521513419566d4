// CLI11 validators for the numbers of the command line. CLI11's own ranges let NaN through
// (every comparison with it is false), take "-1" as 2^64 - 1 for an unsigned option and print
// "0 to 1.8e308" for PositiveNumber; these say what is expected instead (docs/input-limits.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace mrpb::cli {

// A decimal seed 0 .. 2^63 - 1 (results store seeds as SQLite's signed 64-bit integers).
CLI::Validator seedValue();
// A finite number of seconds in (0, 1e6].
CLI::Validator positiveSeconds();
// A whole number in [lo, hi].
CLI::Validator countIn(int lo, int hi);

}  // namespace mrpb::cli
