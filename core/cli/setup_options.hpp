// The options that choose an episode's setup (preset, supervision, noise, pedestrian tracking),
// shared by every command that runs episodes.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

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

// Throws mrpb::Error on an unknown preset, a bad preset file or a bad --noise.
EpisodeSetup resolveSetup(const SetupOptions& o);

// "none", "measured" or "fixed=SECONDS" (fixed=0 is none). Throws mrpb::Error.
LatencyDef parseLatency(const std::string& text);

// "default", or "laser=S,pose=S,yaw=S,v=S,omega=S" (any subset; sigmas in m, m, rad, m/s, rad/s).
NoiseDef parseNoise(const std::string& text);

}  // namespace mrpb::cli
