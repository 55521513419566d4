// The real scenes the benchmarks run: MRPB 1.0 tests, imported from the MRPB data with
// mrpb::importMrpb into the build tree, and the planners of the build's plugin folder.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/plugin_loader.hpp"

namespace mrpb::bench {

struct SceneRef {
  std::string scenario;  // an MRPB scenario name, e.g. "office02"
  std::size_t test = 0;  // 0-based index into its config.txt tests
};

// The MRPB tests the benchmarks run by default: office02 test 1 (a 40 m office route, the issue's
// reference scene) and narrow_graph test 1 (narrow passages).
std::vector<SceneRef> defaultScenes();

// "office02_test1": the scene's name in benchmark names and cache files.
std::string sceneName(const SceneRef& scene);

// The scene's episode with MRPB's defaults (truth at 5 cm, 10 cm prior). The first call imports
// the MRPB scenarios into the build tree. Throws mrpb::Error when the data is missing or bad.
EpisodeDef mrpbEpisode(const SceneRef& scene);

// Every planner of the build's plugin folder (MRPB_PLUGIN_BUILD_DIR), loaded once.
const PluginRegistry& buildPlugins();

// Where the benchmarks keep what they make (imported scenarios, recordings): MRPB_BENCH_CACHE_DIR.
std::filesystem::path cacheDir();

}  // namespace mrpb::bench
