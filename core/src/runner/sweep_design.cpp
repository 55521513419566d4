#include "mrpb/sweep_design.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

constexpr std::size_t kMaxConfigs = 100000;

// One swept parameter: a list of levels, or (random and LHS only) an interval.
struct Axis {
  std::string key;
  const ParamInfo* info = nullptr;
  std::vector<std::string> levels;  // empty: the interval [lo, hi]
  double lo = 0.0, hi = 0.0;
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

// Checks a value as `--param` would; the message names the option and the planner's complaint.
void check(const PlannerInfo& planner, const std::string& option, const std::string& key,
           const std::string& value) {
  std::string storage;
  try {
    parseParamValue(planner, key, value, storage);
  } catch (const Error& e) {
    throw Error(option + " " + key + ": " + e.what());
  }
}

const ParamInfo& declared(const PlannerInfo& planner, const std::string& option,
                          const std::string& key) {
  const ParamInfo* p = planner.findParam(key);
  if (p == nullptr) {
    check(planner, option, key, "");  // throws the loader's "did you mean" message
    throw Error(option + " " + key + ": no such parameter");
  }
  return *p;
}

double number(const std::string& option, const std::string& key, const std::string& text) {
  double v = 0.0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw Error(option + " " + key + ": '" + text + "' is not a number");
  return v;
}

// Digits after the decimal point, or -1 when the text has an exponent.
int decimals(const std::string& text) {
  if (text.find_first_of("eE") != std::string::npos) return -1;
  auto dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

std::string formatFixed(double v, int digits) {
  char buf[64];
  if (digits < 0) {
    auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, end);
  }
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// A drawn real: six significant digits keep configurations readable; it stays in [lo, hi].
std::string formatDrawn(double v, double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  const double rounded = std::strtod(buf, nullptr);
  if (rounded < lo || rounded > hi) return formatFixed(std::clamp(v, lo, hi), -1);
  return buf;
}

std::vector<std::string> allChoices(const ParamInfo& p) {
  if (p.kind == MRPB_PARAM_BOOL) return {"false", "true"};
  return p.choices;
}

bool discrete(const ParamInfo& p) {
  return p.kind == MRPB_PARAM_BOOL || p.kind == MRPB_PARAM_CHOICE;
}

Axis gridAxis(const PlannerInfo& planner, const std::string& text) {
  const std::string option = "--grid '" + text + "':";
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--grid '" + text + "': expected key=v1,v2,...");
  Axis a{text.substr(0, eq), nullptr, split(text.substr(eq + 1), ','), 0.0, 0.0};
  a.info = &declared(planner, option, a.key);
  if (a.levels.empty()) throw Error(option + " " + a.key + ": no values");
  for (const auto& v : a.levels) check(planner, option, a.key, v);
  return a;
}

// lo, lo + step, ... up to hi (with a little slack for the rounding of the steps).
std::vector<std::string> steppedLevels(const std::string& option, const std::string& key,
                                       const std::vector<std::string>& parts) {
  const double lo = number(option, key, parts[0]), hi = number(option, key, parts[1]);
  const double step = number(option, key, parts[2]);
  if (!(step > 0.0)) throw Error(option + " " + key + ": the step must be positive");
  int digits = 0;
  for (const auto& p : parts) digits = decimals(p) < 0 ? -1 : std::max(digits, decimals(p));
  const double n = std::floor((hi - lo) / step + 1e-9) + 1.0;
  if (n > static_cast<double>(kMaxConfigs)) throw Error(option + " " + key + ": too many steps");
  std::vector<std::string> levels;
  for (int i = 0; i < static_cast<int>(n); ++i)
    levels.push_back(formatFixed(lo + i * step, digits));
  return levels;
}

Axis rangeAxis(const PlannerInfo& planner, const std::string& text, bool sampled) {
  const std::string option = "--range '" + text + "':";
  auto eq = text.find('=');
  Axis a{text.substr(0, eq), nullptr, {}, 0.0, 0.0};
  if (a.key.empty()) throw Error("--range '" + text + "': expected key=lo:hi:step");
  a.info = &declared(planner, option, a.key);
  if (eq == std::string::npos) {  // the whole declared domain
    if (discrete(*a.info)) {
      a.levels = allChoices(*a.info);
    } else if (!sampled) {
      throw Error(option + " " + a.key +
                  ": a grid needs lo:hi:step (only --random/--lhs draw without a step)");
    } else {
      a.lo = a.info->min_value;
      a.hi = a.info->max_value;
    }
    return a;
  }
  if (discrete(*a.info))
    throw Error(option + " " + a.key +
                " takes no range: give its values with --grid or name it alone");
  const auto parts = split(text.substr(eq + 1), ':');
  if (parts.size() != 2 && parts.size() != 3)
    throw Error(option + " " + a.key + ": expected lo:hi or lo:hi:step");
  for (std::size_t i = 0; i < 2; ++i) check(planner, option, a.key, parts[i]);
  a.lo = number(option, a.key, parts[0]);
  a.hi = number(option, a.key, parts[1]);
  if (a.lo > a.hi)
    throw Error(option + " " + a.key + ": lo " + parts[0] + " is above hi " + parts[1]);
  if (parts.size() == 3) {
    a.levels = steppedLevels(option, a.key, parts);
    for (const auto& v : a.levels) check(planner, option, a.key, v);
  } else if (!sampled) {
    throw Error(option + " " + a.key +
                ": a grid needs lo:hi:step (only --random/--lhs draw without a step)");
  }
  return a;
}

// The value of axis `a` at u in [0, 1): the level or stratum u falls in.
std::string valueAt(const Axis& a, double u) {
  if (!a.levels.empty()) {
    const auto n = a.levels.size();
    return a.levels[std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1)];
  }
  if (a.info->kind == MRPB_PARAM_INT) {
    const double span = a.hi - a.lo;
    return formatFixed(a.lo + std::min(std::floor(u * (span + 1.0)), span), 0);
  }
  return formatDrawn(a.lo + u * (a.hi - a.lo), a.lo, a.hi);
}

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// u[point][axis]: independent uniforms, or a Latin hypercube (each axis's N strata hit once).
std::vector<std::vector<double>> samplePoints(std::size_t n, std::size_t axes, bool lhs,
                                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> u(n, std::vector<double>(axes));
  for (std::size_t d = 0; d < axes; ++d) {
    std::vector<std::size_t> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    for (std::size_t i = n; lhs && i > 1; --i) std::swap(strata[i - 1], strata[rng() % i]);
    for (std::size_t i = 0; i < n; ++i)
      u[i][d] =
          lhs ? (static_cast<double>(strata[i]) + unit(rng)) / static_cast<double>(n) : unit(rng);
  }
  return u;
}

std::vector<std::vector<std::string>> gridPoints(const std::vector<Axis>& axes) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const Axis& a : axes) {
    if (points.size() * a.levels.size() > kMaxConfigs)
      throw Error("the grid has more than " + std::to_string(kMaxConfigs) + " configurations");
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points)
      for (const auto& v : a.levels) {
        next.push_back(p);
        next.back().push_back(v);
      }
    points = std::move(next);
  }
  return points;
}

std::vector<Axis> axesOf(const PlannerInfo& planner, const SweepDesignDef& def, bool sampled) {
  std::vector<Axis> axes;
  for (const auto& g : def.grid) axes.push_back(gridAxis(planner, g));
  for (const auto& r : def.ranges) axes.push_back(rangeAxis(planner, r, sampled));
  std::set<std::string> seen;
  for (const Axis& a : axes)
    if (!seen.insert(a.key).second) throw Error("parameter '" + a.key + "' is swept twice");
  for (const auto& [k, v] : def.fixed) {
    check(planner, "--param", k, v);
    if (seen.count(k) != 0) throw Error("parameter '" + k + "' is both set with --param and swept");
  }
  if (axes.empty()) throw Error("nothing to sweep: give --grid or --range");
  return axes;
}

}  // namespace

SweepDesign makeSweepDesign(const PlannerInfo& planner, const SweepDesignDef& def) {
  if (def.random < 0 || def.lhs < 0) throw Error("--random and --lhs take a positive count");
  if (def.random > 0 && def.lhs > 0) throw Error("give either --random or --lhs, not both");
  const bool sampled = def.random > 0 || def.lhs > 0;
  const std::size_t n = static_cast<std::size_t>(std::max(def.random, def.lhs));
  if (n > kMaxConfigs)
    throw Error("--random/--lhs: at most " + std::to_string(kMaxConfigs) + " points");
  const std::vector<Axis> axes = axesOf(planner, def, sampled);

  std::vector<std::vector<std::string>> points;
  if (!sampled) {
    points = gridPoints(axes);
  } else {
    for (const auto& u : samplePoints(n, axes.size(), def.lhs > 0, def.seed)) {
      points.emplace_back();
      for (std::size_t d = 0; d < axes.size(); ++d) points.back().push_back(valueAt(axes[d], u[d]));
    }
  }
  SweepDesign design;
  for (const Axis& a : axes) design.swept.push_back(a.key);
  std::set<std::vector<std::string>> seen;
  for (const auto& p : points) {
    if (!seen.insert(p).second) continue;
    ParamList config = def.fixed;
    for (std::size_t d = 0; d < axes.size(); ++d) config.emplace_back(axes[d].key, p[d]);
    design.configs.push_back(std::move(config));
  }
  return design;
}

}  // namespace mrpb
