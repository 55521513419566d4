// The options that choose an episode's setup (preset, supervision, noise, pedestrian tracking),
// shared by every command that runs episodes.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "mrpb/episode_setup.hpp"

namespace mrpb::cli {

struct SetupOptions {
  std::string preset = kDefaultPreset;
  std::string supervision;  // "", "on" or "off"
  std::string noise;        // "", "default" or key=value,... (docs/presets.md)
  bool track_pedestrians = false;
  std::string latency = "none";
};

void addSetupOptions(CLI::App& cmd, SetupOptions& o);

// One episode's setup (one latency, not scaled). Throws mrpb::Error on an unknown preset, a
// bad preset file, a bad --noise or --latency.
EpisodeSetup resolveSetup(const SetupOptions& o);
// A suite's: the first of --latency's list (suitesPerLatency makes one suite per value), which
// may be scaled=K.
EpisodeSetup resolveSuiteSetup(const SetupOptions& o);

// "none", "measured", "fixed=SECONDS" (fixed=0 is none) or "scaled=K". Throws mrpb::Error.
LatencyDef parseLatency(const std::string& text);
// A comma list of those, each once. Throws mrpb::Error.
std::vector<LatencyDef> parseLatencies(const std::string& text);
// The --latency text of one latency, e.g. "fixed=0.1".
std::string latencyText(const LatencyDef& latency);

// "default", or "laser=S,pose=S,yaw=S,v=S,omega=S" (any subset; sigmas in m, m, rad, m/s, rad/s).
NoiseDef parseNoise(const std::string& text);

}  // namespace mrpb::cli
