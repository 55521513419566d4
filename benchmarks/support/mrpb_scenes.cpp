#include "mrpb_scenes.hpp"

#include "bench_data.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/error.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"

namespace mrpb::bench {

namespace {

// Imported once per process, so that the scenario files always match the data in use.
const std::filesystem::path& importedScenarios() {
  static const std::filesystem::path dir = [] {
    const auto data = mrpbDataDir();
    if (!data) throw Error("MRPB data not found (set MRPB_DATA to the MRPB 1.0 folder)");
    const std::filesystem::path out = cacheDir() / "mrpb_scenarios";
    importMrpb(*data, out);
    return out;
  }();
  return dir;
}

}  // namespace

std::vector<SceneRef> defaultScenes() { return {{"office02", 0}, {"narrow_graph", 0}}; }

std::string sceneName(const SceneRef& scene) {
  return scene.scenario + "_test" + std::to_string(scene.test + 1);
}

EpisodeDef mrpbEpisode(const SceneRef& scene) {
  const Scenario s = loadScenario(importedScenarios() / (scene.scenario + ".yaml"));
  return episodeFromScenario(s, scene.test);
}

const PluginRegistry& buildPlugins() {
  static const PluginRegistry registry = [] {
    PluginRegistry r;
    r.loadDirectories({MRPB_PLUGIN_BUILD_DIR});
    return r;
  }();
  return registry;
}

std::filesystem::path cacheDir() { return MRPB_BENCH_CACHE_DIR; }

}  // namespace mrpb::bench
