#include "checked_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

#include "mrpb/input_limits.hpp"

namespace mrpb::cli {

namespace {

// The whole text as a number of type T, or false (no sign for unsigned, no trailing text).
template <class T>
bool parseWhole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end && !text.empty();
}

}  // namespace

CLI::Validator seedValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (parseWhole(text, v) && v <= limits::kMaxSeed) return {};
        return "seed '" + text + "': expected a whole number from 0 to 2^63 - 1";
      },
      "SEED");
}

CLI::Validator positiveSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (parseWhole(text, v) && std::isfinite(v) && v > 0.0 && v <= limits::kMaxSeconds)
          return {};
        return "'" + text + "': expected a number of seconds in (0, 1e6]";
      },
      "SECONDS");
}

CLI::Validator countIn(int lo, int hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        int v = 0;
        if (parseWhole(text, v) && v >= lo && v <= hi) return {};
        return "'" + text + "': expected a whole number from " + range;
      },
      "INT in " + range);
}

}  // namespace mrpb::cli
