#include "observation_recordings.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "mrpb/error.hpp"
#include "mrpb/planner_bench.hpp"

namespace mrpb::bench {

namespace {

namespace fs = std::filesystem;

void addUserFiles(const fs::path& entry, std::vector<Recording>& out) {
  if (!fs::is_directory(entry)) {
    out.push_back({entry.stem().string(), entry, std::nullopt, ""});
    return;
  }
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(entry))
    if (f.path().extension() == ".obs") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) out.push_back({f.stem().string(), f, std::nullopt, ""});
}

void record(const SceneRef& scene, const std::string& recorder, const fs::path& file) {
  const EpisodeDef def = mrpbEpisode(scene);
  PlannerInstance planner(buildPlugins().get(recorder), toPluginRobot(def));
  EpisodeResult result;
  const ObservationLog log = recordObservations(def, planner, &result);
  fs::create_directories(file.parent_path());
  log.save(file);
  std::fprintf(stderr, "recorded %zu observations of %s with %s (%s) -> %s\n", log.size(),
               sceneName(scene).c_str(), recorder.c_str(),
               std::string(outcomeName(result.outcome)).c_str(), file.c_str());
}

}  // namespace

std::vector<Recording> recordings(const std::string& recorder) {
  std::vector<Recording> out;
  if (const char* user = std::getenv("MRPB_OBSERVATIONS"); user != nullptr && *user != '\0') {
    std::stringstream list(user);
    for (std::string entry; std::getline(list, entry, ':');)
      if (!entry.empty()) addUserFiles(entry, out);
    return out;
  }
  for (const SceneRef& scene : defaultScenes()) out.push_back(sceneRecording(scene, recorder));
  return out;
}

Recording sceneRecording(const SceneRef& scene, const std::string& recorder) {
  const std::string name = sceneName(scene);
  return {name, cacheDir() / "observations" / (name + "_" + recorder + ".obs"), scene, recorder};
}

ObservationLog loadRecording(const Recording& recording) {
  if (!fs::exists(recording.file)) {
    if (!recording.scene) throw Error(recording.file.string() + ": no such observation log");
    record(*recording.scene, recording.recorder, recording.file);
  }
  return ObservationLog::load(recording.file);
}

}  // namespace mrpb::bench
