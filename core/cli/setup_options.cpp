#include "setup_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "mrpb/error.hpp"
#include "runner_options.hpp"

namespace mrpb::cli {

namespace {

// --noise default: a Hokuyo-class laser (1 cm), AMCL-class localisation (2 cm, 0.01 rad) and
// wheel odometry of a few percent at MRPB's speeds.
constexpr NoiseDef kDefaultNoise{
    .laser_range = 0.01, .pose_xy = 0.02, .pose_yaw = 0.01, .velocity = 0.02, .omega = 0.02};

// Far beyond any sensor; larger sigmas only throw the believed pose off the map.
constexpr double kMaxSigma = 10.0;

}  // namespace

void addSetupOptions(CLI::App& cmd, SetupOptions& o) {
  cmd.add_option("--preset", o.preset,
                 "Setup: paper (the MRPB paper's), mrpb-files (MRPB's parameter files), none, "
                 "or a preset FILE (docs/presets.md)")
      ->capture_default_str();
  cmd.add_option("--supervision", o.supervision,
                 "move_base's patience and recovery behaviours: on or off (default: the "
                 "preset's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd.add_option("--noise", o.noise,
                 "Seeded sensor noise: default, or laser=,pose=,yaw=,v=,omega= sigmas");
  cmd.add_flag("--track-pedestrians", o.track_pedestrians,
               "Give planners the pedestrians as moving obstacles");
  cmd.add_option("--latency", o.latency,
                 "When a command takes effect: none (at once, as MRPB), fixed=SECONDS after its "
                 "observation, scaled=K (K x the planner's median call in `mrpb bench`), or "
                 "measured (each call's own time; not deterministic); suites take a comma list")
      ->capture_default_str();
}

LatencyDef parseLatency(const std::string& text) {
  LatencyDef l;
  if (text == "none") return l;
  if (text == "measured") {
    l.kind = LatencyDef::Kind::kMeasured;
    return l;
  }
  const char* end = text.data() + text.size();
  double value = -1.0;
  const bool scaled = text.starts_with("scaled=");
  if (text.starts_with("fixed=") || scaled) {
    const auto r = std::from_chars(text.data() + text.find('=') + 1, end, value);
    if (r.ec != std::errc() || r.ptr != end) value = -1.0;
  }
  if (scaled && value > 0.0 && value <= 1000.0) {
    l.kind = LatencyDef::Kind::kScaled;
    l.factor = value;
    return l;
  }
  if (scaled || !(value >= 0.0 && value <= 60.0))
    throw Error("--latency '" + text +
                "': expected none, measured, fixed=SECONDS with 0 <= SECONDS <= 60, or scaled=K "
                "with 0 < K <= 1000");
  l.kind = value > 0.0 ? LatencyDef::Kind::kFixed : LatencyDef::Kind::kNone;
  l.seconds = value;
  return l;
}

std::vector<LatencyDef> parseLatencies(const std::string& text) {
  std::vector<LatencyDef> out;
  std::vector<std::string> seen;
  for (const std::string& item : splitList(text)) {
    if (std::find(seen.begin(), seen.end(), item) != seen.end())
      throw Error("--latency '" + text + "': '" + item + "' is listed twice");
    seen.push_back(item);
    out.push_back(parseLatency(item));
  }
  if (out.empty()) throw Error("--latency '" + text + "': expected at least one latency");
  return out;
}

std::string latencyText(const LatencyDef& l) {
  std::ostringstream s;
  switch (l.kind) {
    case LatencyDef::Kind::kNone:
      return "none";
    case LatencyDef::Kind::kMeasured:
      return "measured";
    case LatencyDef::Kind::kFixed:
      s << "fixed=" << l.seconds;
      break;
    case LatencyDef::Kind::kScaled:
      s << "scaled=" << l.factor;
      break;
  }
  return s.str();
}

NoiseDef parseNoise(const std::string& text) {
  if (text.empty()) return {};
  if (text == "default") return kDefaultNoise;
  NoiseDef n;
  for (const std::string& item : splitList(text)) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double value = -1.0;
    if (eq != std::string::npos) {
      const char* end = item.data() + item.size();
      const auto r = std::from_chars(item.data() + eq + 1, end, value);
      if (r.ec != std::errc() || r.ptr != end) value = -1.0;
    }
    double* field = key == "laser"   ? &n.laser_range
                    : key == "pose"  ? &n.pose_xy
                    : key == "yaw"   ? &n.pose_yaw
                    : key == "v"     ? &n.velocity
                    : key == "omega" ? &n.omega
                                     : nullptr;
    if (field == nullptr || !(value >= 0.0 && value <= kMaxSigma))
      throw Error("--noise '" + text + "': '" + item +
                  "': expected default, or laser=, pose=, yaw=, v=, omega= with a sigma in "
                  "[0, 10]");
    *field = value;
  }
  return n;
}

EpisodeSetup resolveSuiteSetup(const SetupOptions& o) {
  EpisodeSetup s;
  s.preset = loadPreset(o.preset);
  if (!o.supervision.empty()) s.supervision = o.supervision == "on";
  s.noise = parseNoise(o.noise);
  s.track_pedestrians = o.track_pedestrians;
  s.latency = parseLatencies(o.latency).front();
  return s;
}

EpisodeSetup resolveSetup(const SetupOptions& o) {
  if (parseLatencies(o.latency).size() > 1)
    throw Error("--latency '" + o.latency +
                "': one latency here (suite and sweep take a comma list)");
  EpisodeSetup s = resolveSuiteSetup(o);
  if (s.latency.kind == LatencyDef::Kind::kScaled)
    throw Error("--latency '" + o.latency +
                "': scaled=K reads `mrpb bench` results from a suite's --db; use it with "
                "suite or sweep, or give fixed=SECONDS");
  return s;
}

}  // namespace mrpb::cli
